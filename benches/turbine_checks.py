"""The closed-loop checks of issue 20 that take minutes (the CI runs a 15-s one, tests/test_turbine.py):
ROSCO in the loop at 6, 8, 14, 18 and 24 m/s, rigid and flexible blades (and above rated flexible blades
that do not twist, `--rigid-torsion`, as ElastoDyn's), 60 s each, means over the last 20 s, against
- above rated: the pitch at which the rigid rotor (CCBlade's equations, `turbine.steady_start`) gives
  5 MW / 0.944 at 12.1 rpm (within 0.5° rigid, 1° flexible), and 12.1 rpm within 1 %;
- below rated: the rotor speed DISCON.IN's tip-speed-ratio target asks for, VS_TSRopt U / WE_BladeRadius
  (within 3 %).
One process per run (the controller library keeps its state; each run has its own copy anyway).

    .venv/bin/python benches/turbine_checks.py [--t-end 60] [--workers 2]
"""

import argparse
import concurrent.futures
import math
import pathlib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]


KINDS = {"rigid": {"rigid": True}, "flexible": {}, "no twist": {"rigid_torsion": True}}


def one(args):
    wind, kind, t_end = args
    from flexblade import turbine
    tur = turbine.Turbine(str(ROOT / "target" / "fmu" / "flexblade.fmu"), turbine.Wind(wind), t_end, **KINDS[kind])
    start_pitch = tur.pitch
    params = tur.params
    rows = []
    try:
        tur.run(rows.append)
    except turbine.TurbineError as e:
        return wind, kind, None, str(e)
    finally:
        tur.close()
    last = rows[-int(round(20.0 / tur.dt)):]
    mean = lambda k: float(np.mean([r[k] for r in last]))  # noqa: E731
    return wind, kind, {"pitch": mean("pitch"), "speed": mean("rotor_speed"), "power": mean("gen_power"),
                         "tip": mean("tip_oop_1"), "steady_pitch": start_pitch,
                         "tsr_speed": params["VS_TSRopt"] * wind / params["WE_BladeRadius"]}, None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=60.0)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    jobs = [(w, kind, a.t_end) for w in (6.0, 8.0, 14.0, 18.0, 24.0) for kind in KINDS if w > 11.4 or kind != "no twist"]
    rated = 12.1 * math.pi / 30
    print(f"{'wind':>5} {'blades':>8} {'pitch deg':>10} {'target':>8} {'rpm':>8} {'target':>8} {'MW':>7} {'tip m':>6}  check")
    with concurrent.futures.ProcessPoolExecutor(a.workers) as pool:
        for wind, kind, r, err in sorted(pool.map(one, jobs), key=lambda j: (j[0], list(KINDS).index(j[1]))):
            if err:
                print(f"{wind:5.1f} {kind:>8} failed: {err}")
                continue
            if wind > 11.4:
                ok = abs(math.degrees(r["pitch"] - r["steady_pitch"])) < (0.5 if kind == "rigid" else 1.0) and abs(r["speed"] / rated - 1) < 0.01
                target_speed = rated
            else:
                target_speed = min(r["tsr_speed"], rated)
                ok = abs(r["speed"] / target_speed - 1) < 0.03
            print(f"{wind:5.1f} {kind:>8} {math.degrees(r['pitch']):10.3f} {math.degrees(r['steady_pitch']):8.3f} "
                  f"{r['speed'] * 30 / math.pi:8.3f} {target_speed * 30 / math.pi:8.3f} {r['power'] / 1e6:7.3f} "
                  f"{r['tip']:6.2f}  {'ok' if ok else 'FAILS'}")


if __name__ == "__main__":
    main()
