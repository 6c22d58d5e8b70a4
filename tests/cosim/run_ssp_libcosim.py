#!/usr/bin/env python3
"""Runs SSP packages in libcosim (DNV's co-simulation library, through libcosimpy) on a
fixed communication grid and writes the arm's elbow angle, velocity and acceleration at
every communication point to CSV.

    run_ssp_libcosim.py SYSTEM.ssp OUT.csv [SYSTEM2.ssp OUT2.csv ...] [--step 0.001] [--stop T]
                        [--set COMPONENT.NAME=VALUE ...]

Each SSP (written by `arm26-fmu --ssp`) is unpacked into a temporary folder and loaded with
`CosimExecution.from_ssp_file` (the SystemStructure.ssd: components, connections, the
parameter sets of resources/*.ssv, which libcosim applies in initialization mode). The step
is given explicitly (integer nanoseconds; default 1 ms) and the stop time is the SSD's
DefaultExperiment stopTime unless --stop is given. If the SSP holds
resources/pulse_scenario.json (a libcosim scenario: SSP 1.0 has no signal sources), it is
loaded into a scenario manager before the run, so its events (a bias on the arm's
elbow.external_torque) fire at their grid points. `--set arm.elbow.extra_inertia=0.139`
changes a Real start value of a component (libcosim's initial value, set after the
parameter sets: a static perturbation without another SSP).

The component whose outputs are written is `arm` (Arm26.fmu). Numbers are written with
repr(), which reads back exactly. libcosim's fixed-step algorithm steps every component and
then transfers the outputs to the connected inputs (Jacobi order).
"""

import argparse
import csv
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
COLUMNS = ["elbow.angle", "elbow.velocity", "elbow.acceleration"]


def stop_time(ssd_path):
    """The DefaultExperiment stopTime of the SSD [s], or None."""
    root = ET.parse(ssd_path).getroot()
    exp = root.find(f"{{{SSD_NS}}}DefaultExperiment")
    if exp is None or exp.get("stopTime") is None:
        return None
    return float(exp.get("stopTime"))


def samples(observer, index, vr, last_step):
    """Every sample of a time series from step 0 to last_step: (times [ns], values).

    libcosimpy's reader returns one sample fewer than asked for, so it is read in chunks
    until nothing more comes back."""
    times, values = [], []
    step = 0
    while step <= last_step:
        t, steps, v = observer.time_series_real_samples(index, vr, step, last_step - step + 2)
        if not t:
            break
        times.extend(t)
        values.extend(v)
        step = steps[-1] + 1
    return times, values


def run(ssp, out, step, stop, overrides):
    with tempfile.TemporaryDirectory(prefix="arm26-ssp-") as tmp:
        with zipfile.ZipFile(ssp) as z:
            for name in z.namelist():
                if name.startswith("/") or ".." in name.split("/"):
                    sys.exit(f"{ssp}: refusing the archive entry {name!r}")
            z.extractall(tmp)
        ssd = os.path.join(tmp, "SystemStructure.ssd")
        if not os.path.isfile(ssd):
            sys.exit(f"{ssp}: no SystemStructure.ssd at the root of the archive")
        t_stop = stop if stop is not None else stop_time(ssd)
        if t_stop is None:
            sys.exit(f"{ssp}: the SSD has no DefaultExperiment stopTime; pass --stop")
        step_ns = round(step * 1e9)
        n = round(t_stop / step)
        ex = CosimExecution.from_ssp_file(ssd, step_size=step_ns)
        arm = ex.slave_index_from_instance_name("arm")
        if arm is None or arm < 0:
            sys.exit(f"{ssp}: no component named arm")
        refs = {v.name.decode(): v.reference for v in ex.slave_variables(arm)}
        for comp, name, value in overrides:
            index = ex.slave_index_from_instance_name(comp)
            if index is None or index < 0:
                sys.exit(f"{ssp}: --set: no component named {comp}")
            own = {v.name.decode(): v.reference for v in ex.slave_variables(index)}
            if name not in own:
                sys.exit(f"{ssp}: --set: {comp} has no variable {name!r}")
            if not ex.real_initial_value(index, own[name], value):
                sys.exit(f"{ssp}: --set {comp}.{name}={value} refused by libcosim")
        missing = [c for c in COLUMNS if c not in refs]
        if missing:
            sys.exit(f"{ssp}: the arm has no variable {missing}")
        observer = CosimObserver.create_time_series(buffer_size=n + 10)
        ex.add_observer(observer)
        for c in COLUMNS:
            observer.start_time_series(arm, refs[c], CosimVariableType.REAL)
        scenario = os.path.join(tmp, "resources", "pulse_scenario.json")
        if os.path.isfile(scenario):
            manager = CosimManipulator.create_scenario_manager()
            ex.add_manipulator(manager)
            if not ex.load_scenario(manager, scenario):
                sys.exit(f"{ssp}: libcosim could not load {scenario}")
        if not ex.simulate_until(n * step_ns):
            sys.exit(f"{ssp}: the simulation failed (libcosim status {ex.status()})")
        series = [samples(observer, arm, refs[c], n) for c in COLUMNS]
    times = series[0][0]
    if len(times) != n + 1 or any(len(s[0]) != n + 1 for s in series):
        sys.exit(f"{ssp}: {len(times)} samples, expected {n + 1}")
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + COLUMNS)
        for k in range(n + 1):
            if times[k] != k * step_ns:
                sys.exit(f"{ssp}: sample {k} at {times[k]} ns, expected {k * step_ns}")
            w.writerow([repr(k * step)] + [repr(s[1][k]) for s in series])
    print(f"{ssp}: {n} steps of {step} s -> {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("pairs", nargs="+", help="SYSTEM.ssp OUT.csv, one pair or more")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    ap.add_argument("--stop", type=float, default=None, help="stop time [s]")
    ap.add_argument("--set", action="append", default=[], metavar="COMPONENT.NAME=VALUE",
                    help="a Real start value")
    a = ap.parse_args()
    overrides = []
    for s in a.set:
        target, _, text = s.partition("=")
        comp, _, name = target.partition(".")
        try:
            overrides.append((comp, name, float(text)))
        except ValueError:
            ap.error(f"--set {s!r}: expected COMPONENT.NAME=VALUE with a number")
        if not comp or not name:
            ap.error(f"--set {s!r}: expected COMPONENT.NAME=VALUE")
    if len(a.pairs) % 2:
        ap.error("give SYSTEM.ssp OUT.csv pairs")
    if not a.step > 0:
        ap.error(f"--step {a.step} must be > 0")
    log_output_level(CosimLogLevel.WARNING)
    for ssp, out in zip(a.pairs[::2], a.pairs[1::2]):
        run(ssp, out, a.step, a.stop, overrides)


if __name__ == "__main__":
    main()
