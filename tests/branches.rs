//! The MTU and activation branches the authors' log never visits, at points computed by
//! hand (model-spec §1, §2), with the Haeufle et al. 2014 ESM set (spec §1.7a).

use arm26::model::{activation, ActivationParams, Mtu, MtuParams};

fn mtu2014() -> Mtu {
    Mtu::new(MtuParams::haeufle2014())
}

#[track_caller]
fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * want.abs().max(1e-300),
        "{what}: {got:e} vs {want:e}"
    );
}

#[test]
fn force_length_limbs_at_one_width() {
    let m = mtu2014();
    // |ℓ − 1| = ΔW gives exp(−1) on both limbs whatever the exponent
    close("descending", m.f_isom(0.092 * 1.35), (-1f64).exp(), 1e-14);
    close("ascending", m.f_isom(0.092 * 0.65), (-1f64).exp(), 1e-14);
    close("plateau", m.f_isom(0.092), 1.0, 0.0);
    // half a width: exp(−0.5^ν) with ν_des = 1.5, ν_asc = 3
    close(
        "descending half",
        m.f_isom(0.092 * 1.175),
        (-(0.5f64.powf(1.5))).exp(),
        1e-14,
    );
    close(
        "ascending half",
        m.f_isom(0.092 * 0.825),
        (-(0.125f64)).exp(),
        1e-14,
    );
}

#[test]
fn pee_engaged_gives_f_pee_times_f_max_at_one_width_stretch() {
    let m = mtu2014();
    // by construction of K_PEE: F_PEE((1 + ΔW_des) l_opt) = F_PEE · F_max = 2 · 1420 N
    close("F_PEE at 1.35 l_opt", m.f_pee(0.092 * 1.35), 2840.0, 1e-12);
    assert_eq!(m.f_pee(0.092 * 0.9), 0.0, "slack below L_PEE,0");
    // ν_PEE = 2.5: halfway from l_PEE0 gives 2^-2.5 of that
    close(
        "F_PEE halfway",
        m.f_pee(0.092 * 1.125),
        2840.0 * 2f64.powf(-2.5),
        1e-12,
    );
}

#[test]
fn see_toe_and_linear_regions_join_smoothly() {
    let m = mtu2014();
    let (l0, nll) = (0.172, 0.172 * 1.0425);
    assert_eq!(m.f_see(l0), 0.0);
    assert_eq!(m.f_see(l0 - 0.01), 0.0, "slack tendon carries no force");
    close("end of toe region", m.f_see(nll), 568.0, 1e-12);
    // slope of the linear part: ΔF_SEE0 / (ΔU_SEE,l l_SEE0)
    let k_l = 568.0 / (0.017 * 0.172);
    close(
        "linear part",
        m.f_see(nll + 1e-3),
        568.0 + k_l * 1e-3,
        1e-12,
    );
    // the toe's slope at its end equals the linear slope: ν K_nl ΔL^(ν−1) = K_l
    let h = 1e-9;
    let slope = (m.f_see(nll) - m.f_see(nll - h)) / h;
    close("slope continuity", slope, k_l, 1e-5);
}

/// Residual of the force balance F_CE(v) + F_PEE − F_SEE − F_SDE(v) at the returned v,
/// with the Hill constants of the branch the sign of v selects (spec §1.4–1.5).
fn balance_residual(m: &Mtu, l_mtu: f64, w: f64, l_ce: f64, q: f64) -> (f64, f64) {
    let p = &m.params;
    let f = m.evaluate(l_mtu, w, l_ce, q);
    let fi = m.f_isom(l_ce);
    let la = if l_ce < p.l_ce_opt { 1.0 } else { fi };
    let a = la * p.a_rel0 * (1.0 + 3.0 * q) / 4.0;
    let b = p.b_rel0 * (3.0 + 4.0 * q) / 7.0;
    let (a, b) = if f.v_ce > 0.0 {
        (
            -p.f_e * q * fi,
            b * (1.0 - p.f_e) / (p.s_e * (1.0 + a / (q * fi))),
        )
    } else {
        (a, b)
    };
    let f_ce = p.f_max * ((q * fi + a) / (1.0 - f.v_ce / (p.l_ce_opt * b)) - a);
    let f_sde =
        m.d_se_max * ((1.0 - p.r_se) * (f_ce + m.f_pee(l_ce)) / p.f_max + p.r_se) * (w - f.v_ce);
    (
        f_ce + m.f_pee(l_ce) - m.f_see((l_mtu - l_ce).abs()) - f_sde,
        f.v_ce,
    )
}

