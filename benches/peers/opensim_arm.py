"""OpenSim peer of the benchmark (benches/peers/README.md): a 2-joint, 6-muscle arm built
through the OpenSim 4.6 Python API from our model card (segments, F_max, l_CE,opt,
l_SEE,0, tendon strain, curve shapes fitted to ours, via points replacing the slots), run
through the reference flexion with forward integration at several accuracies; prints one
JSON line.

usage: python opensim_arm.py CARD [--grid 0.01] [--repeats 5] [--accuracies 1e-3,1e-4,1e-5]
                                  [--tight 1e-9]
"""
import argparse
import math
import sys
import traceback

import peer_common as pc

try:
    import opensim as osim
except Exception as e:  # reported, not faked
    pc.emit({"peer": "opensim", "available": False, "error": f"import opensim: {e!r}"})
    sys.exit(0)

try:
    osim.Logger.setLevelString("warn")  # the Manager logs integrator statistics at info
    osim.Logger.removeFileSink()  # no opensim.log in the working directory
except Exception:
    pass

import os
METHODS = ["RungeKuttaMerson", "RungeKuttaFeldberg", "RungeKutta3", "CPodes", "SemiExplicitEuler2"]
Q_REF = float(os.environ.get("PEERS_Q_REF", "0.2"))  # activity at which the force-velocity slope is matched to ours


def fit_active_fl(m):
    """Millard's ActiveForceLengthCurve fitted (grid search) to our F_isom on l in [0.4, 1.6]."""
    ls_asc = [0.40 + 0.02 * i for i in range(31)]  # 0.40 … 1.00
    ls_des = [1.00 + 0.02 * i for i in range(31)]  # 1.00 … 1.60
    best = None
    for lmin in [0.20 + 0.025 * i for i in range(13)]:
        for trans in [0.50 + 0.025 * i for i in range(17)]:
            if trans <= lmin + 0.05:
                continue
            for vmin in (0.0, 0.05, 0.1):
                try:
                    c = osim.ActiveForceLengthCurve(lmin, trans, 1.8, 0.8616, vmin)
                    err = sum((c.calcValue(l) - pc.f_isom(m, l)) ** 2 for l in ls_asc)
                except Exception:
                    continue
                if best is None or err < best[0]:
                    best = (err, lmin, trans, vmin)
    _, lmin, trans, vmin = best
    best_des = None
    for lmax in [1.5 + 0.025 * i for i in range(25)]:
        c = osim.ActiveForceLengthCurve(lmin, trans, lmax, 0.8616, vmin)
        err = sum((c.calcValue(l) - pc.f_isom(m, l)) ** 2 for l in ls_des)
        if best_des is None or err < best_des[0]:
            best_des = (err, lmax)
    lmax = best_des[1]
    c = osim.ActiveForceLengthCurve(lmin, trans, lmax, 0.8616, vmin)
    rms = math.sqrt(sum((c.calcValue(l) - pc.f_isom(m, l)) ** 2 for l in ls_asc + ls_des)
                    / (len(ls_asc) + len(ls_des)))
    return c, {"min_norm_active_fiber_length": lmin, "transition_norm_fiber_length": trans,
               "max_norm_active_fiber_length": lmax, "minimum_value": vmin, "rms_vs_ours": rms}


