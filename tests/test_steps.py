"""Communication step sizes: h a multiple of dt gives the same substeps, so the results agree to 1e-12;
an irregular grid agrees with the regular one within the discretization error (dt vs dt/2)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import COMPARED, SECTION5_OUTPUTS, co_simulate, uniform_steps

NAMES = [n for n in SECTION5_OUTPUTS if n != "n_dof"]


def common_seconds(result):
    """Indices of the samples at whole seconds."""
    t = result["time"]
    return np.nonzero(np.abs(t - np.round(t)) < 1e-9)[0]


@pytest.mark.parametrize("h", [0.1, 1.0])
def test_steps_that_are_multiples_of_dt_agree(fmu_path, section5_full, h):
    r = simulate_fmu(fmu_path, output_interval=h, start_values={"reduction": 0}, output=NAMES)
    ia, ib = common_seconds(section5_full), common_seconds(r)
    assert len(ia) == len(ib) == 31
    assert np.allclose(section5_full["time"][ia], r["time"][ib], atol=1e-9)
    for n in NAMES:
        a, b = section5_full[n][ia], r[n][ib]
        scale = np.max(np.abs(section5_full[n]))  # relative to the signal's own size over the run
        assert np.max(np.abs(a - b)) <= 1e-12 * scale, (n, np.max(np.abs(a - b)) / scale)


def irregular_grid(dt, seconds, seed=5):
    """Steps between dt/2 and 2 dt (so every substep lies in [dt/2, dt]), landing on each whole second."""
    rng = np.random.default_rng(seed)
    steps = []
    for k in range(seconds):
        t = 0.0
        while 1.0 - t > 2.5 * dt:
            h = rng.uniform(0.5 * dt, 2.0 * dt)
            steps.append(h)
            t += h
        rest = 1.0 - t  # in (0.5 dt, 2.5 dt]: split it in two equal steps in (dt/4... 1.25 dt]
        if rest > 2.0 * dt:
            steps += [rest / 2, rest / 2]
        else:
            steps.append(rest)
    return steps


def test_irregular_grid_within_discretization_error(instance):
    """Max over whole seconds 1..4 of |irregular - regular(dt)| is at most |regular(dt/2) - regular(dt)|
    for every output (plus 1e-9 of the signal's size for the Newton tolerance)."""
    dt, seconds = 0.02, 4
    steps = irregular_grid(dt, seconds)
    assert all(0.25 * dt <= h <= 2.0 * dt for h in steps)
    params = {"reduction": 0}
    ta, a = co_simulate(instance(), uniform_steps(dt, seconds), params)
    tb, b = co_simulate(instance(), uniform_steps(dt, seconds), {**params, "dt": dt / 2})
    tc, c = co_simulate(instance(), steps, params)
    ia = [int(round(k / dt)) for k in range(1, seconds + 1)]
    ic = [int(np.argmin(np.abs(tc - k))) for k in range(1, seconds + 1)]
    assert np.allclose(tc[ic], np.arange(1, seconds + 1), atol=1e-9)
    for j, n in enumerate(COMPARED):
        scale = np.max(np.abs(a[:, j]))
        err_c = np.max(np.abs(c[ic, j] - a[ia, j]))
        err_b = np.max(np.abs(b[ia, j] - a[ia, j]))
        assert err_c <= err_b + 1e-9 * scale, (n, err_c, err_b)


def test_energies_read_apart_from_the_loads_are_the_current_ones(instance):
    """The FMU computes the energies and momenta (the costly part of the outputs) only when they are
    read. Read in their own fmi2GetReal, every 7th step of a run that otherwise reads only the loads,
    they equal, bit for bit, those of a run that reads everything at every step; and they move from
    step to step, so a stale value would show."""
    loads = ["tip.x1", "root.F1", "root.M2"]
    energies = ["energy.kinetic", "energy.strain", "rotor.angular_momentum", "blade.inertia_x1"]
    a, b = instance(), instance()
    a.initialize()
    b.initialize()
    t, h, seen = 0.0, 0.02, []
    for k in range(1, 50):
        for inst in (a, b):
            inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        want = a.get_reals(loads + energies)
        assert b.get_reals(loads) == want[:len(loads)]
        if k % 7 == 0:
            got = b.get_reals(energies)
            assert got == want[len(loads):], (k, got, want)
            seen.append(got)
    assert all(seen[i][0] != seen[i + 1][0] for i in range(len(seen) - 1))
