"""The worst cells of the study's stability map (examples/study.rs, out/study/stability.csv) through the
FMU: each run must either complete with finite outputs at every communication point, or stop with
fmi2Error and a logged reason naming the time and the cause ("step failed at t = ... s: ..."). Never NaN
outputs, never a hang: each run is a child process with a time limit.

The cells (the map as of the study's first run, full FE and the paper's fixed-fixed 33-DOF model):
- full FE, alpha = 0, dt = 0.005: Newton fails at about 5.7 s (the alternating-mode instability);
- full FE, alpha = 0.3, dt = 0.2: completes, energy balance off by about 90 %;
- fixed-fixed, alpha = 0.08, dt = 0.02 (the scene's own step): energy grows late in the run;
- fixed-fixed, alpha = 0.15, dt = 0.2: completes with the energy balance off by about 110 %;
- full FE, frames never updated, alpha = 0.3, dt = 0.2: Newton fails at about 7.6 s;
- fixed-fixed at twice the rotor speed (P0 and Omega_n doubled), alpha = 0, dt = 0.2;
and from the generalized-alpha panels (integrator = 1, docs/study/stability_ga.png):
- full FE at twice the rotor speed, rho_inf = 0.852, dt = 0.2: Newton fails at about 25 s;
- fixed-fixed at twice the rotor speed, rho_inf = 0.8, dt = 0.2: Newton fails at about 29 s;
- fixed-fixed, rho_inf = 1 (the trapezoidal rule), dt = 0.005: completes (23 % off the reference in
  root F1 before the trapezoidal rule's root loads became its consistent multipliers; 0.25 % now).
Which of the two outcomes a cell has may change as the solver improves; the contract does not.
"""

import math
import multiprocessing as mp

import pytest

from conftest import FMICallException, Instance

LIMIT_S = 120.0
OUT = ["tip.x1", "root.F1", "energy.kinetic", "energy.strain", "work.external", "constraint_residual",
       "frame_gap", "rotor.speed"]

CELLS = [
    ("full alpha=0 dt=0.005", {"reduction": 0, "alpha": 0.0, "dt": 0.005}, 8.0, 0.2),
    ("full alpha=0.3 dt=0.2", {"reduction": 0, "alpha": 0.3, "dt": 0.2}, 30.0, 0.2),
    ("ff alpha=0.08 dt=0.02", {"reduction": 1, "alpha": 0.08, "dt": 0.02}, 30.0, 0.2),
    ("ff alpha=0.15 dt=0.2", {"reduction": 1, "alpha": 0.15, "dt": 0.2}, 30.0, 0.2),
    ("full frozen frames alpha=0.3 dt=0.2", {"reduction": 0, "alpha": 0.3, "dt": 0.2, "update_frames": False},
     10.0, 0.2),
    ("ff speed x2 alpha=0 dt=0.2", {"reduction": 1, "alpha": 0.0, "dt": 0.2, "P0": -70000.0, "Omega_n": 3.2},
     30.0, 0.2),
    ("full GA 0.852 speed x2 dt=0.2", {"reduction": 0, "integrator": 1, "rho_inf": 0.852, "dt": 0.2, "P0": -70000.0,
                                       "Omega_n": 3.2}, 30.0, 0.2),
    ("ff GA 0.8 speed x2 dt=0.2", {"reduction": 1, "integrator": 1, "rho_inf": 0.8, "dt": 0.2, "P0": -70000.0,
                                   "Omega_n": 3.2}, 30.0, 0.2),
    ("ff GA 1 dt=0.005", {"reduction": 1, "integrator": 1, "rho_inf": 1.0, "dt": 0.005}, 8.0, 0.2),
]


def _run(md, unzipdir, params, stop, h, queue):
    """Child process: steps the cell and reports how it ended."""
    inst = Instance(md, unzipdir)
    try:
        inst.initialize(params, stop=stop)
        t, n = 0.0, int(round(stop / h))
        for k in range(n):
            try:
                inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except FMICallException as e:
                # The outputs of the last good state must still be readable and finite.
                values = inst.get_reals(OUT)
                queue.put({"end": "error", "t": t, "exc": str(e), "errors": inst.log.errors(),
                           "finite_after_error": all(math.isfinite(v) for v in values)})
                return
            t = (k + 1) * h
            values = inst.get_reals(OUT)
            bad = [name for name, v in zip(OUT, values) if not math.isfinite(v)]
            if bad:
                queue.put({"end": "nan", "t": t, "bad": bad})
                return
        queue.put({"end": "completed", "t": t})
    except Exception as e:  # pragma: no cover - reported to the parent
        queue.put({"end": "exception", "exc": repr(e), "log": inst.log.text()})


@pytest.mark.parametrize("name,params,stop,h", CELLS, ids=[c[0] for c in CELLS])
def test_worst_cells_end_cleanly(md, unzipdir, name, params, stop, h):
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    p = ctx.Process(target=_run, args=(md, unzipdir, params, stop, h, queue))
    p.start()
    p.join(LIMIT_S)
    if p.is_alive():
        p.kill()
        p.join()
        pytest.fail(f"{name}: no result within {LIMIT_S} s (a hang)")
    assert not queue.empty(), f"{name}: the child process died (exit code {p.exitcode})"
    r = queue.get()
    assert r["end"] in ("completed", "error"), f"{name}: {r}"
    if r["end"] == "completed":
        assert abs(r["t"] - stop) < 1e-9
        return
    # fmi2Error: the reason is logged under logStatusError, naming the failed step's time and its cause.
    assert r["errors"], f"{name}: fmi2Error without a logged reason"
    msg = r["errors"][-1]
    assert "step failed at t = " in msg, msg
    failed_at = float(msg.split("step failed at t = ")[1].split()[0])
    assert r["t"] - 1e-9 <= failed_at <= r["t"] + h + 1e-9, msg
    assert any(w in msg for w in ("Newton did not converge", "non-finite", "frame updates did not converge")), msg
    assert r["finite_after_error"], f"{name}: outputs not finite after the failed step"
