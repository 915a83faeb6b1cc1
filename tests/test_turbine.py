"""The NREL 5-MW turbine co-simulation (`flexblade.turbine`: three blade FMUs, `flexblade.aero`, ROSCO) against
what others computed, in short runs (the closed-loop runs over minutes are in benches/turbine_checks.py):
rigid blades at fixed speed and pitch against CCBlade, the pitch sign, the symmetry of the three blades,
the gravity phases, a short closed-loop run at rated, and the failures."""

import csv
import math
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

from flexblade import turbine
from test_aero import EXAMPLES, cc_rotor

RATED = 12.1 * math.pi / 30


def run(fmu_path, wind, t_end, **kw):
    tur = turbine.Turbine(fmu_path, wind, t_end, **kw)
    rows = []
    try:
        tur.run(rows.append)
    finally:
        tur.close()
    return tur, rows


def last_revolution(rows, omega, dt=0.02):
    n = int(round(2 * math.pi / omega / dt))
    return rows[-n:]


@pytest.fixture(scope="module")
def ccblade():
    from wisdem.ccblade import ccblade
    return ccblade


def test_rigid_rotor_at_fixed_speed_and_pitch_matches_ccblade(fmu_path, ccblade):
    """Blades 1e4 times stiffer, 12.1 rpm, pitch 0, 11.4 m/s with shear 0.2, shaft tilt 5° and precone
    2.5° upwind, no gravity: thrust and aerodynamic torque over the last whole revolution of 6 s against
    CCBlade's `evaluate` at the same wind, speed, pitch, tilt, precone and shear, within 0.5 %."""
    tur, rows = run(fmu_path, turbine.Wind(11.4, shear=0.2), 6.0, fixed_speed=RATED, fixed_pitch=0.0, gravity=False, rigid=True)
    rev = last_revolution(rows, RATED)
    T, Q = np.mean([r["thrust"] for r in rev]), np.mean([r["aero_torque"] for r in rev])
    cc = cc_rotor(ccblade, tur.rotor, precone=-turbine.PRECONE, tilt=turbine.TILT, shear=0.2)
    want = cc.evaluate([11.4], [12.1], [0.0])[0]
    assert T == pytest.approx(want["T"][0], rel=5e-3)
    assert Q == pytest.approx(want["Q"][0], rel=5e-3)
    # The rigid blades do not deflect (less than 1 mm at the tip).
    assert max(abs(r["tip_oop_1"]) for r in rev) < 1e-3


def test_positive_rosco_pitch_lowers_the_aerodynamic_torque(fmu_path):
    """+1° of ROSCO pitch (towards feather) at 14 m/s lowers the aerodynamic torque: the FMU's pitch is
    the opposite rotation about the blade axis."""
    torque = []
    for pitch in (8.0, 9.0):
        _, rows = run(fmu_path, turbine.Wind(14.0), 1.0, fixed_speed=RATED, fixed_pitch=math.radians(pitch),
                      gravity=False, rigid=True)
        torque.append(np.mean([r["aero_torque"] for r in rows[-10:]]))
    assert torque[1] < 0.95 * torque[0], torque


def test_three_blades_agree_without_gravity_tilt_and_shear(fmu_path):
    """Flexible blades at fixed speed, no gravity, tilt or shear: the three root moments agree to 1e-6
    (of their size) at every step, the transient included; with gravity (rigid blades), the root edge
    moments' once-per-revolution parts are 120° apart (within 2°)."""
    _, rows = run(fmu_path, turbine.Wind(11.4), 2.0, fixed_speed=RATED, fixed_pitch=0.0, gravity=False, tilt=False)
    for q in ("root_M_flap", "root_M_edge"):
        a = np.array([[r[f"{q}_{k}"] for k in (1, 2, 3)] for r in rows])
        scale = np.abs(a).max()
        assert np.abs(a - a[:, :1]).max() <= 1e-6 * scale, q
    # The signs of OpenFAST's RootMyb (thrust downwind: positive) and RootMxb (loads that drive the
    # rotor: positive), which root.M_flap keeps and root.M_edge turns (docs/system.md).
    assert rows[-1]["root_M_flap_1"] > 0 and rows[-1]["root_M_edge_1"] < 0, (rows[-1]["root_M_flap_1"], rows[-1]["root_M_edge_1"])
    _, rows = run(fmu_path, turbine.Wind(11.4), 6.0, fixed_speed=RATED, fixed_pitch=0.0, rigid=True)
    rev = last_revolution(rows, RATED)
    t = np.array([r["time"] for r in rev])
    phases = []
    for k in (1, 2, 3):
        m = np.array([r[f"root_M_edge_{k}"] for r in rev])
        c = np.sum((m - m.mean()) * np.exp(-1j * RATED * t))
        phases.append(np.angle(c))
    for k in (1, 2):
        d = math.degrees((phases[k] - phases[0]) % (2 * math.pi))
        assert abs(d - 120.0 * k) < 2.0 or abs(d - (360.0 - 120.0 * k)) < 2.0, (k, d)


