"""Runs the Section 5 scene of Holm-Jorgensen & Nielsen through the flexblade FMU with fmpy and writes
out/section5.csv plus PNG plots like the paper's Figs. 7-9: the frame angular velocities (Fig. 7), the
tip position along x1 (Fig. 8) and the root force (Fig. 9); then, for the FE model and the two 33-DOF
reduced models, Fig. 7 in full (theta, omega and alpha of both frames, fig7_frames_<model>.png with its
data in fig7_frames_<model>.csv) and Figs. 8-9 with their normalized ratios (data in models.csv).

    .venv/bin/python examples/section5.py [--fmu target/fmu/flexblade.fmu] [--out out] [--stop 30]
                                          [--set name=value ...]
"""

import argparse
import pathlib
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUTPUTS = ["tip.x1", "tip.x2", "tip.x3", "tip.flap", "tip.edge", "root.F1", "root.F2", "root.F3",
           "root.M1", "root.M2", "root.M3", "root.M_flap", "root.M_edge", "energy.kinetic", "energy.strain",
           "work.external", "rotor.angular_momentum", "rotor.speed", "rotor.azimuth",
           *[f"frame{k}.{q}{c}" for k in (1, 2) for q in ("theta", "omega", "alpha") for c in (1, 2, 3)],
           "constraint_residual", "newton_iterations", "frame_updates"]


def parse_value(md, name, text):
    v = next((v for v in md.modelVariables if v.name == name), None)
    if v is None:
        raise SystemExit(f"unknown variable {name!r}")
    return {"Real": float, "Integer": int, "Boolean": lambda s: s.lower() in ("1", "true"),
            "String": str}[v.type](text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "flexblade.fmu"))
    ap.add_argument("--out", default=str(ROOT / "out"))
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a parameter or input start value, e.g. --set reduction=0")
    ap.add_argument("--no-models", action="store_true", help="skip the comparison of the full and reduced models")
    args = ap.parse_args()
    md = read_model_description(args.fmu)
    start_values = {}
    for item in args.set:
        name, _, text = item.partition("=")
        start_values[name] = parse_value(md, name, text)

    started = time.perf_counter()
    r = simulate_fmu(args.fmu, stop_time=args.stop, output_interval=0.02, start_values=start_values,
                     output=OUTPUTS)
    wall = time.perf_counter() - started
    t = r["time"]

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv = out / "section5.csv"
    columns = ["time", *OUTPUTS]
    np.savetxt(csv, np.column_stack([r[c] for c in columns]), delimiter=",", header=",".join(columns),
               comments="", fmt="%.10g")

    def figure(name, title, ylabel, curves):
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for col, label in curves:
            ax.plot(t, r[col], label=label, lw=1.2)
        ax.set(title=title, xlabel="t [s]", ylabel=ylabel)
        ax.grid(True, alpha=0.4)
        if len(curves) > 1:
            ax.legend()
        fig.tight_layout()
        fig.savefig(out / name, dpi=120)
        plt.close(fig)

    figure("frame_omega.png", "Angular velocity of the inner frames (cf. Fig. 7)", "omega [rad/s]",
           [(f"frame{k}.omega{c}", f"frame {k}, omega{c}") for k in (1, 2) for c in (1, 2, 3)])
    figure("tip_x1.png", "Tip position along x1 (cf. Fig. 8)", "tip x1 [m]", [("tip.x1", "tip.x1")])
    figure("root_force.png", "Root force, fixed frame (cf. Fig. 9)", "force [N]",
           [("root.F1", "F1"), ("root.F2", "F2"), ("root.F3", "F3")])

    i10, i20 = np.argmin(abs(t - 10)), np.argmin(abs(t - 20))
    after = (t > 20 + 1e-9)
    print(f"simulated 0-{t[-1]:g} s in {wall:.2f} s wall time ({len(t) - 1} communication steps)")
    print(f"rotor speed at 10 s: {r['rotor.speed'][i10]:.4f} rad/s (paper: about 1.6)")
    print(f"root.F1 at 20 s: {r['root.F1'][i20]:.4g} N (P1 = 1.5e5 N)")
    if after.any():
        print(f"mean root.F1 for t > 20 s: {r['root.F1'][after].mean():.4g} N")
    print(f"wrote {csv}, {out / 'tip_x1.png'}, {out / 'root_force.png'}, {out / 'frame_omega.png'}")
    if not args.no_models:
        compare_models(args.fmu, out, args.stop)


FRAME_OUTPUTS = [f"frame{k}.{q}{c}" for k in (1, 2) for q in ("theta", "omega", "alpha") for c in (1, 2, 3)]
FIG7_FILES = {0: "fe", 1: "fixed_fixed", 2: "fixed_free"}


