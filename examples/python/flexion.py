#!/usr/bin/env python3
"""The reference flexion of the committed control setting and its inertia + perturbation,
run in fmpy: Arm26.fmu driven by Controller.fmu (triphasic open loop + 50 ms spindle
reflex), the elbow angle plotted with matplotlib.

    python examples/python/flexion.py [--ssp target/ssp/Arm26_Controller.ssp]
                                      [--params params/control.json] [--out target/python]

Both FMUs and their parameter values come from the SSP that `arm26-fmu --ssp` writes from
the control setting (resources/Arm26.fmu, resources/Controller.fmu, resources/arm.ssv,
resources/controller.ssv); the perturbation (the first of `static_perturbations`,
Bhanpuri 2014's inertia increase, added to the robot's inertia) comes from the control
setting file, which must be the one the SSP was written from (its robot inertia is
checked against the SSP's). Writes OUT/flexion.png, OUT/reference.csv and OUT/inertia_plus.csv and prints the
early velocity (the elbow velocity 155 ms after it first exceeds 10 deg/s) of both runs.
Runs headless (MPLBACKEND defaults to Agg).
"""

import argparse
import csv
import json
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

os.environ.setdefault("MPLBACKEND", "Agg")

import matplotlib.pyplot as plt  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

MUSCLES = ["Shoulder_Anteversion", "Shoulder_Retroversion", "Elbow_flexor",
           "Elbow_extensor", "biart_flexor", "biart_extensor"]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
CAST = {"Real": float, "Boolean": lambda s: s == "true", "String": str}


def read_ssp(path, folder):
    """{component: (FMU path, [(name, type, value)])} of an SSP, its FMUs unpacked into folder."""
    out = {}
    with zipfile.ZipFile(path) as z:
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
        for comp in ssd.iter(f"{SSD}Component"):
            fmu = os.path.join(folder, os.path.basename(comp.get("source")))
            with open(fmu, "wb") as f:
                f.write(z.read(comp.get("source")))
            values = []
            for binding in comp.iter(f"{SSD}ParameterBinding"):
                for p in ET.fromstring(z.read(binding.get("source"))).iter(f"{SSV}Parameter"):
                    (v,) = list(p)
                    kind = v.tag.split("}")[1]
                    values.append((p.get("name"), kind, CAST[kind](v.get("value"))))
            out[comp.get("name")] = (fmu, values)
    return out


def instance(path, name):
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


def simulate(system, extra_inertia, stop=1.0, h=1e-3):
    """(t, elbow angle [deg], elbow velocity [deg/s]) of the coupled run."""
    (arm_path, arm_values), (ctrl_path, ctrl_values) = system["arm"], system["controller"]
    arm, avr = instance(arm_path, "arm")
    ctrl, cvr = instance(ctrl_path, "controller")
    setter = {"Real": "setReal", "Boolean": "setBoolean", "String": "setString"}
    for f in (arm, ctrl):
        f.setupExperiment(startTime=0.0, stopTime=stop)
        f.enterInitializationMode()
    for f, vr, values in ((arm, avr, arm_values), (ctrl, cvr, ctrl_values)):
        for name, kind, value in values:
            if f is arm and name == "elbow.extra_inertia":
                value = extra_inertia
            getattr(f, setter[kind])([vr[name]], [value])
    u = [f"{m}.u" for m in MUSCLES]
    sensed = [f"{m}.{x}" for x in ("l_CE", "v_CE") for m in MUSCLES]
    a_u, c_u = [avr[n] for n in u], [cvr[n] for n in u]
    a_s, c_s = [avr[n] for n in sensed], [cvr[n] for n in sensed]
    out = [avr["elbow.angle"], avr["elbow.velocity"]]
    for f in (arm, ctrl):
        f.exitInitializationMode()
    n = round(stop / h)
    t, angle, velocity = [], [], []
    for k in range(n + 1):
        th, om = arm.getReal(out)
        t.append(k * h)
        angle.append(math.degrees(th))
        velocity.append(math.degrees(om))
        if k == n:
            break
        arm.setReal(a_u, ctrl.getReal(c_u))
        ctrl.setReal(c_s, arm.getReal(a_s))
        arm.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        ctrl.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    for f in (arm, ctrl):
        f.terminate()
        f.freeInstance()
    return t, angle, velocity


def early_velocity(t, v):
    """The velocity 155 ms after |v| first exceeds 10 deg/s (linear interpolation) [deg/s]."""
    def at(x):
        for k in range(1, len(t)):
            if t[k] >= x:
                w = (x - t[k - 1]) / (t[k] - t[k - 1])
                return v[k - 1] + w * (v[k] - v[k - 1])
        return float("nan")
    for k in range(1, len(v)):
        if abs(v[k]) > 10.0:
            a, b = abs(v[k - 1]), abs(v[k])
            w = min(max((10.0 - a) / (b - a), 0.0), 1.0)
            return at(t[k - 1] + w * (t[k] - t[k - 1]) + 0.155)
    return float("nan")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ssp", default=os.path.join(root, "target/ssp/Arm26_Controller.ssp"))
    ap.add_argument("--params", default=os.path.join(root, "params/control.json"))
    ap.add_argument("--out", default=os.path.join(root, "target/python"))
    a = ap.parse_args()
    if not os.path.isfile(a.ssp):
        sys.exit(f"{a.ssp} not found: write it with `cargo run --release --bin arm26-fmu -- --ssp`")
    with open(a.params) as f:
        setting = json.load(f)
    plus = setting["static_perturbations"][0]
    os.makedirs(a.out, exist_ok=True)
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        system = read_ssp(a.ssp, tmp)
        inertia = dict((n, v) for n, _, v in system["arm"][1])["elbow.extra_inertia"]
        if inertia != setting["robot_inertia"]:
            sys.exit(f"{a.ssp} was written for the robot inertia {inertia} kg m2, {a.params} has "
                     f"{setting['robot_inertia']}: write the SSP from this setting "
                     f"(arm26-fmu --ssp --params {a.params})")
        for key, extra in (("reference", inertia), ("inertia_plus", inertia + plus)):
            runs[key] = simulate(system, extra)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    labels = {"reference": f"reference flexion (robot inertia {inertia} kg m²)",
              "inertia_plus": f"inertia + ({plus:+} kg m²)"}
    for key, (t, angle, velocity) in runs.items():
        ax.plot(t, angle, label=labels[key])
        with open(os.path.join(a.out, f"{key}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "elbow_angle_deg", "elbow_velocity_deg_s"])
            w.writerows(zip(t, angle, velocity))
        print(f"{key}: early velocity {early_velocity(t, velocity):.2f} deg/s, "
              f"final angle {angle[-1]:.2f} deg")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("elbow angle [deg]")
    ax.set_title("Arm26.fmu + Controller.fmu in fmpy, 50 ms spindle reflex")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    png = os.path.join(a.out, "flexion.png")
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