def test_blade_energy_balance_over_whole_revolutions(fmu_path):
    """Issue 20's check 3 on flexible blades at 12.1 rpm, pitch 0, 11.4 m/s, with gravity, shaft tilt and
    shear 0.2 (1P loading): over the two whole revolutions after t = 6 s, the blades' power into the hub,
    the mean of Σ τ_i Ω (τ_i from the root loads, as the hub equation reads them), equals the mean
    `aero_power` (the master's Σ F·v + M·ω of the station loads) minus the blades' structural damping
    (`energy.damping`) and the change of their kinetic and strain energy. The issue asks 0.5 % of the
    aerodynamic power; this asks 0.1 %. Measured: 5.1245 MW against 5.1267 MW (4.2e-4), with
    aerodynamic power 5.1192 MW, damping 175 W and the blades' energy falling by 7.7 kW as their
    transient settles. What is left is the numerical damping of α = 0.08 and gravity's work (zero
    over whole revolutions of a periodic motion, not exactly of one still settling)."""
    tur = turbine.Turbine(fmu_path, turbine.Wind(11.4, shear=0.2), 0.0, fixed_speed=RATED, fixed_pitch=0.0)
    try:
        names = ["energy.kinetic", "energy.strain", "energy.damping"]

        def energies():
            return np.array([b.fmu.getReal([b.vars[n].valueReference for n in names]) for b in tur.blades])

        for _ in range(300):
            tur.step()
        e0 = energies()
        n = 2 * int(round(2 * math.pi / RATED / tur.dt))
        aero, hub = [], []
        for _ in range(n):
            row = tur.step()
            aero.append(row["aero_power"])
            hub.append(sum(tur.hub_torque(r) for r in tur.reads) * tur.omega)
        e1 = energies()
    finally:
        tur.close()
    T = n * tur.dt
    d_kin, d_strain, d_damp = (e1 - e0).sum(axis=0)
    want = np.mean(aero) - d_damp / T - (d_kin + d_strain) / T
    assert abs(np.mean(hub) - want) <= 1e-3 * np.mean(aero), (np.mean(hub), want, np.mean(aero), d_damp / T, (d_kin + d_strain) / T)


def test_closed_loop_at_16_m_s_finds_the_rated_point(fmu_path):
    """ROSCO in the loop at 16 m/s on rigid blades, started at the steady point: over the last 5 s of 15 s
    the mean pitch within 0.5° of the pitch at which the rigid rotor (CCBlade's equations,
    `turbine.steady_start`) gives 5 MW / 0.944 at 12.1 rpm (measured 11.964° against 11.948°), the rotor
    speed within 1 % of 12.1 rpm, the generator power within 1 % of 5 MW, and the aerodynamic power equal
    to the generator power over the efficiency within 0.5 % (the drivetrain's steady energy balance)."""
    tur, rows = run(fmu_path, turbine.Wind(16.0), 15.0, rigid=True)
    last = rows[-250:]
    mean = lambda k: np.mean([r[k] for r in last])  # noqa: E731
    assert abs(math.degrees(mean("pitch") - rows[0]["pitch"])) < 0.5, (mean("pitch"), rows[0]["pitch"])
    assert mean("rotor_speed") == pytest.approx(RATED, rel=1e-2)
    assert mean("gen_power") == pytest.approx(5e6, rel=1e-2)
    assert mean("aero_power") == pytest.approx(mean("gen_power") / turbine.GEN_EFF, rel=5e-3)
    assert 1 <= np.mean([r["iterations"] for r in rows]) <= 6