def build(card):
    model = osim.Model()
    model.setName("arm26_peer_opensim")
    model.setGravity(osim.Vec3(0, -9.80665 if card["gravity"] else 0.0, 0))
    segs = card["segments"]
    bodies = {"ground": model.getGround()}
    for name in ("upper_arm", "forearm"):
        s = segs[name]
        # only the joint-axis (z) inertia enters a planar motion; the other two are set equal
        # to it (a valid inertia; ours violate the triangle inequality Simbody checks)
        b = osim.Body(name, s["mass"], osim.Vec3(0, -s["com"], 0),
                      osim.Inertia(s["inertia"], s["inertia"], s["inertia"]))
        model.addBody(b)
        bodies[name] = b
    sh = osim.PinJoint("shoulder", model.getGround(), osim.Vec3(0), osim.Vec3(0),
                       bodies["upper_arm"], osim.Vec3(0), osim.Vec3(0))
    el = osim.PinJoint("elbow", bodies["upper_arm"], osim.Vec3(0, -segs["upper_arm"]["length"], 0),
                       osim.Vec3(0), bodies["forearm"], osim.Vec3(0), osim.Vec3(0))
    model.addJoint(sh)
    model.addJoint(el)
    qs = sh.upd_coordinates(0)
    qs.setName("shoulder_angle")
    qs.setDefaultValue(math.radians(card["shoulder_locked_deg"]))
    qs.setDefaultLocked(True)
    qe = el.upd_coordinates(0)
    qe.setName("elbow_angle")
    qe.setDefaultValue(card["initial_angles_rad"][1])
    qe.setRangeMin(-1.0)
    qe.setRangeMax(3.0)

    info = []
    muscles = []
    for m in card["muscles"]:
        mus = osim.Millard2012EquilibriumMuscle(m["name"], m["f_max"], m["l_ce_opt"],
                                                m["l_see0"], 0.0)
        mus.set_ignore_tendon_compliance(False)
        mus.set_fiber_damping(0.1)  # Millard's default; keeps the compliant model non-stiff
        t = m["tendon"]
        mus.setTendonForceLengthCurve(osim.TendonForceLengthCurve(
            t["strain_at_f_max"], t["linear_stiffness_rel"], t["toe_force_rel"], 0.5))
        afl, afl_info = fit_active_fl(m)
        mus.setActiveForceLengthCurve(afl)
        e1, k1 = pc.pee_strain_at_one(m)
        e0 = m["pee"]["l_pee0_rel"] - 1.0
        mus.setFiberForceLengthCurve(osim.FiberForceLengthCurve(e0, e1, 0.2, k1, 0.75))
        # Millard's isometric slope is 5 per (v / (vmax l_opt)); match ours at Q_REF
        slope = pc.fv_isometric_slope(m, Q_REF, m["l_rel0"])
        vmax = 5.0 / slope
        mus.set_max_contraction_velocity(vmax)
        mus.set_activation_time_constant(1.0 / m["activation"]["m"])
        mus.set_deactivation_time_constant(1.0 / m["activation"]["m"])
        mus.set_minimum_activation(m["activation"]["q0"])
        details = {"muscle": "Millard2012EquilibriumMuscle", "vmax_lopt_per_s": vmax,
                   "active_fl": afl_info, "pee_strain_at_one": e1}
        k = 0
        for p in m["path"]:
            fe = p.get("from_ellipse")
            if fe is not None and not fe["active"]:
                continue  # slot not deflecting at the via posture: straight line
            k += 1
            mus.addNewPathPoint(f"{m['name']}_p{k}", bodies[p["body"]],
                                osim.Vec3(p["p"][0], p["p"][1], 0))
        model.addForce(mus)
        muscles.append(mus)
        info.append({"name": m["name"], "path_points": k, **details})

    ctrl = osim.PrescribedController()
    ctrl.setName("phases")
    model.addController(ctrl)
    return model, muscles, ctrl, qe, info


def static_elbow_torque(model, state, muscles, qe, angle, acts):
    qe.setValue(state, angle)
    qe.setSpeedValue(state, 0.0)
    for mus, a in zip(muscles, acts):
        mus.setActivation(state, a)
    model.equilibrateMuscles(state)
    model.realizeDynamics(state)
    return sum(mus.getTendonForce(state) * mus.computeMomentArm(state, qe) for mus in muscles)


