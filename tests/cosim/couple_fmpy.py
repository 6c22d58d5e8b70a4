#!/usr/bin/env python3
"""Couples Controller.fmu and Arm26.fmu step by step in fmpy (two FMU2Slave instances) on a
fixed communication grid and writes the elbow angle, velocity and acceleration at every
communication point to CSV.

    couple_fmpy.py ARM26.fmu CONTROLLER.fmu SYSTEM.ssp OUT.csv [--set arm.elbow.extra_inertia=0.139 ...]
                   [--step 0.001] [--stop 1.0]

The parameter values are those of the SSP written by `arm26-fmu --ssp`
(Arm26_Controller.ssp: resources/arm.ssv and resources/controller.ssv, bound to the
components `arm` and `controller` in its SystemStructure.ssd); `--set COMPONENT.NAME=VALUE`
changes one (e.g. a static perturbation). Both instances are set up without a tolerance
(Arm26's `tolerance` parameter comes from the parameter set), the values are set in
initialization mode, the controller's outputs u (its open loop at t = 0) are passed to the
arm and the arm's l_CE, v_CE to the controller before fmi2ExitInitializationMode; then at
every communication point t_k = k h the outputs are exchanged (the controller's `<m>.u` ->
the arm's `<m>.u`, the arm's `<m>.l_CE`, `<m>.v_CE` -> the controller's) and both step
from t_k by h. The controller has no direct feedthrough, so the order of the two steps
does not matter.
"""

import argparse
import csv
import sys
import xml.etree.ElementTree as ET
import zipfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

MUSCLES = ["Shoulder_Anteversion", "Shoulder_Retroversion", "Elbow_flexor",
           "Elbow_extensor", "biart_flexor", "biart_extensor"]
COLUMNS = ["elbow.angle", "elbow.velocity", "elbow.acceleration"]
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}


def parameter_sets(ssp):
    """{component name: [(variable, type, value)]} from the SSP's bound .ssv files."""
    out = {}
    with zipfile.ZipFile(ssp) as z:
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
        for comp in ssd.iter(f"{{{NS['ssd']}}}Component"):
            values = []
            for binding in comp.iter(f"{{{NS['ssd']}}}ParameterBinding"):
                ssv = ET.fromstring(z.read(binding.get("source")))
                for p in ssv.iter(f"{{{NS['ssv']}}}Parameter"):
                    (v,) = list(p)
                    kind = v.tag.split("}")[1]
                    text = v.get("value")
                    value = {"Real": float, "Boolean": lambda s: s == "true", "String": str}[kind](text)
                    values.append((p.get("name"), kind, value))
            out[comp.get("name")] = values
    return out


class Slave:
    """One FMU instance with its variables by name."""

    def __init__(self, path, name):
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(path),
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()

    def refs(self, names):
        missing = [n for n in names if n not in self.vr]
        if missing:
            sys.exit(f"{self.md.modelName} has no variable {missing}")
        return [self.vr[n] for n in names]

    def set(self, name, kind, value):
        if name not in self.vr:
            sys.exit(f"{self.md.modelName} has no variable {name!r}")
        if self.types[name] != kind:
            sys.exit(f"{self.md.modelName}.{name} is {self.types[name]}, the value is {kind}")
        setter = {"Real": self.fmu.setReal, "Boolean": self.fmu.setBoolean,
                  "String": self.fmu.setString}[kind]
        setter([self.vr[name]], [value])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("arm")
    ap.add_argument("controller")
    ap.add_argument("ssp")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[], metavar="COMPONENT.NAME=VALUE")
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--stop", type=float, default=1.0)
    a = ap.parse_args()
    if not (a.step > 0 and a.stop > 0):
        ap.error(f"--step {a.step} and --stop {a.stop} must be > 0")

    sets = parameter_sets(a.ssp)
    for s in a.set:
        target, _, text = s.partition("=")
        comp, _, name = target.partition(".")
        if comp not in sets or not name or not text:
            ap.error(f"--set {s!r}: expected COMPONENT.NAME=VALUE with COMPONENT one of {sorted(sets)}")
        try:
            value = float(text)
        except ValueError:
            ap.error(f"--set {s!r}: {text!r} is not a number")
        sets[comp] = [p for p in sets[comp] if p[0] != name] + [(name, "Real", value)]

    arm = Slave(a.arm, "arm")
    ctrl = Slave(a.controller, "controller")
    u = [f"{m}.u" for m in MUSCLES]
    sensed = [f"{m}.{f}" for f in ("l_CE", "v_CE") for m in MUSCLES]
    arm_u, arm_sensed, arm_out = arm.refs(u), arm.refs(sensed), arm.refs(COLUMNS)
    ctrl_u, ctrl_sensed = ctrl.refs(u), ctrl.refs(sensed)

    for s in (arm, ctrl):
        s.fmu.setupExperiment(startTime=0.0, stopTime=a.stop)
        s.fmu.enterInitializationMode()
    for name, kind, value in sets.get("arm", []):
        arm.set(name, kind, value)
    for name, kind, value in sets.get("controller", []):
        ctrl.set(name, kind, value)
    arm.fmu.setReal(arm_u, ctrl.fmu.getReal(ctrl_u))
    ctrl.fmu.setReal(ctrl_sensed, arm.fmu.getReal(arm_sensed))
    for s in (arm, ctrl):
        s.fmu.exitInitializationMode()

    n = round(a.stop / a.step)
    rows = []
    for k in range(n + 1):
        t = k * a.step
        rows.append([t] + arm.fmu.getReal(arm_out))
        if k == n:
            break
        arm.fmu.setReal(arm_u, ctrl.fmu.getReal(ctrl_u))
        ctrl.fmu.setReal(ctrl_sensed, arm.fmu.getReal(arm_sensed))
        arm.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=a.step)
        ctrl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=a.step)
    for s in (arm, ctrl):
        s.fmu.terminate()
        s.fmu.freeInstance()

    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + COLUMNS)
        w.writerows([repr(x) for x in r] for r in rows)
    print(f"fmpy: {a.arm} + {a.controller}, {n} steps of {a.step} s -> {a.out}")


if __name__ == "__main__":
    main()