def test_a_failing_fmu_step_ends_the_run_with_time_and_cause(fmu_path, tmp_path):
    """The FMU refusing a step (Newton capped at one iteration) ends the run: TurbineError naming the
    time and the FMU; through the command line, exit status 1, the message on stderr and the CSV
    written up to the failure (its header here, the first step failing)."""
    with pytest.raises(turbine.TurbineError) as e:
        run(fmu_path, turbine.Wind(11.4), 1.0, extra={"max_iterations": 1})
    assert "t = 0.02 s" in str(e.value) and "FMU" in str(e.value), str(e.value)
    out = tmp_path / "cli"
    r = subprocess.run([sys.executable, "-m", "flexblade.turbine", "--wind", "11.4", "--t-end", "0.1", "--out", str(out),
                        "--fmu", fmu_path, "--set", "max_iterations=1"], capture_output=True, text=True)
    assert r.returncode == 1 and "t = 0.02 s" in r.stderr and "FMU" in r.stderr, r.stderr
    assert (out / "turbine.csv").read_text().splitlines()[0].startswith("time,wind,rotor_speed")


def test_a_failing_controller_ends_the_run(fmu_path, tmp_path):
    """A DISCON.IN that ROSCO refuses (VS_ControlMode 9) ends the run at the first step with ROSCO's own
    message (its fail flag is checked after every call)."""
    examples = tmp_path / "NREL-5MW"
    shutil.copytree(EXAMPLES, examples)
    d = examples / "DISCON.IN"
    d.write_text(d.read_text().replace("2                   ! VS_ControlMode", "9                   ! VS_ControlMode"))
    with pytest.raises(turbine.TurbineError) as e:
        run(fmu_path, turbine.Wind(11.4), 1.0, examples=examples)
    assert "controller" in str(e.value) and "ROSCO" in str(e.value), str(e.value)