#[test]
fn slack_tendon_shortens_the_fibre_against_the_damper_only() {
    let m = mtu2014();
    // l_SEE = 0.25 − 0.09 = 0.16 < l_SEE0: no tendon force; the active CE must shorten
    let (res, v) = balance_residual(&m, 0.25, 0.0, 0.09, 0.5);
    assert!(v < 0.0, "slack tendon: CE shortens (v = {v})");
    assert!(res.abs() < 1e-9 * 1420.0, "force balance residual {res}");
    let f = m.evaluate(0.25, 0.0, 0.09, 0.5);
    assert_eq!(f.f_see, 0.0);
    close("F_MTU = F_SDE", f.f_mtu, f.f_sde, 1e-15);
}

#[test]
fn eccentric_branch_balances_and_stays_below_the_asymptote() {
    let m = mtu2014();
    // a stretched, active MTU lengthened fast
    let l_ce = 0.1;
    // tendon in its linear region: F_SEE ≈ 1.87 kN above the isometric CE force ≈ 1.09 kN
    let l_mtu = l_ce + 0.186;
    for w in [0.05, 0.5, 5.0] {
        let (res, v) = balance_residual(&m, l_mtu, w, l_ce, 0.8);
        assert!(v > 0.0, "lengthening at w = {w}: v = {v}");
        assert!(res.abs() < 1e-9 * 1420.0, "w = {w}: residual {res}");
        let f = m.evaluate(l_mtu, w, l_ce, 0.8);
        let asymptote = 1.5 * 0.8 * m.f_isom(l_ce) * 1420.0;
        assert!(
            f.f_ce > 0.8 * m.f_isom(l_ce) * 1420.0 && f.f_ce < asymptote,
            "F_CE {} not in (isometric, F_e·isometric)",
            f.f_ce
        );
    }
}

#[test]
fn concentric_and_isometric_points_balance() {
    let m = mtu2014();
    for (l_mtu, w, l_ce, q) in [
        (0.172 * 1.02 + 0.092, -0.3, 0.092, 1.0), // plateau, shortening MTU
        (0.172 * 1.06 + 0.11, -0.1, 0.11, 0.3),   // descending limb, linear SEE, PEE on
        (0.172 * 1.01 + 0.07, 0.0, 0.07, 0.005),  // ascending limb, minimum activity
    ] {
        let (res, _) = balance_residual(&m, l_mtu, w, l_ce, q);
        assert!(
            res.abs() < 1e-9 * 1420.0,
            "({l_mtu}, {w}, {l_ce}, {q}): residual {res}"
        );
    }
    // PEE engaged and on the descending limb in the same point
    let f = m.evaluate(0.172 * 1.06 + 0.11, -0.1, 0.11, 0.3);
    assert!(f.f_pee > 0.0 && f.f_isom < 1.0);
}

#[test]
fn hatze_activity_limits_and_steady_state() {
    let a = ActivationParams::default();
    // γ = 0 → q0, whatever the length
    assert_eq!(activation::activity(&a, 0.0, 1.0), a.q0);
    // ρ(1) = c η (k − 1)/(k − 1) = c η
    let rho1 = activation::rho(&a, 1.0);
    close("rho(1)", rho1, 1.37e-4 * 5.27e4, 1e-14);
    // q at γ = 1/ρ(1): x = 1 → (q0 + 1)/2
    close(
        "q at rho·gamma = 1",
        activation::activity(&a, 1.0 / rho1, 1.0),
        (a.q0 + 1.0) / 2.0,
        1e-14,
    );
    // q bounded below by q0 and above by 1
    assert_eq!(activation::activity(&a, -0.5, 1.0), a.q0);
    assert_eq!(
        activation::activity(&a, 1.0, 3.0),
        1.0,
        "beyond the pole ℓ ≥ k"
    );
    assert!(activation::activity(&a, 1.0, 1.0) < 1.0);
    // γ̇ = m (u − γ)
    close(
        "gamma_dot",
        activation::gamma_dot(&a, 0.7, 0.2),
        11.3 * 0.5,
        1e-15,
    );
}
