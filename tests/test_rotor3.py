"""The three-blade rotor master (examples/rotor3.py): three FMU instances on root_joint = 3 driven by a
rigid hub whose equation the master solves with the blades' rigid inertia as the interface Jacobian.

References, independent of the master:
- symmetry: three identical blades 120° apart under identical loads and no gravity are rotated copies,
  so their in-plane root forces sum to zero;
- the single blade: with J_hub = 0 and no generator, each of the three blades, loaded as in Section 5,
  must turn exactly as one blade does on the hinge (root_joint = 1), where the FMU itself integrates
  the rotation; the master's error is of the communication step's order, so it must shrink with it.
"""

import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples"))
from rotor3 import run_rotor, single_blade  # noqa: E402


def test_in_plane_hub_forces_cancel(fmu_path):
    r = run_rotor(fmu_path, 3.0, 0.02)
    hub = np.hypot(r["hub.F2"], r["hub.F3"])
    blade = np.sqrt(sum(r[f"root.F{c}#1"] ** 2 for c in (1, 2, 3)))
    on = blade > 1e-2 * blade.max()
    worst = np.max(hub[on] / blade[on])
    print(f"in-plane hub force / one blade's root force: at most {worst:.2e} (blade root force up to {blade.max():.4g} N)")
    assert worst < 1e-6
    # The blades are really loaded and turning, so the cancellation is not of zeros.
    assert blade.max() > 1e3 and r["omega"][-1] > 0.01


def test_three_blades_turn_as_one_blade_on_the_hinge(fmu_path):
    diffs = []
    for dt in (0.02, 0.01):
        ref = single_blade(fmu_path, 10.0, dt)
        r = run_rotor(fmu_path, 10.0, dt)
        assert np.allclose(r["t"][-1], 10.0)
        end = abs(r["omega"][-1] / ref[-1] - 1)
        worst = np.max(np.abs(r["omega"] - ref)) / ref[-1]
        print(f"dt = {dt} s: rotor speed at 10 s {r['omega'][-1]:.8f} rad/s, single blade {ref[-1]:.8f} rad/s "
              f"({end:.1e}); largest difference over 0-10 s {worst:.2e} of it; "
              f"{r['iterations'][1:].mean():.2f} blade steps per communication step")
        assert end < 1e-2
        # The three blades turn together (each reports the speed the master sent).
        for k in (1, 2, 3):
            assert np.max(np.abs(r[f"rotor.speed#{k}"] - r["omega"])) < 1e-6 * ref[-1]
        diffs.append(worst)
    assert diffs[1] < 0.5 * diffs[0], f"the difference does not shrink with the step: {diffs}"