def test_power_curve_runs_each_wind_speed_and_resumes(fmu_path, tmp_path):
    """`--power-curve 10:12:2` (2 s runs, means over the last 1 s): power_curve.csv has the issue's
    columns, one row per wind speed, and each row is exactly the means of the same run made directly
    (`turbine.simulate`: the parallel workers change nothing); a failing run (Newton capped at one
    iteration) is reported with its message and exit status 1; a rerun with the same settings runs
    nothing and leaves the runs' files as they were."""
    from flexblade import power_curve
    out = tmp_path / "pc"
    cmd = [sys.executable, "-m", "flexblade.turbine", "--power-curve", "10:12:2", "--t-end", "2", "--window", "1",
           "--out", str(out), "--fmu", fmu_path]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(out / "power_curve.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == power_curve.SUMMARY and [float(x["wind"]) for x in rows] == [10.0, 12.0]
    direct = power_curve.means(turbine.simulate(fmu_path, turbine.Wind(12.0), 2.0), 1.0)
    assert {k: float(v) for k, v in rows[1].items()} == direct
    assert (out / "power_curve.png").stat().st_size > 0
    stamps = {p.name: p.stat().st_mtime_ns for p in (out / "runs").iterdir()}
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0 and "(0 run now)" in r.stdout, (r.stdout, r.stderr)
    assert {p.name: p.stat().st_mtime_ns for p in (out / "runs").iterdir()} == stamps
    r = subprocess.run(cmd[:4] + ["10:10:1"] + cmd[5:] + ["--set", "max_iterations=1"], capture_output=True, text=True)
    assert r.returncode == 1 and "10 m/s failed" in r.stderr and "FMU" in r.stderr, r.stderr


def _flap_pulse(fmu_path, motion_in_inflow, steps=400, peak=1e5):
    """Flexible blades at 12.1 rpm, pitch 0, 11.4 m/s, no gravity, tilt or shear; from t = 6 s a pulse
    downwind at blade 1's tip, a half sine of 1e5 N over 0.5 s (short against the first flap period,
    1.3 s, long against the second's, which it leaves nearly unexcited). Returns, from the pulse's end,
    the time, blade 1's tip deflection out of the rotor plane minus blade 2's (the pulse's response
    alone: the blades are otherwise equal to 1e-6), the same difference of the stations' out-of-plane
    velocities and of the blades' kinetic energy, and the turbine (closed) with its inflow before the
    pulse."""
    tur = turbine.Turbine(fmu_path, turbine.Wind(11.4), 0.0, fixed_speed=RATED, fixed_pitch=0.0, gravity=False,
                          tilt=False, motion_in_inflow=motion_in_inflow, extra={"load_radius": 61.5})
    b1 = tur.blades[0]
    f_vr = [b1.vars[f"F_ext.x{c}"].valueReference for c in (1, 2, 3)]
    ke = [b.vars["energy.kinetic"].valueReference for b in tur.blades[:2]]
    t, d, dv, dke = [], [], [], []
    n_pulse = 25
    try:
        for k in range(300 + n_pulse + steps):
            if k == 300:
                inflow = tur.last_inflow
            if 300 <= k < 300 + n_pulse:
                # The FMU holds F_ext over the step: the half sine at the step's midpoint.
                b1.fmu.setReal(f_vr, list(peak * math.sin(math.pi * (k - 300 + 0.5) / n_pulse) * tur.axis))
            if k == 300 + n_pulse:
                b1.fmu.setReal(f_vr, [0.0, 0.0, 0.0])
            row = tur.step()
            if k >= 300 + n_pulse:
                t.append(row["time"] - 6.0 - 0.02 * n_pulse)
                d.append(row["tip_oop_1"] - row["tip_oop_2"])
                v = [r["v"] @ tur.axis for r in tur.reads[:2]]
                dv.append(v[0] - v[1])
                dke.append(tur.blades[0].fmu.getReal([ke[0]])[0] - tur.blades[1].fmu.getReal([ke[1]])[0])
    finally:
        tur.close()
    return np.array(t), np.array(d), np.array(dv), np.array(dke), tur, inflow


def _damped_fit(t, d):
    """Least-squares damped sinusoid A e^(−ζωt) cos(ω√(1−ζ²) t + φ) + c: (ω, ζ)."""
    from scipy.optimize import curve_fit
    f = lambda t, a, z, w, p, c: a * np.exp(-z * w * t) * np.cos(w * np.sqrt(1 - z * z) * t + p) + c  # noqa: E731
    lo, hi = [-np.inf, 0.0, 0.0, -np.inf, -np.inf], [np.inf, 0.99, np.inf, np.inf, np.inf]
    spec = np.abs(np.fft.rfft(d - d.mean(), 8 * len(d)))
    w0 = 2 * np.pi * np.fft.rfftfreq(8 * len(d), t[1] - t[0])[np.argmax(spec[1:]) + 1]
    p, _ = curve_fit(f, t, d, p0=[np.abs(d).max(), 0.05, w0, 0.0, d.mean()], bounds=(lo, hi), max_nfev=20000)
    return abs(p[2]), abs(p[1])


def test_aerodynamic_damping_of_the_flap_mode(fmu_path):
    """Issue 20's check 6. The flap mode's damping ratio from a damped-sinusoid fit of blade 1's tip
    response to a pulse in operation (a half sine of 2e4 N over 0.5 s at the tip, 0.6 m of response:
    linear), 8 s from the pulse's end, against the quasi-steady estimate from the same polars,
    ζ_aero = Σ c_i φ_i² / (2 ω M):
      - c_i = ∂F_n,i/∂V_x,i, the change of station i's lumped normal force with the wind through it
        (the master's own BEM, CCBlade's equations, the induction re-solved with it: quasi-steady; a
        central difference of ±0.1 m/s at the inflow before the pulse); a downwind station velocity
        ẋ takes ẋ off V_x;
      - φ_i, the mode's out-of-plane shape at the stations (tip 1), and ω from the run without the
        stations' velocities in the inflow, whose response is the structural mode alone;
      - M = Σ m_i φ_i², the tip-normalized modal mass, with m_i ElastoDyn's BMassDen (unadjusted, 0.7 %
        above BeamDyn's blade) lumped as the loads are.
    Measured: ζ = 0.726 fitted, 0.716 above the structural run's, against 0.720 (M = 787 kg, ω = 4.70
    rad/s); asked within 15 %. Without the stations' velocities the fit shows the structural damping
    alone: 0.0101 against ζ = 0.0011 ω (stiffness-proportional) plus Newmark's numerical damping at
    α = 0.08, α ωΔt/2, together 0.0089; asked within 25 %."""
    runs = {mi: _flap_pulse(fmu_path, mi, peak=2e4) for mi in (True, False)}
    t0, d0, dv0, _, _, _ = runs[False]
    w0, z0 = _damped_fit(t0, d0)
    assert z0 == pytest.approx(0.0011 * w0 + 0.5 * 0.08 * w0 * 0.02, rel=0.25), (w0, z0)
    late = t0 > 2.0
    qd = dv0[late, -1]
    phi = (dv0[late].T @ qd) / (qd @ qd)
    t, d, _, _, tur, (vx, vy, theta) = runs[True]
    w, z = _damped_fit(t, d)
    rotor = tur.rotor
    ed = np.loadtxt(turbine.ROOT / "resources" / "nrel5mw" / "NRELOffshrBsline5MW_Blade.dat", skiprows=16, max_rows=49)
    m = rotor.lump(np.interp((rotor.r - turbine.HUB_RADIUS) / tur.length, ed[:, 0], ed[:, 2]))
    normal = lambda u: rotor.lump(rotor.solve(u, vy, 0.0, twist=rotor.twist + theta)["Np"])[0]  # noqa: E731
    c = (normal(vx + 0.1) - normal(vx - 0.1)) / 0.2
    z_qs = np.sum(c * phi ** 2) / (2 * w0 * np.sum(m * phi ** 2))
    assert z - z0 == pytest.approx(z_qs, rel=0.15), (z, z0, z_qs, w)


DECK = turbine.ROOT / "resources" / "nrel5mw"


def _stiffness(folder=DECK):
    """(η, K) of a BeamDyn blade deck: each station's η and its 6 × 6 stiffness matrix."""
    lines = (pathlib.Path(folder) / "NRELOffshrBsline5MW_BeamDyn_Blade.dat").read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if "Distributed Properties" in ln) + 1
    eta, stiffness = [], []
    while k < len(lines):
        if len(lines[k].split()) == 1:
            eta.append(float(lines[k]))
            stiffness.append([[float(v) for v in lines[k + 1 + r].split()] for r in range(6)])
            k += 14
        else:
            k += 1
    return np.array(eta), np.array(stiffness)


