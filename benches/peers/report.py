"""Collects the JSON lines of the peer benchmark (target/peers/*.json) into one table:
printed, and written as target/peers/peers.md and peers.csv.

usage: python report.py OUTDIR [--wall SECONDS]
"""
import csv
import json
import math
import os
import platform
import sys
import time

MODEL = {
    "native": "ours: Haeufle 2014 MTU (CE, PEE, SEE, SDE), Hatze activation, via-ellipse slots; "
              "BS3 / Dopri5 by tolerance (Rosenbrock fallback), 16 states",
    "fmu-rust-master": "same plant through Arm26.fmu, arm26::master importer, fmi2DoStep per grid step",
    "FMU2Slave loop": "same FMU, fmpy FMU2Slave: one instance, fmi2Reset per run, Python loop",
    "simulate_fmu": "same FMU, fmpy simulate_fmu per run (load, instantiate, free)",
    "opensim": "Millard2012 muscles (compliant tendon, fibre damping 0.1), first-order activation, "
               "via points for the slots, shoulder a locked coordinate",
    "mujoco": "MuJoCo muscles (rigid tendon, FLV curves), first-order activation, spatial tendons "
              "through sites for the slots",
}

PEERS = ["arm26", "fmpy", "opensim", "mujoco"]


def load(outdir, peer):
    path = os.path.join(outdir, f"{peer}.json")
    pip_log = os.path.join(outdir, f"{peer}.pip.log")
    try:
        with open(path) as f:
            lines = [ln for ln in f.read().splitlines() if ln.strip().startswith("{")]
        d = json.loads(lines[-1])
    except (OSError, IndexError, ValueError) as e:
        d = {"peer": peer, "available": False, "error": f"no result ({e})"}
    if not d.get("available", True) or d.get("failed"):
        if os.path.exists(pip_log):
            with open(pip_log) as f:
                errs = [ln.strip() for ln in f if "ERROR" in ln or "error" in ln.lower()]
            if errs:
                d["pip_error"] = " | ".join(errs[-3:])
    return d


