"""The three-blade rotor master (examples/rotor3.py): three FMU instances on root_joint = 3 driven by a
rigid hub whose equation the master solves with the blades' rigid inertia as the interface Jacobian.

References, independent of the master:
- symmetry: three identical blades 120° apart under identical loads and no gravity are rotated copies,
  so their in-plane root forces sum to zero;
- the single blade: with J_hub = 0 and no generator, each of the three blades, loaded as in Section 5,
  must turn exactly as one blade does on the hinge (root_joint = 1), where the FMU itself integrates
  the rotation; the master's error is of the communication step's order, so it must shrink with it;
- with a hub inertia J_hub = 3 I_b (and no generator) the rotor's angular momentum J_hub Ω + Σ H1_i
  is the time integral of the applied torques, the same as three single blades on the hinge have
  (the Section 5 load's torque barely depends on the motion), and Ω is half as large;
- the single blade with a hub: three blades on J_hub = 3 I_b are three copies of one hinged blade
  carrying a third of the hub, `hub_inertia` = I_b, where the FMU integrates blade and hub together;
  the master's error is of the communication step's order, so it must shrink with it;
- gravity: at a slow prescribed speed the blade's torque on the hub about x̄1 is its weight's moment,
  1P with amplitude g ∫ μ r dr, the first mass moment computed here from resources/paper_blade.csv
  the way the model discretises it (20 equal elements, μ at each element's midpoint by linear
  interpolation of the table, as the table's header states); the same sums give ∫ μ r² dr for
  blade.inertia_x1 (the table's calibrated 3.185e6 kg m²).
"""

import math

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


def test_a_hub_inertia_keeps_the_angular_momentum(fmu_path):
    h_single = single_blade(fmu_path, 10.0, 0.02, what="rotor.angular_momentum")[-1]
    w_single = single_blade(fmu_path, 10.0, 0.02)[-1]
    r = run_rotor(fmu_path, 10.0, 0.02, j_hub=0.0)
    j_hub = 3 * r["blade.inertia_x1#1"][0]
    r = run_rotor(fmu_path, 10.0, 0.02, j_hub=j_hub)
    h = j_hub * r["omega"][-1] + sum(r[f"rotor.angular_momentum#{k}"][-1] for k in (1, 2, 3))
    print(f"J_hub = 3 I_b: H at 10 s {h:.7g} N m s against 3 H1 of one hinged blade {3 * h_single:.7g} "
          f"({h / (3 * h_single) - 1:+.1e}); rotor speed {r['omega'][-1]:.6f} rad/s against half the single "
          f"blade's {w_single / 2:.6f} ({r['omega'][-1] / (w_single / 2) - 1:+.1e})")
    assert abs(h / (3 * h_single) - 1) < 1e-3
    assert abs(r["omega"][-1] / (w_single / 2) - 1) < 1e-2


def test_three_blades_on_a_hub_turn_as_one_blade_with_a_third_of_it(fmu_path):
    # With a hub the rotor speed is a state of the master (backward Euler, Ω_{n+1} = Ω_n + Δt Ω̇_{n+1})
    # and of the single blade's FMU (Newmark, γ = 0.58): both first order, so the difference is of order
    # (1 − γ) Δt Ω̇, largest where Ω̇ is (t ≈ 5 s), and halves with the step (measured ratio 0.502). At
    # 10 s, where the speed-up torque and Ω̇ are zero again, it is far smaller.
    ib = single_blade(fmu_path, 0.02, 0.02, what="blade.inertia_x1")[0]
    diffs, ends = [], []
    for dt in (0.02, 0.01):
        ref = single_blade(fmu_path, 10.0, dt, params={"hub_inertia": ib})
        r = run_rotor(fmu_path, 10.0, dt, j_hub=3 * ib)
        assert np.allclose(r["t"][-1], 10.0)
        end = abs(r["omega"][-1] / ref[-1] - 1)
        worst = np.max(np.abs(r["omega"] - ref)) / ref[-1]
        print(f"J_hub = 3 I_b, dt = {dt} s: rotor speed at 10 s {r['omega'][-1]:.8f} rad/s, single blade with "
              f"hub_inertia = I_b {ref[-1]:.8f} rad/s ({end:.1e}); largest difference over 0-10 s {worst:.2e} of it")
        assert end < 1e-2
        diffs.append(worst)
        ends.append(end)
    # The hub really slows the rotor: the same load spins the blade alone twice as fast.
    alone = single_blade(fmu_path, 10.0, 0.02)[-1]
    assert abs(alone / ref[-1] / 2 - 1) < 1e-2, f"blade alone {alone}, with the hub {ref[-1]}"
    assert diffs[1] < 0.55 * diffs[0], f"the difference does not halve with the step: {diffs}"
    assert ends[1] < 0.5 * ends[0], f"the difference at 10 s does not shrink with the step: {ends}"


