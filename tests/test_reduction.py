"""The paper's two 33-DOF reduced models against the full FE model, through the FMU (issue 4), with
the frames updated every step as in Section 5."""

import numpy as np
import pytest
from fmpy import simulate_fmu

NAMES = ["tip.x1", "root.F1", "n_dof"]


@pytest.fixture(scope="module")
def runs(fmu_path):
    return {r: simulate_fmu(fmu_path, output_interval=0.02, output=NAMES,
                            start_values={"reduction": r}) for r in (0, 1, 2)}


def deviation(full, red, name):
    """max over 12 <= t <= 30 s of |reduced - full| / max |full| (a pointwise ratio is 0/0 near 10 s)."""
    sel = full["time"] >= 12.0
    return np.max(np.abs(red[name][sel] - full[name][sel])) / np.max(np.abs(full[name]))


def test_reduced_models_have_33_dof(runs):
    assert runs[0]["n_dof"][-1] == 132
    assert runs[1]["n_dof"][-1] == 33 and runs[2]["n_dof"][-1] == 33


def test_fixed_fixed_follows_the_full_model_and_fixed_free_does_not(runs):
    # Paper, Section 5.2: fixed-fixed "very close to the full FE model"; fixed-free "notably changed".
    for name in ("tip.x1", "root.F1"):
        ff = deviation(runs[0], runs[1], name)
        fr = deviation(runs[0], runs[2], name)
        assert ff < 0.02, (name, ff)
        assert fr >= 3 * ff, (name, fr, ff)


def test_modes_omega_reaches_the_mode_computation(instance):
    """modes_omega: the default (negative, meaning Omega_n) and an explicit Omega_n give bit-identical
    runs; the standstill modes (modes_omega = 0) give a different basis and so a different run."""
    from conftest import co_simulate

    def run(extra):
        params = {"reduction": 1, "frame_update_tol": 1e-3, **extra}
        return co_simulate(instance(), [0.2] * 15, params=params)[1]

    default, explicit, standstill = run({}), run({"modes_omega": 1.6}), run({"modes_omega": 0.0})
    assert np.array_equal(default, explicit)
    assert np.max(np.abs(standstill - default)) > 1e-9


@pytest.mark.parametrize("reduction,boundary", [(1, 12 + 6), (2, 6 + 6)])
def test_auto_modes_meet_their_tolerance_through_the_fmu(instance, reduction, boundary):
    """modes = "auto", tolerance 1e-2, fixed-fixed and fixed-free: the model the log reports (its kept
    mode counts) is the one that ran (an explicit run with those counts is bit-identical), n_dof is its
    size (the boundary DOF, 12 + 6 for the fixed-fixed pair and 6 + 6 for the fixed-free one, plus the
    kept modes) and below the full model's, and the RMS errors of tip.x1 and root.F1 over 10-30 s
    against the full FE model with the same mesh, dt and alpha meet the tolerance."""
    import re
    from conftest import Log, co_simulate

    names = ["tip.x1", "root.F1"]
    steps = [0.02] * 1500
    tol = 1e-2
    _, full = co_simulate(instance(), steps, params={"reduction": 0}, names=names)
    log = Log()
    inst = instance(log)
    inst.fmu.setDebugLogging(True, ["logSolver"])
    t, auto = co_simulate(inst, steps, params={"reduction": reduction, "modes": "auto", "tolerance": tol}, names=names)
    kept = [int(k) for k in re.findall(r"\+ (\d+) of \d+ fixed-interface modes", log.text())]
    assert len(kept) == 2, log.text()
    assert "modes = auto, tolerance 1e-2" in log.text()
    n_dof = inst.get("n_dof")
    assert n_dof == boundary + sum(kept) and n_dof < 132, (n_dof, kept)
    sel = t >= 10.0 - 1e-9
    for k, name in enumerate(names):
        err = np.sqrt(np.sum((auto[sel, k] - full[sel, k]) ** 2) / np.sum(full[sel, k] ** 2))
        assert err <= tol, (name, err)
    _, explicit = co_simulate(instance(), steps, params={"reduction": reduction, "modes": ",".join(map(str, kept))}, names=names)
    assert np.array_equal(explicit, auto)


@pytest.mark.parametrize("value", [0.0, 1.0, -1e-3, float("nan")])
def test_bad_tolerance_is_rejected(fmu_path, value):
    from conftest import FMICallException, Log

    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02, logger=log,
                     start_values={"reduction": 1, "modes": "auto", "tolerance": value})
    log.assert_error_mentions("'tolerance'")
