"""Speed of the flexblade FMU.

    .venv/bin/python benches/fmu_overhead.py        (after `cargo run --release -p fmu-build`)

Reports:
1. the wall time of the default Section 5 scene (0-30 s) through fmpy's simulate_fmu with
   output_interval = 0.02 (1500 DoSteps, every output recorded), best of 3;
2. the time per DoStep of that scene through fmpy's low-level API (ctypes) and the share of it that is
   Python/ctypes: the same loop repeated with fmi2DoStep calls that the FMU refuses at once (wrong
   communication point) gives the cost of a call without solver work;
3. the cost of getting, setting and freeing an FMU state around a step (a master's rollback);
4. the FMI layer's own cost per DoStep, measured in process by the Rust example
   fmu-build/examples/abi_overhead.rs (guard + checks of fmi2DoStep, SetReal of the inputs, GetReal of
   every output from the cache; and a small scene through the ABI against Scene::advance directly).
The ABI exposes nothing extra for this: only standard FMI calls are timed.
"""

import pathlib
import subprocess
import sys
import time

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = str(ROOT / "target" / "fmu" / "flexblade.fmu")


def main():
    walls = []
    for _ in range(3):
        t0 = time.perf_counter()
        simulate_fmu(FMU, output_interval=0.02)
        walls.append(time.perf_counter() - t0)
    print(f"default scene 0-30 s through fmpy.simulate_fmu (output_interval=0.02, 1500 steps): "
          f"{min(walls):.3f} s wall (best of 3; {', '.join(f'{w:.3f}' for w in walls)})")

    md = read_model_description(FMU)
    d = extract(FMU)
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="flexblade", instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    t0 = time.perf_counter()
    t = 0.0
    for n in range(1500):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        t = (n + 1) * 0.02
        fmu.getReal(outs)
    per_step = (time.perf_counter() - t0) / 1500
    # The same calls, refused by the FMU before any solver work (status 3 is returned, no exception as
    # the raw function is called; the log message goes to fmpy's default printer, so silence it).
    raw = fmu._functions["fmi2DoStep"]
    fmu.setDebugLogging(False, ["logStatusError"])
    n_calls = 20000
    t0 = time.perf_counter()
    for _ in range(n_calls):
        raw(fmu.component, 1e9, 0.02, 1)
        fmu.getReal(outs)
    per_call = (time.perf_counter() - t0) / n_calls
    # The rollback of a master that iterates a step: get, set and free an FMU state (the scene's
    # snapshot, not a copy of the model) around a step.
    n_roll = 1000
    spent = {"get": 0.0, "set": 0.0, "free": 0.0}
    for _ in range(n_roll):
        t0 = time.perf_counter()
        state = fmu.getFMUState()
        t1 = time.perf_counter()
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        t2 = time.perf_counter()
        fmu.setFMUState(state)
        t3 = time.perf_counter()
        fmu.freeFMUState(state)
        spent["get"] += t1 - t0
        spent["set"] += t3 - t2
        spent["free"] += time.perf_counter() - t3
    fmu.terminate()
    fmu.freeInstance()
    print(f"through fmpy's low-level API: {per_step * 1e6:.0f} us per DoStep + GetReal({len(outs)} outputs); "
          f"the same two calls without solver work: {per_call * 1e6:.1f} us (Python + ctypes + FMI layer)")
    print("FMU state around a step (a master's rollback): " + ", ".join(
        f"fmi2{k.capitalize()}FMUstate {v / n_roll * 1e6:.1f} us" for k, v in spent.items()))

    print("in process (cargo run --release -p fmu-build --example abi_overhead):")
    p = subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--example", "abi_overhead"],
                       cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stderr, file=sys.stderr)
        sys.exit(1)
    for line in p.stdout.strip().splitlines():
        print("  " + line)


if __name__ == "__main__":
    main()
