"""Independent importers in CI: fmpy validate, fmutool -check, and fmpy simulate of the
reference flexion compared with the native run (1e-9 rad).

usage: python tests/fmpy/check_fmu.py FMU NATIVE_CSV FMPY_INPUT_CSV WORKDIR
"""
import csv
import os
import subprocess
import sys


def run(cmd):
    print("$", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    print(p.stdout + p.stderr, flush=True)
    return p


def main():
    fmu, native_csv, input_csv, work = sys.argv[1:5]
    bindir = os.path.dirname(sys.executable)
    failures = 0

    p = run([os.path.join(bindir, "fmpy"), "validate", fmu])
    if p.returncode != 0 or "No problems found" not in p.stdout:
        print("FAIL: fmpy validate")
        failures += 1

    p = run([os.path.join(bindir, "fmutool"), "-input", fmu, "-check"])
    if p.returncode != 0 or "No semantic error" not in (p.stdout + p.stderr):
        print("FAIL: fmutool -check")
        failures += 1

    out = os.path.join(work, "fmpy_reference_flexion.csv")
    p = run([os.path.join(bindir, "fmpy"), "simulate", fmu, "--input-file", input_csv,
             "--output-interval", "0.001", "--stop-time", "1", "--output-file", out,
             "--output-variables", "elbow.angle"])
    if p.returncode != 0:
        print("FAIL: fmpy simulate")
        return 1
    with open(out) as f:
        rows = list(csv.DictReader(f))
    with open(native_csv) as f:
        native = list(csv.DictReader(f))
    if len(rows) != len(native):
        print(f"FAIL: fmpy wrote {len(rows)} rows, the native run {len(native)}")
        return 1
    worst = 0.0
    for a, b in zip(rows, native):
        ta, tb = float(a["time"]), float(b["time"])
        if abs(ta - tb) > 1e-12:
            print(f"FAIL: time {ta} vs {tb}")
            return 1
        worst = max(worst, abs(float(a["elbow.angle"]) - float(b["elbow.angle"])))
    print(f"fmpy vs native: worst elbow-angle difference {worst:.3e} rad over {len(rows)} points")
    if worst > 1e-9:
        print("FAIL: fmpy simulate differs from the native run by more than 1e-9 rad")
        failures += 1
    print(f"{3 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