def _torsional_stiffness():
    """(η, G J) of the BeamDyn blade deck the FMU ships (K66 of each station's 6 × 6 stiffness matrix)."""
    eta, k = _stiffness()
    return eta, k[:, 5, 5]


def test_blades_rigid_in_torsion_keep_the_decks_bending(tmp_path):
    """`rigid_torsion` (`--rigid-torsion`): the deck written for blades that do not twist has G J 1e4
    times the deck's at every station and every other entry of the stiffness matrices as it is (the
    deck's own digits), and `rigid` multiplies the whole matrix."""
    eta, k = _stiffness()
    eta_t, k_t = _stiffness(turbine.write_stiff_blade(DECK, tmp_path / "torsion", torsion_only=True).parent)
    eta_r, k_r = _stiffness(turbine.write_stiff_blade(DECK, tmp_path / "rigid").parent)
    assert len(eta) == 49 and np.array_equal(eta_t, eta) and np.array_equal(eta_r, eta)
    assert np.allclose(k_t[:, 5, 5], 1e4 * k[:, 5, 5], rtol=1e-12, atol=0)
    rest = np.ones((6, 6), bool)
    rest[5, 5] = False
    assert np.array_equal(k_t[:, rest], k[:, rest])
    assert np.allclose(k_r, 1e4 * k, rtol=1e-12, atol=0)