def frames_figure(r, label, path):
    """The paper's Fig. 7 for one model: the moving-frame components of the parameter vector theta
    (Spurrier), the angular velocity omega and the angular acceleration alpha of both frames; rows are
    the first, second and third components, with the paper's legend (--) substructure 1, (-) 2."""
    t = r["time"]
    fig, axes = plt.subplots(3, 3, figsize=(12, 8), sharex=True)
    quantities = [("theta", "theta [rad]"), ("omega", "omega [rad/s]"), ("alpha", "alpha [rad/s$^2$]")]
    for c in (1, 2, 3):
        for col, (q, unit) in enumerate(quantities):
            ax = axes[c - 1, col]
            ax.plot(t, r[f"frame1.{q}{c}"], "--", lw=1.0, label="Substructure 1")
            ax.plot(t, r[f"frame2.{q}{c}"], "-", lw=1.0, label="Substructure 2")
            ax.set(ylabel=f"{q}$_{c}$ [{unit.split('[')[1]}", title=f"({'abcdefghi'[3 * (c - 1) + col]}) {q}, component {c}")
            ax.grid(True, alpha=0.4)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    axes[0, 0].legend()
    fig.suptitle(f"Moving frames, {label} (cf. Fig. 7)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def compare_models(fmu, out, stop):
    """The paper's Figs. 8 and 9: tip x1 and the root multiplier for the full FE model and the two 33-DOF
    reduced models, and their ratio to the full model, with the frames updated every step (Section 5)."""
    models = [(0, "FE model", "-"), (1, "Fixed-fixed modes", "--"), (2, "Fixed-free modes", ":")]
    runs = {}
    for red, label, _ in models:
        runs[red] = simulate_fmu(fmu, stop_time=stop, output_interval=0.02,
                                 start_values={"reduction": red},
                                 output=["tip.x1", "root.F1", "n_dof", *FRAME_OUTPUTS])
        frames_figure(runs[red], label, out / f"fig7_frames_{FIG7_FILES[red]}.png")
        np.savetxt(out / f"fig7_frames_{FIG7_FILES[red]}.csv", np.column_stack([runs[red]["time"]] + [runs[red][c] for c in FRAME_OUTPUTS]),
                   delimiter=",", header=",".join(["time"] + FRAME_OUTPUTS), comments="", fmt="%.10g")
    t = runs[0]["time"]
    cols = [t] + [runs[r][c] for r, _, _ in models for c in ("tip.x1", "root.F1")]
    names = ["time"] + [f"{c}[reduction={r}]" for r, _, _ in models for c in ("tip.x1", "root.F1")]
    np.savetxt(out / "models.csv", np.column_stack(cols), delimiter=",", header=",".join(names), comments="",
               fmt="%.10g")
    late = t >= 10.0
    for col, fname, title, ylabel in [("tip.x1", "fig8_tip_models.png", "Tip position in x1 (cf. Fig. 8)", "tip x1 [m]"),
                                      ("root.F1", "fig9_root_models.png", "Lagrange multiplier in x1 at the hub (cf. Fig. 9)", "F1 [N]")]:
        fig, (a, b) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        for red, label, ls in models:
            a.plot(t[late], runs[red][col][late], ls, label=f"{label} ({int(runs[red]['n_dof'][-1])} DOF)", lw=1.2)
            if red:
                b.plot(t[late], runs[red][col][late] / runs[0][col][late], ls, label=label, lw=1.2)
        a.set(title=title, ylabel=ylabel)
        b.set(xlabel="t [s]", ylabel="normalized by the FE model", ylim=(0.5, 1.5))
        for ax in (a, b):
            ax.grid(True, alpha=0.4)
            ax.legend()
        fig.tight_layout()
        fig.savefig(out / fname, dpi=120)
        plt.close(fig)
    for red, label, _ in models[1:]:
        sel = t >= 12.0
        for col in ("tip.x1", "root.F1"):
            dev = np.max(np.abs(runs[red][col][sel] - runs[0][col][sel])) / np.max(np.abs(runs[0][col]))
            print(f"{label}: max deviation of {col} over 12-30 s = {dev:.2e} of the FE model's maximum")
    print(f"wrote {out / 'models.csv'}, {out / 'fig8_tip_models.png'}, {out / 'fig9_root_models.png'}, "
          + ", ".join(str(out / f"fig7_frames_{FIG7_FILES[red]}.png") for red, _, _ in models))


if __name__ == "__main__":
    main()