def excitations(card, model, state, muscles, qe):
    """Per phase: our stimulations turned into steady-state activities (Hatze, at the
    initial fibre lengths; the peer's first-order activation has a = u at rest), with the
    elbow flexor re-balanced in this model to hold 60° (hold) and 90° (brake, final hold),
    as our reference chooses its flexor stimulations."""
    iflex = [m["name"] for m in card["muscles"]].index("Elbow_flexor")
    ex = [[m["excitation_per_phase"][p] for m in card["muscles"]] for p in range(4)]
    targets = {0: card["initial_angles_rad"][1], 2: math.radians(90.0), 3: math.radians(90.0)}
    for p, ang in targets.items():
        def torque(a, p=p, ang=ang):
            acts = list(ex[p])
            acts[iflex] = a
            return static_elbow_torque(model, state, muscles, qe, ang, acts)
        ex[p][iflex] = pc.bisect(torque, card["muscles"][iflex]["activation"]["q0"], 1.0, tol=1e-9)
    return ex


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("card")
    ap.add_argument("--grid", type=float, default=0.01)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--accuracies", default="1e-3,1e-4,1e-5,1e-6",
                    help="comma-separated; each may be METHOD:ACC, METHOD one of %s" % ", ".join(METHODS))
    ap.add_argument("--tight", type=float, default=1e-9, help="RungeKuttaMerson accuracy of the reference run")
    a = ap.parse_args()
    card = pc.load_card(a.card)
    times = pc.grid(card, a.grid)
    ref = card["reference"]["elbow_angle"]
    if len(ref) != len(times):
        raise SystemExit("the card's reference is on a different grid: rerun peer_timing --card with the same --grid")

    model, muscles, ctrl, qe, info = build(card)
    state = model.initSystem()
    ex = excitations(card, model, state, muscles, qe)
    # the phases as functions of time in one PrescribedController (left-closed, as ours)
    for i, mus in enumerate(muscles):
        f = osim.PiecewiseConstantFunction()
        for p, t in enumerate([0.0] + list(card["switch_times"])):
            f.addPoint(t, ex[p][i])
        ctrl.addActuator(mus)
        ctrl.prescribeControlForActuator(mus.getName(), f)
    state = model.initSystem()
    qe.setValue(state, card["initial_angles_rad"][1])
    for mus, e in zip(muscles, ex[0]):
        mus.setActivation(state, e)
    model.equilibrateMuscles(state)
    s0 = osim.State(state)

    # path check against our l_MTU and moment arms
    path_check = []
    st = osim.State(s0)
    for m, mus in zip(card["muscles"], muscles):
        worst_l, worst_r = 0.0, 0.0
        for pt in m["path_check"]:
            qe.setValue(st, math.radians(pt["elbow_deg"]))
            model.realizePosition(st)
            worst_l = max(worst_l, abs(mus.getLength(st) - pt["l_mtu"]))
            worst_r = max(worst_r, abs(mus.computeMomentArm(st, qe) - pt["moment_arm_elbow"]))
        path_check.append({"name": m["name"], "max_dl_mtu_m": worst_l, "max_dr_elbow_m": worst_r})

    def manager(method, acc, s):
        mgr = osim.Manager(model)
        mgr.setWriteToStorage(False)  # no state storage: the cheapest way to integrate
        mgr.setRecordStatesTrajectory(False)
        mgr.setIntegratorMethod(getattr(osim.Manager, "IntegratorMethod_" + method))
        mgr.setIntegratorAccuracy(acc)
        mgr.initialize(s)
        return mgr

    def run(acc, method="RungeKuttaMerson"):
        s = osim.State(s0)
        mgr = manager(method, acc, s)
        out = [qe.getValue(s)]
        # a fresh start at every switching time: the integrator must not step across a
        # jump of the controls (ours restarts there too)
        for t in times[1:]:
            st = mgr.integrate(t)
            out.append(qe.getValue(st))
            if any(abs(t - sw) < 1e-12 for sw in card["switch_times"]):
                mgr = manager(method, acc, osim.State(st))
        return out

    tight = run(a.tight)
    # a run at 10x the tight accuracy against the tight one bounds the reference's own error
    tight_check = pc.max_abs_diff(run(min(10 * a.tight, 0.1)), tight)
    rows = []
    for item in a.accuracies.split(","):
        method, _, acc = item.rpartition(":")
        method = method or "RungeKuttaMerson"
        if method not in METHODS:
            raise SystemExit(f"unknown integrator {method!r}: one of {METHODS}")
        acc = float(acc)
        t = pc.time_runs(lambda: run(acc, method), a.repeats)
        rows.append(pc.row(f"OpenSim {osim.__version__}", "Millard2012",
                           f"{method} accuracy {acc:g}",
                           pc.max_abs_diff(t["result"], tight), t, card["duration"], ref,
                           accuracy_setting=acc, integrator=method))
    pc.emit({"peer": "opensim", "available": True, "version": osim.GetVersionAndDate(),
             "muscle": "Millard2012EquilibriumMuscle", "tight_accuracy": a.tight,
             "tight_check_rad": tight_check, "grid_s": a.grid,
             "repeats": a.repeats, "excitation_per_phase": ex, "muscles": info,
             "path_check": path_check,
             "tight_final_angle_deg": math.degrees(tight[-1]),
             "tight_max_dev_from_arm26_rad": pc.max_abs_diff(tight, ref),
             "tight_trajectory": tight,
             "rows": rows})


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception as e:
        pc.emit({"peer": "opensim", "available": True, "failed": True,
                 "error": f"{e!r}", "traceback": traceback.format_exc()})
        sys.exit(1)
