"""Shared by the Python peers of the benchmark (benches/peers/): the model card written by
`peer_timing --card`, our muscle curves (for fitting the peers' curves to them), the
protocol (grid, phases), timing and the JSON result line.

Everything numeric about our arm comes from the card, i.e. from `ArmParams::default()`.
"""
import json
import math
import statistics
import time


def load_card(path):
    with open(path) as f:
        return json.load(f)


def grid(card, dt):
    n = round(card["duration"] / dt)
    if abs(n * dt - card["duration"]) > 1e-9 or n < 1:
        raise SystemExit(f"grid {dt} must divide {card['duration']} s into whole steps")
    return [k * dt for k in range(n + 1)]


def phase_of(card, t):
    """Index of the stimulation phase that holds on [t, next grid point) (left-closed)."""
    return sum(1 for s in card["switch_times"] if t >= s - 1e-12)


# --- our curves (model-spec §1), to fit the peers' curves to ---------------------------

def f_isom(m, l_rel):
    fl = m["force_length"]
    if l_rel >= 1.0:
        w, nu = fl["delta_w_des"], fl["nu_des"]
    else:
        w, nu = fl["delta_w_asc"], fl["nu_asc"]
    return math.exp(-abs((l_rel - 1.0) / w) ** nu)


def pee_rel(m, l_rel):
    """F_PEE / F_max at l_CE = l_rel * l_opt."""
    p, fl = m["pee"], m["force_length"]
    x = l_rel - p["l_pee0_rel"]
    if x <= 0:
        return 0.0
    return p["f_pee"] * (x / (fl["delta_w_des"] + 1.0 - p["l_pee0_rel"])) ** p["nu_pee"]


def pee_strain_at_one(m):
    """Fibre strain (l_rel - 1) at which our PEE reaches F_max, and its slope there."""
    p, fl = m["pee"], m["force_length"]
    span = fl["delta_w_des"] + 1.0 - p["l_pee0_rel"]
    x = (1.0 / p["f_pee"]) ** (1.0 / p["nu_pee"]) * span
    return p["l_pee0_rel"] + x - 1.0, p["nu_pee"] / x


def fv_isometric_slope(m, q, l_rel):
    """Our d(F_CE/F_isometric)/d(v_CE/l_opt) at v = 0 for activity q (spec §1.4): the
    concentric Hill constants scale with q, the peers' curves do not, so we match this slope
    at one representative activity."""
    h = m["hill"]
    fi = f_isom(m, l_rel)
    a_rel = h["a_rel0"] * (1 + 3 * q) / 4 * (1.0 if l_rel < 1 else fi)
    b_rel = h["b_rel0"] * (3 + 4 * q) / 7
    return (q * fi + a_rel) / (q * fi * b_rel)


def max_abs_diff(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def bisect(f, lo, hi, tol=1e-10, it=200):
    flo, fhi = f(lo), f(hi)
    if flo == 0:
        return lo
    if fhi == 0:
        return hi
    if (flo > 0) == (fhi > 0):
        raise ValueError(f"no sign change on [{lo}, {hi}]: {flo}, {fhi}")
    for _ in range(it):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
        if hi - lo < tol:
            break
    return 0.5 * (lo + hi)


def time_runs(run, repeats):
    """`repeats` calls of run() after one warm-up; returns a dict with the median and the
    smallest wall time, the median process CPU time (less sensitive to other jobs on a
    shared machine) and the last result."""
    result = run()
    walls, cpus = [], []
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        result = run()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return {"wall": statistics.median(walls), "wall_min": min(walls),
            "cpu": statistics.median(cpus), "result": result}


def row(peer, variant, setting, accuracy, t, duration, reference, **extra):
    angles = t["result"]
    wall = t["wall"]
    r = {
        "peer": peer,
        "variant": variant,
        "setting": setting,
        "accuracy_rad": accuracy,
        "wall_median_s": wall,
        "wall_min_s": t["wall_min"],
        "cpu_median_s": t["cpu"],
        "sim_per_wall": duration / wall,
        "sim_per_cpu": duration / t["cpu"] if t["cpu"] > 0 else None,
        "final_angle_deg": math.degrees(angles[-1]),
        "peak_angle_deg": math.degrees(max(angles)),
        "max_dev_from_arm26_rad": max_abs_diff(angles, reference),
    }
    r.update(extra)
    return r


def emit(obj):
    print(json.dumps(obj), flush=True)
