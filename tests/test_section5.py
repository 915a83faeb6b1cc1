"""The Section 5 scene through the FMU: the paper's checks (issue 3, 'Tests that must pass')."""

import re

import numpy as np
from fmpy import simulate_fmu

from conftest import ROOT, at


def documented_default_n_dof():
    """The n_dof of the default scene as the README's variable table states it."""
    readme = (ROOT / "README.md").read_text()
    row = next(line for line in readme.splitlines() if line.startswith("| `n_dof` |"))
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
