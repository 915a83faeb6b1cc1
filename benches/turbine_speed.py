"""Speed of the turbine co-simulation (`flexblade.turbine`): 600 s at 11.4 m/s (flexible blades, ROSCO in
the loop, communication step 0.02 s) on one core, the wall time split between the FMU steps (doStep,
getReal, FMU-state save and restore of the hub iteration), the aerodynamics (`flexblade.aero.Compiled`:
the BEM compiled in the FMU's library), the controller and the rest of the master; and the same run
with the communication step halved, for the mean power and tip deflection it changes.

CCBlade in the loop, beside it: `wisdem.ccblade` takes the deflected geometry as constructor arguments
(precurve, presweep, twist) and its compiled binding truncates a per-station Uinf to its first element,
so in the loop every blade would need a CCBlade built from the stations' motion and a
`distributedAeroLoads` call every step. Their cost is timed on the run's own last state (the three
blades' deflection, twist and azimuth) and put in place of the compiled aerodynamics' share.

    .venv/bin/python benches/turbine_speed.py [--t-end 600]
"""

import argparse
import collections
import math
import pathlib
import time

import numpy as np

from flexblade import control, turbine

ROOT = pathlib.Path(__file__).resolve().parents[1]


def timed(spent, key, fn):
    def wrapper(*a, **k):
        t = time.perf_counter()
        try:
            return fn(*a, **k)
        finally:
            spent[key] += time.perf_counter() - t
    return wrapper


def run(t_end, dt):
    spent = collections.Counter()
    tur = turbine.Turbine(str(ROOT / "target" / "fmu" / "flexblade.fmu"), turbine.Wind(11.4), t_end, dt=dt)
    tur.aerodynamics = timed(spent, "aerodynamics", tur.aerodynamics)
    if tur.controller:
        tur.controller.step = timed(spent, "controller", tur.controller.step)
    for b in tur.blades:
        for name in ("doStep", "getReal", "getFMUstate", "setFMUstate", "freeFMUstate", "setReal"):
            setattr(b.fmu, name, timed(spent, "FMU", getattr(b.fmu, name)))
        for access in (b.reader, b.stations, b.loads, b.pitch_in, b.speed_in):
            access.get, access.set = timed(spent, "FMU", access.get), timed(spent, "FMU", access.set)
    rows = []
    start = time.perf_counter()
    try:
        tur.run(rows.append)
    finally:
        tur.close()
    wall = time.perf_counter() - start
    return wall, spent, rows, tur


def ccblade_seconds_per_step(tur, repeats=20):
    """Wall time of three CCBlade constructions and `distributedAeroLoads` calls (one per blade) from
    the stations' current motion, s per communication step."""
    import sys
    sys.path.insert(0, str(ROOT / "tests"))
    from wisdem.ccblade import ccblade
    from test_aero import cc_rotor
    rotor = tur.rotor
    start = time.perf_counter()
    for _ in range(repeats):
        for r in tur.reads:
            x = r["x"] - np.array([0.0, 0.0, turbine.HUB_HEIGHT])
            cc = cc_rotor(ccblade, rotor, precone=-turbine.PRECONE, tilt=turbine.TILT,
                          precurve=x @ tur.axis - (x @ tur.axis)[0], presweep=np.zeros(len(rotor.r)))
            cc.distributedAeroLoads(11.4, tur.omega * 30 / math.pi, math.degrees(tur.pitch), math.degrees(r["rotor.azimuth"]))
    return (time.perf_counter() - start) / repeats


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=600.0)
    a = ap.parse_args()
    results = {}
    for dt in (0.02, 0.01):
        wall, spent, rows, tur = run(a.t_end, dt)
        last = rows[-int(round(20.0 / dt)):]
        results[dt] = (np.mean([r["gen_power"] for r in last]), np.mean([r["tip_oop_1"] for r in last]))
        other = wall - sum(spent.values())
        print(f"dt = {dt} s: {a.t_end:g} s simulated in {wall:.1f} s wall, {a.t_end / wall:.2f} x real time; "
              f"hub iterations {np.mean([r['iterations'] for r in rows]):.2f} a step")
        for k in ("FMU", "aerodynamics", "controller"):
            print(f"  {k:<13} {spent[k]:7.2f} s  {100 * spent[k] / wall:5.1f} %")
        print(f"  {'master':<13} {other:7.2f} s  {100 * other / wall:5.1f} %")
        if dt == 0.02:
            cc = ccblade_seconds_per_step(tur) * len(rows)
            wall_cc = wall - spent["aerodynamics"] + cc
            print(f"  with CCBlade in the loop instead: aerodynamics {cc:.1f} s, {a.t_end / wall_cc:.2f} x real time")
    (p1, d1), (p2, d2) = results[0.02], results[0.01]
    print(f"halving dt: mean generator power over the last 20 s {p1 / 1e6:.4f} -> {p2 / 1e6:.4f} MW "
          f"({p2 / p1 - 1:+.2e}), mean tip out-of-plane {d1:.4f} -> {d2:.4f} m ({d2 / d1 - 1:+.2e})")


if __name__ == "__main__":
    main()
