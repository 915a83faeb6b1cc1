"""Draws the study's charts from the CSVs that `cargo run --release --example study` writes, and writes
the fitted scaling exponents (scaling_fit.csv) and a short summary (summary.md) beside them.

    .venv/bin/python examples/study.py [--dir out/study]

pareto.png       speed against accuracy, every configuration of the Section 5 scene, with the Pareto front; the
                 generalized-alpha points (pareto.csv column integrator, rho_inf = 0.852) drawn as "P" in
                 their family's colour, on the same front as the Newmark points
convergence.png  the reference's convergence in dt, and mesh / substructure refinement of the full model
stability.png    stable / inaccurate / failed runs over alpha and dt, with the failure reason per cell (Newmark)
stability_ga.png the same over generalized-alpha's rho_inf and dt (stability_ga.csv)
scaling.png      wall time per step against elements per substructure and number of substructures
pareto_reduction.png  the reduced configurations at the scene's dt against their reduction error alone (against
                 the full FE model with the same mesh, dt and alpha), with the auto points, their tolerances and
                 the "near the front" verdict (NEAR_FACTOR) written to summary.md and auto_verdict.csv; Newmark
                 configurations only (the generalized-alpha points are on pareto.png)
auto.png         the modes = "auto" models: reduction error against the full FE model with the same mesh,
                 dt and alpha, per tolerance (auto.csv; the auto points are also on pareto.png)
"""

import argparse
import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Time axis: the CPU time of the one thread running the scene. On an idle core it equals the wall time;
# on a shared machine the wall time (also in the CSVs) is inflated by other processes.
X = "cpu_median"
SCALING_Y = "cpu_us_per_step"
FAILED = ("newton", "diverged", "frames", "step", "energy", "drift", "gap")
# "Near the front" (issue 5, section 5): an auto point with tolerance tol is near the front when it meets
# tol and its time is at most NEAR_FACTOR times that of the cheapest configuration of the Pareto grid
# (same dt, passing every run criterion) whose reduction error max(tip x1, F1) is also at most tol. That
# configuration is the front's point for tol: no configuration meets tol for less. Fixed before the run.
NEAR_FACTOR = 1.5
SCENE_DT = "0.02"
# The reduction error is drawn down to this floor; a full FE configuration (error 0 by definition) sits on it.
RED_FLOOR = 1e-9


# Minor labels of a log time axis spanning less than a few decades: 2 and 5 only (not every minor tick).
MINOR_TICKS = FuncFormatter(lambda v, _: f"{v:g}" if v > 0 and round(v / 10 ** math.floor(math.log10(v))) in (2, 5) else "")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    return float(s) if s not in ("", None) else math.nan