ROOT = pathlib.Path(__file__).resolve().parents[1]
G = 9.81


def paper_blade_moments(elements=20):
    """∫ μ, ∫ μ r, ∫ μ r² dr about the root for piecewise-constant μ on equal elements."""
    lines = [ln for ln in (ROOT / "resources" / "paper_blade.csv").read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    names = lines[0].split(",")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    col = {n: data[:, i] for i, n in enumerate(names)}
    le = col["r_m"][-1] / elements
    a = np.arange(elements) * le
    mu = np.interp(a + 0.5 * le, col["r_m"], col["rho_kgm3"] * col["area_m2"])
    return (mu * le).sum(), (mu * ((a + le) ** 2 - a ** 2) / 2).sum(), (mu * ((a + le) ** 3 - a ** 3) / 3).sum()


def one_p_amplitude(fmu_path, omega, revolutions, params=None):
    """Least-squares fit of root.M1 = c0 + c1 sin ψ + c2 cos ψ over the last two revolutions of a blade
    turning at a prescribed constant speed under gravity along −x̄3; returns (amplitude, inertia_x1)."""
    period = 2 * math.pi / omega
    r = run_rotor(fmu_path, revolutions * period, 0.02, blades=1, prescribed=lambda t: omega,
                  params={"gravity.x3": -G, **(params or {})})
    sel = r["t"] >= (revolutions - 2) * period
    psi = r["rotor.azimuth#1"][sel]
    c = np.linalg.lstsq(np.column_stack([np.ones_like(psi), np.sin(psi), np.cos(psi)]), r["root.M1#1"][sel],
                        rcond=None)[0]
    return math.hypot(c[1], c[2]), r["blade.inertia_x1#1"][0]


def test_gravity_gives_the_1p_torque_of_the_weight(fmu_path):
    mass, s1, s2 = paper_blade_moments()
    assert abs(mass / 1e4 - 1) < 1e-6  # the table's stated 10 t: the sums read the table as the model does
    slow, inertia = one_p_amplitude(fmu_path, 0.2, 3)
    print(f"blade.inertia_x1 = {inertia:.6g} kg m² against ∫ μ r² dr = {s2:.6g} kg m²")
    assert abs(inertia / s2 - 1) < 1e-9
    print(f"0.2 rad/s: 1P amplitude of root.M1 {slow:.6g} N m against g ∫ μ r dr = {G * s1:.6g} N m "
          f"({slow / (G * s1) - 1:+.2%})")
    assert abs(slow / (G * s1) - 1) < 5e-3
    fast, _ = one_p_amplitude(fmu_path, 1.6, 8)
    print(f"1.6 rad/s: 1P amplitude {fast:.6g} N m ({fast / (G * s1) - 1:+.2%} against g ∫ μ r dr)")
    # Reported, not specified: centrifugal stiffening of the edgewise sag raises it by a few per cent.
    assert 0 < fast / slow - 1 < 0.05


class _Held:
    """An FMU stand-in for `iterate_hub`: its state functions do nothing, and it counts the trials."""

    def getFMUstate(self):
        return object()

    def setFMUstate(self, state):
        pass

    def freeFMUstate(self, state):
        pass


def test_hub_iteration_with_the_last_slope_lands_on_a_linear_root_in_two_trials():
    """`iterate_hub` on an exactly linear hub equation F(acc) = c + f' acc (the blades' response is
    linear in the hub acceleration up to their Newton tolerance), root acc* = c / (1 − f'): without a
    slope the second trial is the fixed-point step and the third the secant, which is exact; given the
    secant slope f' − 1 from an earlier step (`memo`), the second trial is the root itself. Both end
    within the stated tolerance of acc*, and the memo holds the slope for the next step."""
    from flexblade import rotor
    c, fp = 3.0e-3, 0.82
    root = c / (1 - fp)
    fmus = [_Held(), _Held(), _Held()]
    trials = []

    def take(acc):
        trials.append(acc)
        return acc

    def fixed_point(reads, acc):
        return c + fp * reads

    converged = lambda res, a: abs(res) < 1e-8 * abs(a) + 1e-9  # noqa: E731
    acc, _, k = rotor.iterate_hub(fmus, take, fixed_point, 0.0, converged, 0.0)
    assert k == 3 and abs(acc - root) <= 1e-9 * root
    memo = {}
    trials.clear()
    acc, _, k = rotor.iterate_hub(fmus, take, fixed_point, 0.0, converged, 0.0, memo=memo)
    assert k == 3 and abs(memo["slope"] - (fp - 1)) < 1e-9
    trials.clear()
    acc, _, k = rotor.iterate_hub(fmus, take, fixed_point, 0.5 * root, converged, 0.0, memo=memo)
    assert k == 2 and abs(acc - root) <= 1e-9 * root, (k, acc, root, trials)
