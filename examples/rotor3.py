"""A three-blade rotor: a Python master drives three instances of the flexblade FMU (fmpy's low-level
FMU2Slave) and integrates a rigid hub and drivetrain with a generator torque law.

    .venv/bin/python examples/rotor3.py [--fmu target/fmu/flexblade.fmu] [--out out] [--stop 30]
                                        [--dt 0.02] [--j-hub 0] [--k-gen 0] [--gravity 9.81]
                                        [--set name=value ...]

The master and its hub equation are described in `flexblade.rotor` (python/flexblade/rotor.py).
It writes out/rotor3.csv and out/rotor3.png (rotor speed, the three root flap moments, the hub force).
"""

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))
from flexblade.rotor import run_rotor, single_blade  # noqa: E402,F401  (single_blade: for tests/test_rotor3.py)

ROOT = pathlib.Path(__file__).resolve().parents[1]


def parse_value(text):
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "flexblade.fmu"))
    ap.add_argument("--out", default=str(ROOT / "out"))
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--dt", type=float, default=0.02)
    ap.add_argument("--j-hub", type=float, default=0.0, help="hub and drivetrain inertia, kg m² (default 0)")
    ap.add_argument("--k-gen", type=float, default=2e4, help="generator law T_gen = -k_gen Ω², N m s² (default 2e4)")
    ap.add_argument("--gravity", type=float, default=9.81, help="gravity along -x̄3, m/s² (default 9.81)")
    ap.add_argument("--set", nargs="*", default=[], metavar="name=value", help="FMU parameters of every blade")
    a = ap.parse_args()
    params = {"gravity.x3": -a.gravity}
    for s in a.set:
        name, _, value = s.partition("=")
        params[name] = parse_value(value)
    res = run_rotor(a.fmu, a.stop, a.dt, j_hub=a.j_hub, k_gen=a.k_gen, params=params)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    keys = list(res)
    np.savetxt(out / "rotor3.csv", np.column_stack([res[k] for k in keys]), delimiter=",", header=",".join(keys),
               comments="")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    t = res["t"]
    ax[0].plot(t, res["omega"])
    ax[0].set_ylabel("rotor speed, rad/s")
    for k in (1, 2, 3):
        ax[1].plot(t, res[f"root.M_flap#{k}"] / 1e3, label=f"blade {k}")
    ax[1].set_ylabel("root flap moment, kN m")
    ax[1].legend()
    for c in (1, 2, 3):
        ax[2].plot(t, res[f"hub.F{c}"] / 1e3, label=f"x̄{c}")
    ax[2].set_ylabel("hub force, kN")
    ax[2].set_xlabel("t, s")
    ax[2].legend()
    fig.tight_layout()
    fig.savefig(out / "rotor3.png", dpi=110)
    print(f"wrote {out / 'rotor3.csv'} and {out / 'rotor3.png'}; rotor speed at {t[-1]:g} s: {res['omega'][-1]:.4f} rad/s")


if __name__ == "__main__":
    main()