def pareto_front(points):
    """Indices of the points (x, y) that no other point beats in both (smaller is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def is_ga(r):
    """A pareto.csv row run with generalized-alpha (column integrator; absent in older CSVs: Newmark)."""
    return r.get("integrator", "newmark") == "generalized-alpha"


GA_MARKER = "P"


def is_paper(r):
    return r["dt"] == "0.02" and r["substructures"] == "2" and not is_ga(r) and (
        (r["family"] == "fixed-fixed" and r["label"] == "3+12") or (r["family"] == "fixed-free" and r["label"] == "9+12"))


def plot_pareto(d, summary):
    rows = read(d / "pareto.csv")
    auto = read(d / "auto.csv") if (d / "auto.csv").is_file() else []
    base, rows = rows, rows + auto  # the auto points are drawn with the rest; summarized by plot_auto
    styles = {"fixed-fixed auto": ("tab:purple", "*"), "full FE": ("k", "s"), "fixed-fixed": ("tab:blue", "o"), "fixed-free": ("tab:orange", "^"),
              "4 x 5 full FE": ("0.4", "D"), "4 x 5 fixed-fixed": ("tab:cyan", "p"), "4 x 5 fixed-free": ("tab:red", "v")}
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5), sharex=True)
    ceiling = 10.0
    for ax, key, title in [(axes[0], "err_tip1", "tip $\\bar x_1$"), (axes[1], "err_F1", "root force $F_1$")]:
        # Three kinds of point: passed every criterion (filled); completed the 30 s but broke a run
        # criterion such as the energy balance (hollow, at its error); stopped by a step error (x, at the
        # ceiling, at the time it ran before failing).
        done = [r for r in rows if math.isfinite(num(r[key]))]
        for ga in (False, True):
            for fam, (c, m) in styles.items():
                sel = lambda r: r["family"] == fam and is_ga(r) == ga  # noqa: E731
                lab = fam + (" (tolerance 1e-1..1e-4)" if fam.endswith("auto") else "")
                if ga:
                    rho = next((r["rho_inf"] for r in rows if sel(r)), "")
                    m, lab = GA_MARKER, f"{fam}, generalized-α ρ∞ = {rho}"
                g = [r for r in done if sel(r) and r["status"] not in FAILED]
                if g:
                    ax.scatter([num(r[X]) for r in g], [num(r[key]) for r in g], c=c, marker=m, s=90 if fam.endswith("auto") else (40 if ga else 24),
                               label=lab, zorder=3 if fam.endswith("auto") or ga else None, edgecolors="k" if ga else None, linewidths=0.4 if ga else None)
                h = [r for r in done if sel(r) and r["status"] in FAILED]
                if h:
                    ax.scatter([num(r[X]) for r in h], [num(r[key]) for r in h], facecolors="none", edgecolors=c, marker=m,
                               s=40 if ga else 24, label=None if g else lab)
                f = [r for r in rows if sel(r) and not math.isfinite(num(r[key]))]
                if f:
                    ax.scatter([num(r[X]) for r in f], [ceiling] * len(f), c=c, marker="x", s=18, alpha=0.6)
        for pool, colour, lab in [([r for r in done if r["status"] not in FAILED], "g", "Pareto front, runs passing every criterion"),
                                  (done, "0.5", "Pareto front, all completed runs")]:
            front = [pool[i] for i in pareto_front([(num(r[X]), num(r[key])) for r in pool])]
            if not front:
                continue
            ax.step([num(r[X]) for r in front], [num(r[key]) for r in front], where="post", c=colour, lw=1.2, label=lab)
            for r in (front if colour == "g" else []):
                ax.annotate(f"{r['family']} {r['label']}", (num(r[X]), num(r[key])), fontsize=6, color=colour,
                            xytext=(3, -8), textcoords="offset points")
        for r in rows:
            if is_paper(r):
                y = num(r[key]) if math.isfinite(num(r[key])) else ceiling
                ax.scatter([num(r[X])], [y], s=140, facecolors="none", edgecolors="m", lw=1.5)
                off = (6, 8) if r["family"] == "fixed-fixed" else (6, -16)
                ax.annotate(f"paper 33 DOF {r['family']}" + (f" ({r['status']})" if r["status"] in FAILED else ""),
                            (num(r[X]), y), fontsize=7, color="m", xytext=off, textcoords="offset points")
        for i, r in enumerate(auto):
            ax.annotate(r["tolerance"], (num(r[X]), num(r[key])), fontsize=7, color="tab:purple",
                        xytext=(-4, 10 + 9 * (i % 2)), textcoords="offset points")
        ax.axhline(0.05, c="0.6", ls=":", lw=1)
        ax.text(0.99, 0.055, "5 % (inaccurate above)", fontsize=7, color="0.4", ha="right", transform=ax.get_yaxis_transform())
        ax.text(0.99, 1.2e-4, "filled: passes every criterion; hollow: completed, a run criterion broken (see status in pareto.csv)",
                fontsize=6.5, color="0.3", ha="right", transform=ax.get_yaxis_transform())
        ax.axhline(ceiling, c="r", ls="--", lw=0.8)
        ax.text(0.01, ceiling * 1.15, "step failed (x, at the time run before failing)", fontsize=7, color="r",
                transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(MINOR_TICKS)
        ax.set_yscale("log")
        ax.set_ylim(1e-4, ceiling * 2.5)
        ax.set_xlabel(f"time for the 30 s scene, s (one core, in process, median of repeats; {'thread CPU' if X.startswith('cpu') else 'wall'} time)")
        ax.set_ylabel(f"RMS error of {title} over 10-30 s / RMS")
        ax.set_title(f"error in {title} against the full FE reference")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=6.5, loc="lower left", ncol=2)
    n_ga = sum(is_ga(r) for r in base)
    fig.suptitle("Speed against accuracy: every configuration of the Section 5 scene (2 x 10 elements unless 4 x 5); "
                 f"Newmark α = 0.08 unless {GA_MARKER} (generalized-α, {n_ga} points)" if n_ga else
                 "Speed against accuracy: every configuration of the Section 5 scene (2 x 10 elements unless 4 x 5)", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / "pareto.png", dpi=110)
    plt.close(fig)
    for ga, name in [(False, "Newmark"), (True, "generalized-α")]:
        b = [r for r in base if is_ga(r) == ga]
        if not b:
            continue
        n_fail = sum(r["status"] in FAILED for r in b)
        summary.append(f"- Pareto, {name}: {len(b)} configurations, {n_fail} failed, "
                       f"{sum(r['status'] == 'inaccurate' for r in b)} inaccurate, {sum(r['status'] == 'ok' for r in b)} ok.")
    for r in base:
        if is_paper(r) or r["family"] == "full FE" or is_ga(r):
            summary.append(f"  - {r['family']} {r['label']}: {r['n_dof']} DOF, {num(r[X]):.3f} s (wall {num(r['wall_median']):.3f} s), "
                           f"errors tip {num(r['err_tip1']):.2e}, F1 {num(r['err_F1']):.2e}, {r['status']} {r['reason']}")


def red_err(r):
    """max(tip x1, F1) reduction error of a pareto.csv row (nan when not measured)."""
    return max(num(r["err_red_tip1"]), num(r["err_red_F1"]))


def plot_pareto_reduction(d, summary):
    rows = read(d / "pareto.csv")
    if "err_red_tip1" not in rows[0]:
        print("study.py: pareto.csv has no reduction errors (err_red_tip1), pareto_reduction.png skipped")
        return
    rows = [r for r in rows if r["dt"] == SCENE_DT and not is_ga(r)]
    auto = read(d / "auto.csv") if (d / "auto.csv").is_file() else []
    auto = [r for r in auto if r["dt"] == SCENE_DT]
    for r in auto:
        r["err_red_tip1"], r["err_red_F1"] = r["err_same_dt_tip1"], r["err_same_dt_F1"]
    styles = {"full FE": ("k", "s"), "fixed-fixed": ("tab:blue", "o"), "fixed-free": ("tab:orange", "^"),
              "4 x 5 full FE": ("0.4", "D"), "4 x 5 fixed-fixed": ("tab:cyan", "p"), "4 x 5 fixed-free": ("tab:red", "v")}
    ceiling = 10.0
    plot_y = lambda v: max(v, RED_FLOOR * 1.5)  # noqa: E731 (the full FE points, error 0, on the floor)
    # The front of the grid (auto points excluded, they are what is judged against it): runs at the
    # scene's dt passing every run criterion ("inaccurate" against the converged reference is not a run
    # criterion here: the reduction error is what this chart measures).
    pool = [r for r in rows if r["status"] not in FAILED and math.isfinite(red_err(r))]
    def cheapest(tol):
        ok = [c for c in pool if red_err(c) <= tol]
        return min(ok, key=lambda c: num(c[X])) if ok else None

    compared = {id(c) for c in (cheapest(num(r["tolerance"])) for r in auto) if c is not None}
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5), sharex=True)
    for ax, key, title in [(axes[0], "err_red_tip1", "tip $\\bar x_1$"), (axes[1], "err_red_F1", "root force $F_1$")]:
        done = [r for r in rows if math.isfinite(num(r[key]))]
        for fam, (c, m) in styles.items():
            g = [r for r in done if r["family"] == fam and r["status"] not in FAILED]
            if g:
                ax.scatter([num(r[X]) for r in g], [plot_y(num(r[key])) for r in g], c=c, marker=m, s=24, label=fam)
            h = [r for r in done if r["family"] == fam and r["status"] in FAILED]
            if h:
                ax.scatter([num(r[X]) for r in h], [plot_y(num(r[key])) for r in h], facecolors="none", edgecolors=c, marker=m,
                           s=24, label=None if g else fam)
            f = [r for r in rows if r["family"] == fam and not math.isfinite(num(r[key]))]
            if f:
                ax.scatter([num(r[X]) for r in f], [ceiling] * len(f), c=c, marker="x", s=18, alpha=0.6)
        front = [pool[i] for i in pareto_front([(num(r[X]), num(r[key])) for r in pool])]
        ax.step([num(r[X]) for r in front], [plot_y(num(r[key])) for r in front], where="post", c="g", lw=1.2,
                label="Pareto front (grid, runs passing every criterion)")
        # Labelled: the configurations the verdict compares the auto points with (below) and the full FE.
        for r in front:
            if id(r) in compared or r["family"] == "full FE":
                ax.annotate(f"{r['family']} {r['label']}", (num(r[X]), plot_y(num(r[key]))), fontsize=6.5, color="g",
                            xytext=(3, -9), textcoords="offset points")
        for r in rows:
            if is_paper(r):
                y = plot_y(num(r[key])) if math.isfinite(num(r[key])) else ceiling
                ax.scatter([num(r[X])], [y], s=140, facecolors="none", edgecolors="m", lw=1.5)
                off = (6, 8) if r["family"] == "fixed-fixed" else (6, -16)
                ax.annotate(f"paper 33 DOF {r['family']}" + (f" ({r['status']})" if r["status"] in FAILED else ""),
                            (num(r[X]), y), fontsize=7, color="m", xytext=off, textcoords="offset points")
        if auto:
            ax.scatter([num(r[X]) for r in auto], [plot_y(num(r[key])) for r in auto], c="tab:purple", marker="*", s=110, zorder=4,
                       label='fixed-fixed modes = "auto" (line: its tolerance)')
        for i, r in enumerate(auto):
            t = num(r["tolerance"])
            ax.axhline(t, c="tab:purple", ls="--", lw=0.7, alpha=0.7)
            ax.text(0.005, t * 1.12, f"tolerance {r['tolerance']}", fontsize=6.5, color="tab:purple", transform=ax.get_yaxis_transform())
            ax.annotate(f"{r['tolerance']} ({r['modes'].replace(',', '+')})", (num(r[X]), plot_y(num(r[key]))), fontsize=7,
                        color="tab:purple", xytext=(5, 3), textcoords="offset points")
        ax.axhline(ceiling, c="r", ls="--", lw=0.8)
        ax.text(0.01, ceiling * 1.15, "step failed (x, at the time run before failing)", fontsize=7, color="r",
                transform=ax.get_yaxis_transform())
        ax.text(0.99, RED_FLOOR * 2.2, "full FE: reduction error 0 by definition (drawn on the floor)", fontsize=6.5, color="0.3",
                ha="right", transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(MINOR_TICKS)
        ax.set_yscale("log")
        ax.set_ylim(RED_FLOOR, ceiling * 2.5)
        ax.set_xlabel(f"time for the 30 s scene, s (one core, in process, median of repeats; {'thread CPU' if X.startswith('cpu') else 'wall'} time)")
        ax.set_ylabel(f"RMS of ({title} − full FE) over 10-30 s / RMS")
        ax.set_title(f"reduction error in {title} (against full FE, same mesh, Δt, α)", fontsize=10)
        ax.text(0.99, 0.84, "labelled: the cheapest configuration meeting each auto tolerance in max(tip, F1)",
                fontsize=6.5, color="g", ha="right", va="top", transform=ax.transAxes)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=6.5, loc="center left", ncol=1)
    fig.suptitle(f"Reduction error against speed: configurations at Δt = {SCENE_DT} s, each against the full FE model "
                 "with the same mesh, Δt and α (filled: passes every criterion; hollow: a run criterion broken)", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / "pareto_reduction.png", dpi=110)
    plt.close(fig)

    # The verdict per auto point.
    summary.append(f'- Reduction-error Pareto (pareto_reduction.png; Δt = {SCENE_DT} s; error = max of tip x1 and F1, each against '
                   "the full FE model with the same mesh, Δt and α). An auto point is **near the front** when it meets its "
                   f"tolerance and its time is at most {NEAR_FACTOR}x that of the cheapest grid configuration (same Δt, "
                   "passing every run criterion) whose reduction error is also at most that tolerance:")
    out = ["tolerance,modes,n_dof,err_red,time,meets_tolerance,cheapest_family,cheapest_label,cheapest_n_dof,cheapest_err_red,"
           "cheapest_time,ratio,near_front"]
    for r in auto:
        tol, err, t = num(r["tolerance"]), red_err(r), num(r[X])
        meets = err <= tol
        best = cheapest(tol)
        ratio = t / num(best[X]) if best else math.nan
        near = meets and best is not None and ratio <= NEAR_FACTOR
        if not meets:
            why = "does not meet its tolerance"
        elif best is None:
            why = "no grid configuration meets the tolerance to compare with"
        elif near:
            why = f"within {NEAR_FACTOR}x"
        else:
            why = f"more than {NEAR_FACTOR}x the cheapest configuration meeting the tolerance"
        cheap_txt = (f"{best['family']} {best['label']} ({best['n_dof']} DOF, error {red_err(best):.2e}, {num(best[X]):.3f} s)"
                    if best else "none")
        summary.append(f"  - tolerance {r['tolerance']}: auto {r['modes'].replace(',', '+')} ({r['n_dof']} DOF), reduction error "
                       f"{err:.2e} (tip {num(r['err_red_tip1']):.2e}, F1 {num(r['err_red_F1']):.2e}), {t:.3f} s; cheapest meeting "
                       f"{r['tolerance']}: {cheap_txt}; ratio {ratio:.2f}: **{'NEAR the front' if near else 'NOT near the front'}** ({why})")
        out.append(",".join([r["tolerance"], f'"{r["modes"]}"', r["n_dof"], f"{err:.6e}", f"{t:.6e}", str(int(meets)),
                             best["family"] if best else "", best["label"] if best else "", best["n_dof"] if best else "",
                             f"{red_err(best):.6e}" if best else "", f"{num(best[X]):.6e}" if best else "", f"{ratio:.4f}",
                             str(int(near))]))
    (d / "auto_verdict.csv").write_text("\n".join(out) + "\n")
    n_front = len(pareto_front([(num(r[X]), red_err(r)) for r in pool]))
    summary.append(f"  - ({len(pool)} grid configurations at Δt = {SCENE_DT} s pass every run criterion; {n_front} are on the front of "
                   "time against max(tip, F1) reduction error.)")


def plot_auto(d, summary):
    rows = read(d / "auto.csv")
    tol = np.array([num(r["tolerance"]) for r in rows])
    fig, ax = plt.subplots(figsize=(6.5, 5))
    ax.loglog(tol, tol, c="0.5", ls="--", lw=1, label="error = tolerance")
    for key, m, lab in [("err_same_dt_tip1", "o", "tip $\\bar x_1$"), ("err_same_dt_F1", "s", "root $F_1$")]:
        ax.loglog(tol, [num(r[key]) for r in rows], marker=m, label=f"{lab}, against the full FE model (same mesh, dt, alpha)")
    ax.loglog(tol, [num(r["err_tip1"]) for r in rows], marker="*", c="tab:purple", ls=":",
              label="tip $\\bar x_1$, against the Pareto reference (dt = ref_dt)")
    for r, t in zip(rows, tol):
        ax.annotate(f"{r['modes'].replace(',', '+')} modes, {r['n_dof']} DOF", (t, num(r["err_same_dt_tip1"])), fontsize=7,
                    xytext=(4, -10), textcoords="offset points")
    ax.invert_xaxis()
    ax.set_xlabel("tolerance")
    ax.set_ylabel("RMS error over 10-30 s / RMS")
    ax.set_title('modes = "auto": what each tolerance buys (fixed-fixed, Section 5 scene)')
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(d / "auto.png", dpi=110)
    plt.close(fig)
    summary.append('- modes = "auto" (fixed-fixed; errors against the full FE model with the same mesh, dt and alpha; '
                   'against the Pareto reference in brackets):')
    for r in rows:
        summary.append(f"  - tolerance {r['tolerance']}: modes {r['modes']}, {r['n_dof']} DOF, {num(r[X]):.3f} s, "
                       f"tip {num(r['err_same_dt_tip1']):.2e}, F1 {num(r['err_same_dt_F1']):.2e} "
                       f"({num(r['err_tip1']):.2e}, {num(r['err_F1']):.2e}), meets tolerance: {r['meets_tolerance'] == '1'}")


def plot_convergence(d, summary):
    lad = read(d / "dt_convergence.csv")
    mesh = read(d / "mesh_convergence.csv")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    ax = axes[0]
    dt = np.array([num(r["dt"]) for r in lad])
    for key, lab, m in [("rms_change_tip1", "tip $\\bar x_1$: |ΔRMS| / RMS on halving Δt", "o"),
                        ("rms_change_F1", "root $F_1$: |ΔRMS| / RMS", "s"),
                        ("diff_to_half_tip1", "tip $\\bar x_1$: RMS(x − x$_{Δt/2}$) / RMS", "^"),
                        ("diff_to_half_F1", "root $F_1$: RMS(x − x$_{Δt/2}$) / RMS", "v")]:
        y = np.array([num(r[key]) for r in lad])
        ax.loglog(dt, y, marker=m, label=lab)
    ax.axhline(1e-3, c="r", ls=":", lw=1)
    ax.text(dt.min(), 1.1e-3, "0.1 %", color="r", fontsize=8)
    ref = next(r for r in lad if r["is_reference"] == "1")
    ax.axvline(num(ref["dt"]), c="g", ls="--", lw=1)
    ax.text(num(ref["dt"]) * 1.05, 2e-5, f"reference Δt = {ref['dt']} s", color="g", fontsize=8, rotation=90)
    failed = [f"Δt = {r['dt']} s failed: {r['failure'][:60]}" for r in lad if r["failure"]]
    if failed:
        ax.text(0.02, 0.97, "\n".join(failed), transform=ax.transAxes, fontsize=6.5, color="r", va="top")
    ax.set_xlabel("Δt, s")
    ax.set_ylabel("change when Δt is halved")
    ax.set_title("Full FE reference (2 x 10 elements): convergence in Δt")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax = axes[1]
    for key, lab, m in [("err_tip1", "tip $\\bar x_1$", "o"), ("err_F1", "root $F_1$", "s")]:
        ax.semilogy([int(r["n_dof"]) for r in mesh], [num(r[key]) for r in mesh], m, label=lab)
    for r in mesh:
        ax.annotate(f"{r['substructures']}x{r['elements']}", (int(r["n_dof"]), num(r["err_tip1"])), fontsize=7,
                    xytext=(4, 2), textcoords="offset points")
    ax.set_xlabel("DOF of the full FE model")
    ax.set_ylabel("RMS difference from the 2 x 10 reference / RMS")
    ax.set_title(f"Mesh and substructure refinement (full FE, Δt = {mesh[0]['dt']} s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle("Convergence panel (not on the Pareto chart: these change the model, not its solution)")
    fig.tight_layout()
    fig.savefig(d / "convergence.png", dpi=110)
    plt.close(fig)
    summary.append(f"- Reference: full FE, 2 x 10 elements, Δt = {ref['dt']} s; halving Δt changes the RMS of tip x1 "
                   f"over 10-30 s by {100 * num(ref['rms_change_tip1']):.3f} % and of F1 by {100 * num(ref['rms_change_F1']):.4f} % "
                   f"(RMS of the difference: {100 * num(ref['diff_to_half_tip1']):.3f} %, {100 * num(ref['diff_to_half_F1']):.3f} %).")
    for r in mesh:
        summary.append(f"  - mesh {r['substructures']} x {r['elements']} ({r['n_dof']} DOF): difference from the reference "
                       f"tip {num(r['err_tip1']):.2e}, F1 {num(r['err_F1']):.2e}")


STATUS = ["ok", "inaccurate", "energy", "drift", "gap", "newton", "diverged", "frames", "step"]
COLORS = ["#4daf4a", "#ffd92f", "#fc8d62", "#8da0cb", "#a6761d", "#e41a1c", "#7f0000", "#984ea3", "#555555"]
SHORT = {"ok": "", "inaccurate": "", "energy": "E", "drift": "C", "gap": "G", "newton": "N", "diverged": "NaN",
         "frames": "F", "step": "S"}


def plot_stability(d, summary):
    plot_stability_map(d, summary, "stability.csv", "alpha", "α", "stability.png", "Newmark")
    if (d / "stability_ga.csv").is_file():
        plot_stability_map(d, summary, "stability_ga.csv", "rho_inf", "generalized-α ρ∞", "stability_ga.png", "generalized-α")
    else:
        print(f"study.py: {d / 'stability_ga.csv'} not found, stability_ga.png skipped")


def plot_stability_map(d, summary, name, ykey, ylabel, png, integrator):
    """One stability chart: a panel per (model, variant), cells over ykey (rows) and dt (columns)."""
    rows = read(d / name)
    panels = sorted({(int(r["panel"]), r["model"], r["variant"]) for r in rows})
    alphas = sorted({num(r[ykey]) for r in rows})
    dts = sorted({num(r["dt"]) for r in rows})
    ncol = min(3, len(panels)) if len(panels) != 4 else 2
    nrow = math.ceil(len(panels) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.2 * ncol, 3.9 * nrow), squeeze=False)
    cmap = ListedColormap(COLORS)
    for ax, (p, model, variant) in zip(axes.flat, panels):
        grid = np.full((len(alphas), len(dts)), np.nan)
        for r in rows:
            if int(r["panel"]) != p:
                continue
            i, j = alphas.index(num(r[ykey])), dts.index(num(r["dt"]))
            grid[i, j] = STATUS.index(r["status"])
            err = max(num(r["err_tip1"]), num(r["err_F1"]))
            if r["status"] in ("ok", "inaccurate"):
                txt = f"{100 * err:.2g}%"
            else:
                txt = SHORT[r["status"]]
                if r["status"] == "energy":
                    txt += f" {100 * num(r['energy_rel']):.0f}%"
                if r["t_fail"]:
                    txt += f"\n{num(r['t_fail']):.0f}s"
            ax.text(j, i, txt, ha="center", va="center", fontsize=6.5)
        ax.imshow(grid, cmap=cmap, vmin=-0.5, vmax=len(STATUS) - 0.5, origin="lower", aspect="auto")
        ax.set_xticks(range(len(dts)), [f"{x:g}" for x in dts], fontsize=7)
        ax.set_yticks(range(len(alphas)), [f"{a:g}" for a in alphas], fontsize=7)
        ax.set_xlabel("Δt, s", fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.set_title(f"{model} / {variant}", fontsize=9)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in COLORS]
    labels = ["stable (RMS error shown)", "inaccurate (> 5 %)", "E: energy balance > 5 % (value shown)", "C: constraint drift > 1e-6 L",
              "G: frame gap > 5 % of L_sub", "N: Newton not converged (t)", "NaN: state non-finite", "F: frame updates not converged",
              "S: other step error"]
    fig.legend(handles, labels, loc="lower center", ncol=5 if ncol > 2 else 3, fontsize=8)
    fig.suptitle(f"Stability map of the Section 5 scene ({integrator}): cells are runs over 30 s; failure reason per cell",
                 fontsize=12 if ncol > 2 else 10)
    fig.tight_layout(rect=(0, 0.06 if ncol > 2 else 0.1, 1, 0.97))
    fig.savefig(d / png, dpi=110)
    plt.close(fig)
    for p, model, variant in panels:
        rs = [r for r in rows if int(r["panel"]) == p]
        counts = {s: sum(r["status"] == s for r in rs) for s in STATUS}
        summary.append(f"- stability ({integrator}) {model} / {variant}: " + ", ".join(f"{k} {v}" for k, v in counts.items() if v))


def fit(x, y):
    x, y = np.asarray(x, float), np.asarray(y, float)
    k, c = np.polyfit(np.log(x), np.log(y), 1)
    return k, math.exp(c)


def plot_scaling(d, summary):
    rows = read(d / "scaling.csv")
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    fits = []
    for ax, sweep, xkey, xlabel in [(axes[0], "elements", "elements", "elements per substructure (2 substructures)"),
                                    (axes[1], "substructures", "substructures", "substructures (10 elements each)")]:
        for model in sorted({r["model"] for r in rows if r["sweep"] == sweep}):
            c = "k" if model == "full FE" else "tab:blue"
            rs = [r for r in rows if r["sweep"] == sweep and r["model"] == model]
            x = [int(r[xkey]) for r in rs]
            y = [num(r[SCALING_Y]) for r in rs]
            k, c0 = fit(x, y)
            fits.append((sweep, model, xkey, k))
            if len(x) > 3:
                fits.append((sweep, model, f"{xkey} (from {x[2]} on)", fit(x[2:], y[2:])[0]))
            ax.loglog(x, y, "o-", c=c, label=f"{model}: slope {k:.2f}")
            xs = np.array([min(x), max(x)])
            ax.loglog(xs, c0 * xs ** k, ":", c=c, lw=0.8)
            if model == "full FE":
                dof = [int(r["n_dof"]) for r in rs]
                kd, _ = fit(dof, y)
                fits.append((sweep, model, "n_dof", kd))
                axes[2].loglog(dof, y, "o-", label=f"full FE, {sweep} sweep: slope {kd:.2f} in DOF")
            else:
                for xi, yi, r in zip(x, y, rs):
                    ax.annotate(f"{r['n_dof']}", (xi, yi), fontsize=6, xytext=(2, -9), textcoords="offset points", color=c)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(f"time per step, µs (100 steps, median, {'thread CPU' if X.startswith('cpu') else 'wall'} time)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    ax.set_xlabel("DOF")
    ax.set_ylabel("time per step, µs")
    ax.set_title("full FE model against its DOF")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    axes[0].set_title("mesh refinement (numbers: DOF of the reduced model)", fontsize=9)
    axes[1].set_title("substructure count", fontsize=9)
    fig.suptitle("Scaling: time per step (thread CPU time, one core), log-log with fitted exponents")
    fig.tight_layout()
    fig.savefig(d / "scaling.png", dpi=110)
    plt.close(fig)
    with open(d / "scaling_fit.csv", "w") as f:
        f.write("sweep,model,against,exponent\n")
        for s, m, x, k in fits:
            f.write(f"{s},{m},{x},{k:.3f}\n")
    for s, m, x, k in fits:
        summary.append(f"- scaling ({s} sweep) {m}: time per step ∝ {x}^{k:.2f}")
    for r in rows:
        summary.append(f"  - {r['sweep']} {r['model']} {r['substructures']} x {r['elements']}: {r['n_dof']} DOF, "
                       f"{num(r['cpu_us_per_step']):.0f} µs/step (wall {num(r['us_per_step']):.0f}), {num(r['iterations_per_step']):.2f} iterations/step, "
                       f"{num(r['updates_per_step']):.2f} frame updates/step, setup {num(r['setup_s']):.3f} s")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default=str(ROOT / "out" / "study"))
    ap.add_argument("--clock", choices=["cpu", "wall"], default="cpu",
                    help="time axis: the thread's CPU time (default; robust on a shared machine) or the wall time")
    a = ap.parse_args()
    global X, SCALING_Y
    X, SCALING_Y = ("cpu_median", "cpu_us_per_step") if a.clock == "cpu" else ("wall_median", "us_per_step")
    d = pathlib.Path(a.dir)
    summary = ["# Study summary (generated by examples/study.py)", ""]
    settings = d / "settings.csv"
    if settings.is_file():
        summary.append("Settings: " + ", ".join(f"{r['key']}={r['value']}" for r in read(settings)))
        summary.append("")
    load = d / "load.txt"
    if load.is_file():
        summary.append("Load around the run (uptime; 2 cores): " + "; ".join(" ".join(l.split()) for l in load.read_text().splitlines()))
        summary.append("")
    for name, f in [("pareto.csv", plot_pareto), ("pareto.csv", plot_pareto_reduction), ("auto.csv", plot_auto), ("dt_convergence.csv", plot_convergence),
                    ("stability.csv", plot_stability), ("scaling.csv", plot_scaling)]:
        if (d / name).is_file():
            f(d, summary)
        else:
            print(f"study.py: {d / name} not found, skipped")
    (d / "summary.md").write_text("\n".join(summary) + "\n")
    print("\n".join(summary))
    for p in sorted(d.glob("*.png")):
        print("wrote", p)


if __name__ == "__main__":
    main()
