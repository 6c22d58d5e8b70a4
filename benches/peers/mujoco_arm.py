"""MuJoCo peer of the benchmark (benches/peers/README.md): a 2-joint, 6-muscle arm written
for this benchmark as MJCF from our model card (segments, F_max, l_CE,opt, l_SEE,0 as the
rigid tendon length, force-length and passive curves fitted to ours, via sites replacing the
slots, the shoulder held at 30° by a joint equality), run through the reference flexion
with several fixed steps and integrators; prints one JSON line.

MuJoCo's muscle is simpler than ours: a rigid tendon (no SEE, no serial damper), an
activation-independent force-length-velocity curve F = act·FL(L)·FV(V)·F0 + FP(L)·F0, and
first-order activation dynamics (time constants scaled by activation) instead of Hatze's.

usage: python mujoco_arm.py CARD [--grid 0.01] [--repeats 21]
                                 [--settings Euler:2e-3,Euler:1e-3,...] [--tight RK4:1e-5]
"""
import argparse
import math
import os
import sys
import traceback

import peer_common as pc

try:
    import mujoco
    import numpy as np
except Exception as e:  # reported, not faked
    pc.emit({"peer": "mujoco", "available": False, "error": f"import mujoco: {e!r}"})
    sys.exit(0)

# activity at which the force-velocity slope at v = 0 is matched to ours (as for OpenSim)
Q_REF = float(os.environ.get("PEERS_Q_REF", "0.2"))
RANGE = (0.2, 1.6)  # MuJoCo's operating range of normalised fibre length used to place L0


def fl_active(L, lmin, lmax):
    """MuJoCo's active force-length curve, evaluated through MuJoCo itself (L0 = 1)."""
    prm = np.array([RANGE[0], RANGE[1], -1.0, 1.0, lmin, lmax, 1.0, 1.3, 1.2])
    lr = np.array(RANGE)
    return -mujoco.mju_muscleGain(L, 0.0, lr, 1.0, prm)


def fl_passive(L, lmin, lmax, fpmax):
    prm = np.array([RANGE[0], RANGE[1], -1.0, 1.0, lmin, lmax, 1.0, fpmax, 1.2])
    return -mujoco.mju_muscleBias(L, np.array(RANGE), 1.0, prm)


def fit_curves(m):
    """lmin, lmax (active) and fpmax (passive) fitted by grid search to our curves."""
    ls_asc = [0.30 + 0.02 * i for i in range(36)]   # 0.30 … 1.00
    ls_des = [1.00 + 0.02 * i for i in range(31)]   # 1.00 … 1.60
    best = None
    for lmin in [0.05 + 0.01 * i for i in range(46)]:  # 0.05 … 0.50
        err = sum((fl_active(L, lmin, 1.6) - pc.f_isom(m, L)) ** 2 for L in ls_asc)
        if best is None or err < best[0]:
            best = (err, lmin)
    lmin = best[1]
    best = None
    for lmax in [1.3 + 0.01 * i for i in range(71)]:  # 1.30 … 2.00
        err = sum((fl_active(L, lmin, lmax) - pc.f_isom(m, L)) ** 2 for L in ls_des)
        if best is None or err < best[0]:
            best = (err, lmax)
    lmax = best[1]
    ls_p = [1.0 + 0.01 * i for i in range(46)]  # 1.00 … 1.45
    best = None
    for fpmax in [0.5 + 0.1 * i for i in range(100)]:
        err = sum((fl_passive(L, lmin, lmax, fpmax) - pc.pee_rel(m, L)) ** 2 for L in ls_p)
        if best is None or err < best[0]:
            best = (err, fpmax)
    fpmax = best[1]
    ls = ls_asc + ls_des
    rms = math.sqrt(sum((fl_active(L, lmin, lmax) - pc.f_isom(m, L)) ** 2 for L in ls) / len(ls))
    return lmin, lmax, fpmax, rms