def test_closed_loop_at_24_m_s_with_blades_that_do_not_twist(fmu_path):
    """Issue 20's closed-loop bound for flexible blades (the mean pitch within 1° of the rigid rotor's
    rated pitch) at 24 m/s, where the deck's blades miss it by their elastic twist (1.19° below,
    benches/turbine_checks.py; see the test below): blades that bend as the deck's but do not twist,
    as ElastoDyn's, over the last 5 s of 15 s within 1° (measured 0.010° above 22.024°), at 12.1 rpm
    within 1 % and 5 MW within 1 %; the deck's own blades settle lower, by more than 0.5° (measured
    1.19°), the controller answering their twist towards feather with less pitch."""
    means = {}
    for kind, kw in (("no twist", {"rigid_torsion": True}), ("deck", {})):
        _, rows = run(fmu_path, turbine.Wind(24.0), 15.0, **kw)
        last = rows[-250:]
        means[kind] = {k: np.mean([r[k] for r in last]) for k in ("pitch", "rotor_speed", "gen_power")}
        means[kind]["rated"] = rows[0]["pitch"]
    nt, deck = means["no twist"], means["deck"]
    assert abs(math.degrees(nt["pitch"] - nt["rated"])) < 1.0, means
    assert nt["rotor_speed"] == pytest.approx(RATED, rel=1e-2) and nt["gen_power"] == pytest.approx(5e6, rel=1e-2)
    assert math.degrees(nt["pitch"] - deck["pitch"]) > 0.5, means


def test_elastic_twist_at_24_m_s_is_the_quasi_static_torsion(fmu_path):
    """Why the flexible rotor runs 1.2° below the rigid rotor's pitch at 24 m/s (benches/turbine_checks.py;
    with the torsion 1e4 times stiffer and flap and edge flexible the gap is 0.014°): the blades twist
    towards feather under the aerodynamic pitching moment and the aerodynamic centre's arm. At fixed
    speed and pitch (12.1 rpm, 22° to feather, no gravity or tilt, 4 s), each blade's elastic twist
    read from the stations' orientations against the quasi-static θ(r) = ∫₀ʳ T(s) / G J(s) ds of the
    station torques T about the blade axis and the deck's G J, at 70 % span and the tip, within 3 %
    (measured −1.214° against −1.199° at 43 m, −2.893° against −2.905° at the tip, negative about the
    blade axis being towards feather; the estimate leaves out the sections' own inertia)."""
    tur = turbine.Turbine(fmu_path, turbine.Wind(24.0), 4.0, fixed_speed=RATED, fixed_pitch=math.radians(22.0), gravity=False, tilt=False)
    try:
        tur.run(lambda row: None)
        _, Mb, _, _ = tur.aerodynamics(tur.t)
        theta = tur.last_inflow[2]
    finally:
        tur.close()
    eta, gj = _torsional_stiffness()
    r = tur.rotor.r - turbine.HUB_RADIUS
    length = r[-1]  # the last AeroDyn node is the tip, where the deck's η = 1 (61.5 m)
    s = np.linspace(0.0, r[-1], 4001)
    inv_gj = 1.0 / np.interp(s / length, eta, gj)
    for b in range(3):
        torque = np.array([Mb[b, r > x, 2].sum() for x in s])
        f = torque * inv_gj
        quasi_static = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(s))])
        # θ is the station chord's angle in the inflow plane; a positive rotation about the blade axis lowers it.
        twist = -(np.unwrap(theta[b]) - theta[b][0])
        for i in (int(np.argmin(abs(r - 0.7 * length))), len(r) - 1):
            want = np.interp(r[i], s, quasi_static)
            assert abs(want) > math.radians(0.5), f"blade {b}: quasi-static twist {math.degrees(want):.3f}° at r = {r[i]:.1f} m"
            assert twist[i] == pytest.approx(want, rel=0.03), f"blade {b} at r = {r[i]:.1f} m"
