"""Arm26.fmu through fmpy 0.3.32 (benches/peers/README.md): the reference flexion at several
tolerances (fmi2SetupExperiment's tolerance, which the FMU uses as its relative tolerance,
absolute 1e-3 of it), two ways:

- `simulate_fmu`: fmpy's one-call API on the extracted FMU with the model description read
  once (per call: load the library, instantiate, simulate, free), the way a user scripts it;
- `FMU2Slave loop`: one instance, per run fmi2Reset → setup → initialise → per grid step
  setReal/doStep/getReal, the cheapest way fmpy offers.

Accuracy of each against the same way's run at the tight tolerance. Prints one JSON line.

usage: python fmpy_arm26.py FMU CARD [--grid 0.01] [--repeats 21] [--rtols 1e-3,...] [--tight 1e-12]
"""
import argparse
import math
import sys
import traceback

import peer_common as pc

try:
    import numpy as np
    import fmpy
    from fmpy import extract, read_model_description, simulate_fmu
    from fmpy.fmi2 import FMU2Slave
except Exception as e:  # reported, not faked
    pc.emit({"peer": "fmpy", "available": False, "error": f"import fmpy: {e!r}"})
    sys.exit(0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fmu")
    ap.add_argument("card")
    ap.add_argument("--grid", type=float, default=0.01)
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--rtols", default="1e-3,1e-4,1e-5,1e-6,1e-7,1e-8")
    ap.add_argument("--tight", type=float, default=1e-12)
    a = ap.parse_args()
    card = pc.load_card(a.card)
    times = pc.grid(card, a.grid)
    ref = card["reference"]["elbow_angle"]
    if len(ref) != len(times):
        raise SystemExit("the card's reference is on a different grid: rerun peer_timing --card with the same --grid")
    names = [m["name"] for m in card["muscles"]]
    phases = card["stimulation_per_phase"]

    unzipdir = extract(a.fmu)
    md = read_model_description(unzipdir)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    stim_vr = [vr[f"{n}.u"] for n in names]
    elbow_vr = vr["elbow.angle"]

    # one input row per grid point, the value held until the next (fmpy interpolates
    # linearly between rows, so a row per communication point holds the value exactly)
    # the other inputs (joint torques, damping, inertia) at 0, so fmpy does not warn
    others = [v.name for v in md.modelVariables
              if v.causality == "input" and v.name not in {f"{n}.u" for n in names}]
    dtype = ([("time", np.float64)] + [(f"{n}.u", np.float64) for n in names]
             + [(o, np.float64) for o in others])
    signals = np.array([tuple([t] + list(phases[pc.phase_of(card, t)]) + [0.0] * len(others))
                        for t in times], dtype=dtype)

    def run_simulate(rtol):
        r = simulate_fmu(unzipdir, model_description=md, start_time=0.0,
                         stop_time=card["duration"], relative_tolerance=rtol,
                         output_interval=a.grid, input=signals, output=["elbow.angle"],
                         fmi_type="CoSimulation")
        if len(r) != len(times) or abs(r["time"][-1] - times[-1]) > 1e-9:
            raise RuntimeError(f"simulate_fmu returned {len(r)} rows ending at {r['time'][-1]}")
        return [float(x) for x in r["elbow.angle"]]

    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="peer")
    slave.instantiate()

    def run_loop(rtol):
        slave.reset()
        slave.setupExperiment(tolerance=rtol, startTime=0.0, stopTime=card["duration"])
        slave.enterInitializationMode()
        slave.setReal(stim_vr, phases[0])
        slave.exitInitializationMode()
        out = [slave.getReal([elbow_vr])[0]]
        for t0, t1 in zip(times[:-1], times[1:]):
            slave.setReal(stim_vr, phases[pc.phase_of(card, t0)])
            slave.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            out.append(slave.getReal([elbow_vr])[0])
        slave.terminate()
        return out

    tight = {"simulate_fmu": run_simulate(a.tight), "FMU2Slave loop": run_loop(a.tight)}
    rows = []
    for rtol in [float(x) for x in a.rtols.split(",")]:
        for variant, run in (("FMU2Slave loop", run_loop), ("simulate_fmu", run_simulate)):
            t = pc.time_runs(lambda: run(rtol), a.repeats)
            rows.append(pc.row(f"Arm26.fmu (fmpy {fmpy.__version__})", variant,
                               f"tolerance {rtol:g} (atol {1e-3 * rtol:g})",
                               pc.max_abs_diff(t["result"], tight[variant]), t,
                               card["duration"], ref, rtol=rtol))
    slave.freeInstance()
    pc.emit({"peer": "fmpy", "available": True, "version": fmpy.__version__,
             "grid_s": a.grid, "repeats": a.repeats, "tight_rtol": a.tight,
             "tight_vs_arm26_native_tight_rad": pc.max_abs_diff(tight["FMU2Slave loop"], ref),
             "simulate_fmu_tight_vs_loop_tight_rad": pc.max_abs_diff(tight["simulate_fmu"],
                                                                     tight["FMU2Slave loop"]),
             "rows": rows})


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception as e:
        pc.emit({"peer": "fmpy", "available": True, "failed": True,
                 "error": f"{e!r}", "traceback": traceback.format_exc()})
        sys.exit(1)