def mjcf(card, integrator, dt, weld=False):
    segs = card["segments"]
    ua, fa = segs["upper_arm"], segs["forearm"]
    sites = {"ground": [], "upper_arm": [], "forearm": []}
    tendons, actuators, info = [], [], []
    for m in card["muscles"]:
        names = []
        for k, p in enumerate(m["path"]):
            fe = p.get("from_ellipse")
            if fe is not None and not fe["active"]:
                continue  # slot not deflecting at the via posture: straight line
            n = f"{m['name']}_p{k}"
            sites[p["body"]].append(f'<site name="{n}" pos="{p["p"][0]!r} {p["p"][1]!r} 0"/>')
            names.append(n)
        tendons.append(f'<spatial name="{m["name"]}">'
                       + "".join(f'<site site="{n}"/>' for n in names) + "</spatial>")
        lmin, lmax, fpmax, rms = fit_curves(m)
        lopt, lt = m["l_ce_opt"], m["l_see0"]
        # L = range0 + (len - lengthrange0)/L0 with L0 = (lr1 - lr0)/(range1 - range0):
        # choosing lr = lt + range·l_opt makes L0 = l_opt and L = (len - l_SEE0)/l_opt
        lr = (lt + RANGE[0] * lopt, lt + RANGE[1] * lopt)
        vmax = 2.0 / pc.fv_isometric_slope(m, Q_REF, m["l_rel0"])  # MuJoCo's FV'(0) = 2/vmax
        tau = 1.0 / m["activation"]["m"]
        actuators.append(
            f'<muscle name="{m["name"]}" tendon="{m["name"]}" force="{m["f_max"]!r}" '
            f'range="{RANGE[0]} {RANGE[1]}" lengthrange="{lr[0]!r} {lr[1]!r}" '
            f'lmin="{lmin!r}" lmax="{lmax!r}" vmax="{vmax!r}" fpmax="{fpmax!r}" '
            f'fvmax="{m["hill"]["f_e"]!r}" timeconst="{tau!r} {tau!r}" ctrlrange="0 1"/>')
        info.append({"name": m["name"], "sites": len(names), "lmin": lmin, "lmax": lmax,
                     "fpmax": fpmax, "vmax_lopt_per_s": vmax, "fl_rms_vs_ours": rms})
    qs = math.radians(card["shoulder_locked_deg"])
    xml = f"""
<mujoco model="arm26_peer_mujoco">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{dt!r}" integrator="{integrator}" gravity="0 0 {-9.80665 if card['gravity'] else 0}">
    <flag contact="disable"/>
  </option>
  <worldbody>
    {''.join(sites['ground'])}
    <body name="upper_arm"{f' euler="0 0 {qs!r}"' if weld else ''}>
      {'' if weld else '<joint name="shoulder" type="hinge" axis="0 0 1"/>'}
      <inertial pos="0 {-ua['com']!r} 0" mass="{ua['mass']!r}" diaginertia="{ua['inertia']!r} {ua['inertia']!r} {ua['inertia']!r}"/>
      {''.join(sites['upper_arm'])}
      <body name="forearm" pos="0 {-ua['length']!r} 0">
        <joint name="elbow" type="hinge" axis="0 0 1"/>
        <inertial pos="0 {-fa['com']!r} 0" mass="{fa['mass']!r}" diaginertia="{fa['inertia']!r} {fa['inertia']!r} {fa['inertia']!r}"/>
        {''.join(sites['forearm'])}
      </body>
    </body>
  </worldbody>
  {'' if weld else f'<equality><joint joint1="shoulder" polycoef="{qs!r} 0 0 0 0" solref="0.005 1"/></equality>'}
  <tendon>{''.join(tendons)}</tendon>
  <actuator>{''.join(actuators)}</actuator>
</mujoco>"""
    return xml, info


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("card")
    ap.add_argument("--grid", type=float, default=0.01)
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--settings",
                    default="Euler:1e-2,Euler:5e-3,Euler:2e-3,Euler:1e-3,Euler:5e-4,Euler:2e-4,"
                            "Euler:1e-4,implicitfast:2e-3,implicitfast:1e-3,RK4:1e-2,RK4:5e-3,"
                            "RK4:2e-3,RK4:1e-3,Euler:2e-3:weld,Euler:1e-3:weld,RK4:1e-2:weld,"
                            "RK4:5e-3:weld,RK4:2e-3:weld",
                    help="INTEGRATOR:STEP[:weld], comma-separated (weld: no shoulder joint)")
    ap.add_argument("--tight", default="RK4:1e-5")
    a = ap.parse_args()
    card = pc.load_card(a.card)
    times = pc.grid(card, a.grid)
    ref = card["reference"]["elbow_angle"]
    if len(ref) != len(times):
        raise SystemExit("the card's reference is on a different grid: rerun peer_timing --card with the same --grid")
    iflex = [m["name"] for m in card["muscles"]].index("Elbow_flexor")
    theta0 = [math.radians(card["shoulder_locked_deg"]), card["initial_angles_rad"][1]]

    def build(setting):
        integ, dt, *rest = setting.split(":")
        weld = rest == ["weld"]
        if rest not in ([], ["weld"]):
            raise SystemExit(f"setting {setting!r}: INTEGRATOR:STEP[:weld]")
        xml, info = mjcf(card, integ, float(dt), weld)
        model = mujoco.MjModel.from_xml_string(xml)
        return model, mujoco.MjData(model), float(dt), info, xml

    def pose(model, ang):
        """qpos for the locked shoulder and elbow angle `ang`."""
        return [theta0[0], ang] if model.nq == 2 else [ang]

    # excitations: our stimulations as steady-state activities, flexor re-balanced here
    model, data, _, info, xml = build(a.tight)
    ex = [[m["excitation_per_phase"][p] for m in card["muscles"]] for p in range(4)]
    elbow_dof = model.jnt_dofadr[model.joint("elbow").id]

    def torque(acts, ang):
        mujoco.mj_resetData(model, data)
        data.qpos[:] = pose(model, ang)
        data.act[:] = acts
        mujoco.mj_forward(model, data)
        return data.qfrc_actuator[elbow_dof]

    targets = {0: theta0[1], 2: math.radians(90.0), 3: math.radians(90.0)}
    for p, ang in targets.items():
        def f(x, p=p, ang=ang):
            acts = list(ex[p])
            acts[iflex] = x
            return torque(acts, ang)
        ex[p][iflex] = pc.bisect(f, 0.0, 1.0, tol=1e-12)

    # path check against our l_MTU and moment arms (moment arm = actuator_moment / 1)
    path_check = []
    for i, m in enumerate(card["muscles"]):
        wl, wr = 0.0, 0.0
        def length(ang):
            mujoco.mj_resetData(model, data)
            data.qpos[:] = pose(model, ang)
            mujoco.mj_forward(model, data)
            return data.ten_length[i]
        for pt in m["path_check"]:
            ang, h = math.radians(pt["elbow_deg"]), 1e-6
            wl = max(wl, abs(length(ang) - pt["l_mtu"]))
            # our moment arm is -dl/dθ (central difference here)
            r = -(length(ang + h) - length(ang - h)) / (2 * h)
            wr = max(wr, abs(r - pt["moment_arm_elbow"]))
        path_check.append({"name": m["name"], "max_dl_mtu_m": wl, "max_dr_elbow_m": wr})

    def runner(setting):
        model, data, dt, _, _ = build(setting)
        ie = model.jnt_qposadr[model.joint("elbow").id]
        q0 = pose(model, theta0[1])
        per = round(a.grid / dt)
        if abs(per * dt - a.grid) > 1e-12 * a.grid:
            raise SystemExit(f"step {dt} does not divide the grid {a.grid}")
        phases = [pc.phase_of(card, t) for t in times[:-1]]
        ctrls = [np.array(ex[p]) for p in range(4)]
        shoulder_dev = [0.0]

        def run():
            mujoco.mj_resetData(model, data)
            data.qpos[:] = q0
            data.act[:] = ex[0]
            out = [data.qpos[ie]]
            dev = 0.0
            for p in phases:
                data.ctrl[:] = ctrls[p]
                mujoco.mj_step(model, data, nstep=per)
                out.append(data.qpos[ie])
                if model.nq == 2:
                    dev = max(dev, abs(data.qpos[0] - theta0[0]))
            shoulder_dev[0] = dev
            return out
        return run, shoulder_dev

    # each shoulder variant against its own tight run (the equality lock is soft: it is
    # part of that model, the weld is another model)
    tights = {}

    def tight_for(weld):
        if weld not in tights:
            run_t, dev_t = runner(a.tight + (":weld" if weld else ""))
            tights[weld] = (run_t(), dev_t[0])
        return tights[weld]

    tight, tight_dev = tight_for(False)
    # the tight setting at twice its step against itself bounds the reference's own error
    ti, tdt = a.tight.split(":")[:2]
    tight_check = pc.max_abs_diff(runner(f"{ti}:{2 * float(tdt)!r}")[0](), tight)
    rows = []
    for s in a.settings.split(","):
        run, dev = runner(s)
        t = pc.time_runs(run, a.repeats)
        integ, dt, *rest = s.split(":")
        own_tight = tight_for(bool(rest))[0]
        shoulder = "welded" if rest else "hinge + equality lock"
        rows.append(pc.row(f"MuJoCo {mujoco.__version__}", f"{integ}, shoulder {shoulder}",
                           f"{integ} dt {float(dt):g} s",
                           pc.max_abs_diff(t["result"], own_tight), t, card["duration"], ref,
                           step=float(dt), shoulder=shoulder, shoulder_drift_rad=dev[0]))
    pc.emit({"peer": "mujoco", "available": True, "version": mujoco.__version__,
             "tight": a.tight, "tight_check_rad": tight_check, "grid_s": a.grid, "repeats": a.repeats,
             "q_ref": Q_REF, "excitation_per_phase": ex, "muscles": info,
             "path_check": path_check,
             "tight_final_angle_deg": math.degrees(tight[-1]),
             "tight_max_dev_from_arm26_rad": pc.max_abs_diff(tight, ref),
             "tight_shoulder_drift_rad": tight_dev,
             "weld_vs_lock_tight_rad": pc.max_abs_diff(tight_for(True)[0], tight),
             "tight_trajectory": tight, "rows": rows})


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception as e:
        pc.emit({"peer": "mujoco", "available": True, "failed": True,
                 "error": f"{e!r}", "traceback": traceback.format_exc()})
        sys.exit(1)
