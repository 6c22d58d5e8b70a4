//! The default parameters equal the group's 2019 Arm26 model (`parameters.json`, S4).

mod common;
use arm26::model::{ArmParams, Body, Mtu, MUSCLE_NAMES};
use serde_json::Value;

fn num(v: &Value, path: &str) -> f64 {
    let mut cur = v;
    for k in path.split('.') {
        cur = &cur[k];
    }
    cur.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number: {cur}"))
}
fn vec3(v: &Value, path: &str) -> [f64; 3] {
    let mut cur = v;
    for k in path.split('.') {
        cur = &cur[k];
    }
    let a = cur
        .as_array()
        .unwrap_or_else(|| panic!("{path} is not a list"));
    [0, 1, 2].map(|i| a[i].as_f64().unwrap_or(f64::NAN))
}

#[test]
fn defaults_equal_the_2019_parameter_file() {
    let text =
        std::fs::read_to_string(common::data_path("arm26-2019/parameters.json")).expect("file");
    let j: Value = serde_json::from_str(&text).expect("json");
    let p = ArmParams::arm26_2019();
    for (i, name) in MUSCLE_NAMES.iter().enumerate() {
        let m = &p.muscles[i].mtu;
        let pa = |f: &str| num(&j, &format!("PA.M_{name}.{f}"));
        for (field, ours) in [
            ("CE.F_max", m.f_max),
            ("CE.l_CEopt", m.l_ce_opt),
            ("CE.DeltaW_limb_des", m.delta_w_des),
            ("CE.DeltaW_limb_asc", m.delta_w_asc),
            ("CE.v_CElimb_des", m.nu_ce_des),
            ("CE.v_CElimb_asc", m.nu_ce_asc),
            ("CE.A_rel0", m.a_rel0),
            ("CE.B_rel0", m.b_rel0),
            ("CE.S_eccentric", m.s_e),
            ("CE.F_eccentric", m.f_e),
            ("SEE.l_SEE0", m.l_see0),
            ("SEE.DeltaU_SEEnll", m.delta_u_see_nll),
            ("SEE.DeltaU_SEEl", m.delta_u_see_l),
            ("SEE.DeltaF_SEE0", m.delta_f_see0),
            ("PEE.L_PEE0", m.l_pee0_rel),
            ("PEE.v_PEE", m.nu_pee),
            ("PEE.F_PEE", m.f_pee),
            ("SDE.D_SE", m.d_se),
            ("SDE.R_SE", m.r_se),
        ] {
            assert_eq!(ours, pa(field), "{name}.{field}");
        }
        // derived constants agree with the group's precomputed ones
        let d = Mtu::new(*m);
        for (field, ours) in [
            ("SEE.l_SEEnll", d.l_see_nll),
            ("SEE.v_SEE", d.nu_see),
            ("SEE.KSEEnl", d.k_see_nl),
            ("SEE.KSEEl", d.k_see_l),
            ("PEE.l_PEE0", d.l_pee0),
            ("PEE.K_PEE", d.k_pee),
            ("SDE.d_SEmax", d.d_se_max),
        ] {
            let want = pa(field);
            assert!(
                (ours - want).abs() <= 1e-12 * want.abs(),
                "{name}.{field}: {ours} vs {want}"
            );
        }
        let a = &p.muscles[i].activation;
        let ad = |f: &str| num(&j, &format!("PA.ActDyn_{name}.{f}"));
        for (field, ours) in [
            ("m", a.m),
            ("c", a.c),
            ("eta", a.eta),
            ("k", a.k),
            ("q_0", a.q0),
            ("nu", a.nu),
        ] {
            assert_eq!(ours, ad(field), "{name}.ActDyn.{field}");
        }
        // path: points and ellipses, in (x, z); thorax points are absolute (y = −0.1816)
        let path = &p.muscles[i].path;
        let def = |f: &str| format!("PM.Deflection.{name}.{f}");
        for (field, pt) in [("rO", path.origin), ("rI", path.insertion)] {
            let v = vec3(&j, &def(field));
            assert_eq!([v[0], v[2]], pt.p, "{name}.{field}");
            let y = if pt.body == Body::Thorax {
                -0.1816
            } else {
                0.0
            };
            assert_eq!(v[1], y, "{name}.{field} lies in the arm plane");
        }
        for (k, e) in path.ellipses.iter().enumerate() {
            let r = vec3(&j, &def(&format!("Ellipse{}.r", k + 1)));
            let h = vec3(&j, &def(&format!("Ellipse{}.H", k + 1)));
            let g = vec3(&j, &def(&format!("Ellipse{}.G", k + 1)));
            let ang = vec3(&j, &def(&format!("Ellipse{}.angle", k + 1)));
            assert_eq!([r[0], r[2]], e.r, "{name} ellipse {} r", k + 1);
            assert_eq!(h, [0.0, 0.0, e.h], "{name} ellipse {} H", k + 1);
            assert_eq!(
                g,
                [0.0, 1e-4, 0.0],
                "{name} ellipse {} G: out of plane, ≤ 0.1 mm",
                k + 1
            );
            assert_eq!([ang[0], ang[2]], [0.0, 0.0]);
            assert!(
                (ang[1].to_radians() - e.angle).abs() < 1e-15,
                "{name} ellipse {} angle",
                k + 1
            );
        }
    }
    let sk = &p.skeleton;
    assert_eq!(num(&j, "PM.SegUparm.m_Bone"), sk.upper_arm.mass);
    assert_eq!(num(&j, "PM.SegForearm.m_Bone"), sk.forearm.mass);
    assert_eq!(-vec3(&j, "PM.SegUparm.p_Bone_CoM")[2], sk.upper_arm.com);
    assert_eq!(-vec3(&j, "PM.SegForearm.p_Bone_CoM")[2], sk.forearm.com);
    let l1 = -vec3(&j, "PM.SegUparm.p_Bone_CoM")[2] - vec3(&j, "PM.SegUparm.p_joint_distal")[2];
    assert!((l1 - sk.upper_arm.length).abs() < 1e-15);
    assert_eq!(
        vec3(&j, "PM.SegUparm.MomInert_Bone")[1],
        sk.upper_arm.inertia
    );
    assert_eq!(
        vec3(&j, "PM.SegForearm.MomInert_Bone")[1],
        sk.forearm.inertia
    );
    assert_eq!(-vec3(&j, "PM.Gravity")[2], sk.gravity);
    assert_eq!(num(&j, "PM.JointShoulder.Damping"), sk.joint_damping[0]);
    assert_eq!(num(&j, "PM.JointElbow.Damping"), sk.joint_damping[1]);
    assert_eq!(
        vec3(&j, "PM.SegShoulder.p_joint_distal"),
        [0.0, -0.1816, 0.0]
    );
}