def fmt(x, spec):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def main():
    outdir = sys.argv[1]
    wall_total = None
    if "--wall" in sys.argv:
        wall_total = float(sys.argv[sys.argv.index("--wall") + 1])
    data = {p: load(outdir, p) for p in PEERS}

    rows, problems = [], []
    a = data["arm26"]
    for r in a.get("rows", []):
        rows.append({"peer": r["peer"], "group": r["peer"], "model": MODEL[r["variant"]],
                     "setting": f"rtol {r['rtol']:g}, atol {r['atol']:g}",
                     "accuracy_rad": r["accuracy_rad"], "sim_per_wall": r["sim_per_wall"],
                     "sim_per_wall_best": 1.0 / r["wall_min_s"], "sim_per_cpu": r.get("sim_per_cpu"),
                     "dev_arm26_rad": None,
                     "final_deg": r["final_angle_deg"]})
    for peer in ("fmpy", "opensim", "mujoco"):
        d = data[peer]
        if not d.get("available", True) or d.get("failed"):
            problems.append((peer, d.get("pip_error") or d.get("error", "unknown")))
            continue
        for r in d["rows"]:
            group = r["peer"] + (f" ({r['variant']})" if peer != "opensim" else "")
            if peer == "mujoco":
                group = r["peer"] + (" (shoulder welded)" if "welded" in r["variant"]
                                     else " (shoulder hinge + lock)")
            model = MODEL[r["variant"]] if peer == "fmpy" else MODEL[peer]
            if peer == "mujoco":
                model += "; shoulder " + r["shoulder"]
            rows.append({"peer": r["peer"] + ("" if peer == "opensim" else f" {r['variant']}"),
                         "group": group, "model": model, "setting": r["setting"],
                         "accuracy_rad": r["accuracy_rad"], "sim_per_wall": r["sim_per_wall"],
                         "sim_per_wall_best": 1.0 / r["wall_min_s"],
                         "sim_per_cpu": r.get("sim_per_cpu"),
                         "dev_arm26_rad": r["max_dev_from_arm26_rad"],
                         "final_deg": r["final_angle_deg"]})

    native = [r for r in rows if r["group"] == "Arm26 native"]

    def matched_native(acc, key="sim_per_wall"):
        ok = [n for n in native if n["accuracy_rad"] <= acc * (1 + 1e-9) and n[key]]
        if ok:
            return max(ok, key=lambda n: n[key]), True
        if native:
            return min(native, key=lambda n: n["accuracy_rad"]), False
        return None, False

    default = next((n for n in native if n["setting"].startswith("rtol 1e-06,")), None)
    for r in rows:
        r["ratio_default"] = r["sim_per_wall"] / default["sim_per_wall"] if default else None
        n, ok = matched_native(r["accuracy_rad"])
        r["ratio"] = r["sim_per_wall"] / n["sim_per_wall"] if n else None
        nc, _ = matched_native(r["accuracy_rad"], "sim_per_cpu")
        r["ratio_cpu"] = (r["sim_per_cpu"] / nc["sim_per_cpu"]
                          if nc and r["sim_per_cpu"] and nc["sim_per_cpu"] else None)
        r["ratio_against"] = (n["setting"] + ("" if ok else " (less accurate than this row)")) if n else ""

    head = ["peer", "model", "setting", "accuracy: max abs Δθ_e vs own tight run [rad]",
            "sim s / wall s (median)", "sim s / wall s (best)", "sim s / CPU s (median)",
            "÷ Arm26 native at matched accuracy (wall)", "(CPU)", "Arm26 native row matched (wall)",
            "÷ Arm26 native at its default (rtol 1e-6)",
            "max abs(θ_e − θ_e,Arm26) [rad]", "θ_e(1 s) [°]"]

    def cells(r):
        return [r["peer"], r["model"], r["setting"], fmt(r["accuracy_rad"], ".2e"),
                fmt(r["sim_per_wall"], ".1f"), fmt(r["sim_per_wall_best"], ".1f"),
                fmt(r["sim_per_cpu"], ".1f"),
                fmt(r["ratio"], ".3g"), fmt(r["ratio_cpu"], ".3g"), r["ratio_against"],
                fmt(r["ratio_default"], ".3g"),
                fmt(r["dev_arm26_rad"], ".3f"), fmt(r["final_deg"], ".1f")]

    # the fastest setting of each group at each accuracy level
    groups = []
    for r in rows:
        if r["group"] not in groups:
            groups.append(r["group"])
    levels = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7]
    def summarise(key):
        out = []
        for g in groups:
            line = [g]
            for lv in levels:
                ok = [r for r in rows if r["group"] == g and r["accuracy_rad"] <= lv and r[key]]
                if ok:
                    best = max(ok, key=lambda r: r[key])
                    line.append(f"{best[key]:.1f} ({best['setting']})")
                else:
                    line.append("–")
            out.append(line)
        return out
    summary = summarise("sim_per_wall")
    summary_cpu = summarise("sim_per_cpu")

    info = []
    load1 = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), "?")
    except OSError:
        cpu = platform.processor()
    info.append(f"machine: {os.cpu_count()} cores, {cpu}, load average {load1:.2f} at the end "
                "(the cores are shared: 'best' is the fastest repeat, CPU the process CPU time)")
    if a.get("grid_s"):
        info.append(f"protocol: the 1 s reference flexion, elbow angle compared on a {a['grid_s']} s grid; "
                    f"Arm26/FMU/fmpy repeats {a.get('repeats')}, "
                    f"OpenSim {data['opensim'].get('repeats', '–')}, MuJoCo {data['mujoco'].get('repeats', '–')}")
        info.append(f"tight runs: Arm26 rtol {a.get('tight_rtol')} (10× looser differs by "
                    f"{fmt(a.get('tight_check_rad'), '.1e')} rad); "
                    f"OpenSim RK-Merson {data['opensim'].get('tight_accuracy', '–')} "
                    f"(10× looser: {fmt(data['opensim'].get('tight_check_rad'), '.1e')} rad); "
                    f"MuJoCo {data['mujoco'].get('tight', '–')} "
                    f"(2× step: {fmt(data['mujoco'].get('tight_check_rad'), '.1e')} rad)")
    for peer, key in (("opensim", "version"), ("mujoco", "version"), ("fmpy", "version")):
        if data[peer].get(key):
            info.append(f"{peer}: {data[peer][key]}")
    if data["fmpy"].get("tight_vs_arm26_native_tight_rad") is not None:
        info.append("Arm26.fmu (fmpy, Rust master) vs native, tight runs: "
                    f"{data['fmpy']['tight_vs_arm26_native_tight_rad']:.1e} / "
                    f"{(a.get('fmu') or {}).get('tight_vs_native_tight_rad', float('nan')):.1e} rad")
    for peer in ("opensim", "mujoco"):
        d = data[peer]
        if d.get("path_check"):
            worst = max(d["path_check"], key=lambda p: p["max_dr_elbow_m"])
            info.append(f"{peer} paths vs ours (60/75/90°): worst l_MTU {max(p['max_dl_mtu_m'] for p in d['path_check']):.1e} m, "
                        f"worst elbow moment arm {worst['max_dr_elbow_m']:.1e} m ({worst['name']})")
        if d.get("tight_final_angle_deg") is not None:
            info.append(f"{peer} tight run: θ_e(1 s) = {d['tight_final_angle_deg']:.1f}° "
                        f"(ours {a.get('tight_native', {}).get('final_angle_deg', float('nan')):.1f}°), "
                        f"max deviation from our trajectory {d['tight_max_dev_from_arm26_rad']:.3f} rad")
    if wall_total is not None:
        info.append(f"whole run (venv check, build, all peers): {wall_total:.0f} s wall")
    for peer, err in problems:
        info.append(f"UNAVAILABLE {peer}: {err}")

    # --- print --------------------------------------------------------------------------
    widths = [max(len(h), *(len(c) for c in col)) if rows else len(h)
              for h, col in zip(head, zip(*[cells(r) for r in rows]) if rows else [[]] * len(head))]
    short = [0, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12]  # the terminal table leaves out the long columns
    print("  ".join(head[i][:40].ljust(min(widths[i], 40)) for i in short))
    for r in rows:
        c = cells(r)
        print("  ".join(c[i][:40].ljust(min(widths[i], 40)) for i in short))
    print()
    for title, summ in (("sim s / wall s (median)", summary), ("sim s / CPU s (median)", summary_cpu)):
        print(f"fastest setting per accuracy level, {title}:")
        print("  ".join(["peer".ljust(38)] + [f"≤{lv:g} rad".ljust(30) for lv in levels]))
        for line in summ:
            print("  ".join([line[0][:38].ljust(38)] + [c[:30].ljust(30) for c in line[1:]]))
        print()
    print()
    for i in info:
        print(i)

    # --- files --------------------------------------------------------------------------
    with open(os.path.join(outdir, "peers.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["peer", "model", "setting", "accuracy_rad", "sim_per_wall_median",
                    "sim_per_wall_best", "sim_per_cpu_median", "ratio_to_arm26_native_matched",
                    "ratio_to_arm26_native_matched_cpu", "arm26_native_matched",
                    "ratio_to_arm26_native_default", "max_dev_from_arm26_rad", "final_angle_deg"])
        for r in rows:
            w.writerow([r["peer"], r["model"], r["setting"], r["accuracy_rad"], r["sim_per_wall"],
                        r["sim_per_wall_best"], r["sim_per_cpu"], r["ratio"], r["ratio_cpu"],
                        r["ratio_against"], r["ratio_default"], r["dev_arm26_rad"], r["final_deg"]])
        for peer, err in problems:
            w.writerow([peer, "unavailable", err] + [""] * 10)
    with open(os.path.join(outdir, "peers.md"), "w") as f:
        f.write("# Peer benchmark: the 1 s reference flexion\n\n")
        f.write(f"`benches/peers/run.sh`, {time.strftime('%Y-%m-%d %H:%M %Z')}. Speeds are simulated "
                "seconds per wall second; accuracy is the largest elbow-angle difference on the grid "
                "from the same peer's own tight run. Details: benches/peers/README.md.\n\n")
        f.write("| " + " | ".join(head) + " |\n|" + "---|" * len(head) + "\n")
        for r in rows:
            f.write("| " + " | ".join(cells(r)) + " |\n")
        for title, summ in (("sim s / wall s, median", summary), ("sim s / CPU s, median", summary_cpu)):
            f.write(f"\n## Fastest setting per accuracy level ({title})\n\n")
            f.write("| peer | " + " | ".join(f"≤ {lv:g} rad" for lv in levels) + " |\n")
            f.write("|---|" + "---|" * len(levels) + "\n")
            for line in summ:
                f.write("| " + " | ".join(line) + " |\n")
        f.write("\n" + "\n".join(f"- {i}" for i in info) + "\n")


if __name__ == "__main__":
    main()
