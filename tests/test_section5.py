"""The Section 5 scene through the FMU: the paper's checks (issue 3, 'Tests that must pass')."""

import re

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, at


def documented_default_n_dof():
    """The n_dof of the default scene as the variable table (docs/variables.md) states it."""
    doc = (ROOT / "docs" / "variables.md").read_text()
    row = next(line for line in doc.splitlines() if line.startswith("| `n_dof` |"))
    return int(re.search(r"\((\d+) for the default fixed-fixed model", row).group(1))


def test_default_simulation_runs_section5(fmu_path, instance):
    r = simulate_fmu(fmu_path)
    t = r["time"]
    assert t[0] == 0.0 and abs(t[-1] - 30.0) < 1e-9
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    # the default scene is Section 5: the rotor has spun up (loose bound; the exact checks follow)
    assert 1.4 < r["rotor.speed"][at(r, 10.0)] < 1.8
    inst = instance()
    inst.initialize({})
    # the default model is the paper's Craig-Bampton fixed-fixed model: 12 + 3 and 6 + 12 coordinates
    assert inst.get("n_dof") == documented_default_n_dof() == 33
    assert inst.get("reduction") == 1


def test_rotor_speed_at_10_s(section5_full):
    """The Eq. 55 speed-up ends near the nominal 1.6 rad/s (paper, Section 5)."""
    w = section5_full["rotor.speed"][at(section5_full, 10.0)]
    assert 1.57 <= w <= 1.63, w


def test_root_force_at_20_s(section5_full):
    """At t2 = 20 s the flapwise load has ramped to P1 = 1.5e5 N; the root force is within 10 % of it."""
    f = section5_full["root.F1"][at(section5_full, 20.0)]
    assert abs(f - 1.5e5) <= 0.10 * 1.5e5, f


def test_mean_root_force_after_20_s(section5_full):
    t = section5_full["time"]
    f = section5_full["root.F1"][(t > 20.0 + 1e-9) & (t <= 30.0 + 1e-9)]
    assert abs(f.mean() - 1.35e5) <= 0.03 * 1.35e5, f.mean()


def test_n_dof_full_model(section5_full):
    assert np.all(section5_full["n_dof"] == 132)


def test_frames_rotate_with_the_rotor(section5_full):
    """Fig. 7: the inner frames' angular velocity about x1 follows the rotor speed (within 5 % at 10 s)."""
    i = at(section5_full, 10.0)
    w = section5_full["rotor.speed"][i]
    for f in ("frame1.omega1", "frame2.omega1"):
        assert abs(section5_full[f][i] - w) <= 0.05 * abs(w), f


FRAME_OUTPUTS = [f"frame{k}.{q}{c}" for k in (1, 2) for q in ("theta", "omega", "alpha") for c in (1, 2, 3)]


@pytest.mark.parametrize("reduction", [0, 1, 2])
def test_frames_as_the_paper_describes_fig7(fmu_path, reduction):
    """Fig. 7 and its discussion (Section 5), for the FE model and both 33-DOF reduced models:
    in the operating sequence t > t2 = 20 s the first component of both frames' angular velocity is
    almost constant at 1.6 rad/s (within 1 %) and considerably larger than the second and third
    (at least five times their largest value); substructure 1's second and third components of theta,
    omega and alpha are considerably smaller than substructure 2's (at most half their largest value);
    and the angular acceleration about x1 is close to zero (its RMS at most a tenth of its peak in the
    speed-up, 0-10 s)."""
    r = simulate_fmu(fmu_path, output_interval=0.02, start_values={"reduction": reduction}, output=FRAME_OUTPUTS)
    t = r["time"]
    op, speed_up = t > 20.0 + 1e-9, t < 10.0
    peak = lambda k, q, c, sel=op: float(np.max(np.abs(r[f"frame{k}.{q}{c}"][sel])))
    for k in (1, 2):
        w1 = r[f"frame{k}.omega1"][op]
        assert np.all(np.abs(w1 - 1.6) <= 0.01 * 1.6), (k, w1.min(), w1.max())
        for c in (2, 3):
            assert 5.0 * peak(k, "omega", c) <= w1.min(), (k, c, peak(k, "omega", c))
        a1 = r[f"frame{k}.alpha1"]
        assert np.sqrt(np.mean(a1[op] ** 2)) <= 0.1 * peak(k, "alpha", 1, speed_up), k
    for q in ("theta", "omega", "alpha"):
        for c in (2, 3):
            assert peak(1, q, c) <= 0.5 * peak(2, q, c), (q, c, peak(1, q, c), peak(2, q, c))
