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
