"""flexblade.aero (issue 20's aerodynamics) against CCBlade (`wisdem.ccblade`, NREL's implementation, which
the `rosco` package brings) on the NREL 5-MW rotor of the OpenFAST case that `rosco` ships: the readers of
the AeroDyn files (and their errors, naming file and line), rotor thrust and torque at six operating points
(regions 2 and 3, with precone, tilt and shear), the distributed loads with the motion terms a coupled
blade brings (per-station inflow, elastic twist, deflected geometry), the pitching moment, and ROSCO's own
Cp-Ct table (computed with CCBlade by the ROSCO toolbox)."""

import importlib.util
import math
import pathlib
import shutil

import numpy as np
import pytest

from flexblade import aero

EXAMPLES = pathlib.Path(importlib.util.find_spec("rosco").origin).parents[1] / "Examples" / "Test_Cases" / "NREL-5MW"


@pytest.fixture(scope="module")
def rotor():
    return aero.Rotor.nrel5mw(EXAMPLES)


@pytest.fixture(scope="module")
def ccblade():
    """CCBlade's module (its import costs about 6 s: wisdem/__init__ pulls in a large tree)."""
    from wisdem.ccblade import ccblade
    return ccblade


def cc_rotor(ccblade, rotor, precone=0.0, tilt=0.0, shear=0.0, precurve=None, presweep=None, twist=None):
    afs = [ccblade.CCAirfoil(p.table[0], [], p.table[1], p.table[2], p.table[3]) for p in rotor.polars]
    theta = np.rad2deg(rotor.twist if twist is None else twist)
    return ccblade.CCBlade(rotor.r, rotor.chord, theta, afs, rotor.Rhub, rotor.Rtip, B=3, rho=rotor.rho,
                           precone=math.degrees(precone), tilt=math.degrees(tilt), shearExp=shear, hubHt=90.0,
                           nSector=8, precurve=precurve, presweep=presweep,
                           precurveTip=0.0 if precurve is None else precurve[-1],
                           presweepTip=0.0 if presweep is None else presweep[-1])


def test_the_nrel5mw_files_read_as_openfast_gives_them(rotor):
    blade = aero.read_aerodyn_blade(EXAMPLES / "NRELOffshrBsline5MW_AeroDyn_blade.dat")
    # 19 nodes (the file's 20th row and its comment after NumBlNds rows are not read), 61.5 m span.
    assert len(blade["span"]) == 19 and blade["span"][-1] == pytest.approx(61.4999, abs=1e-9)
    assert blade["chord"].max() == pytest.approx(4.652) and math.degrees(blade["twist"][0]) == pytest.approx(13.308)
    assert sorted(set(blade["af_id"])) == list(range(1, 9))
    names = [p.name for p in aero.read_airfoil_names(EXAMPLES / "NRELOffshrBsline5MW_Onshore_AeroDyn15.dat")]
    assert names == ["Cylinder1.dat", "Cylinder2.dat", "DU40_A17.dat", "DU35_A17.dat", "DU30_A17.dat",
                     "DU25_A17.dat", "DU21_A17.dat", "NACA64_A17.dat"]
    # Stations: r = 1.5 m + span, the first moved inward as CCBlade moves a node on Rhub; Rtip = TipRad.
    assert (rotor.Rhub, rotor.Rtip) == (1.5, 63.0)
    assert rotor.Rhub < rotor.r[0] < rotor.r[1] and rotor.r[-1] == pytest.approx(62.9999)
    # The NACA64 polar at 0 deg as the file tabulates it (the smoothing spline stays within 0.01 of cl).
    polar = aero.read_polar(EXAMPLES / "Airfoils" / "NACA64_A17.dat")
    cl, cd, _ = polar.evaluate(0.0)
    i = int(np.argmin(np.abs(polar.table[0])))
    assert abs(cl - polar.table[1][i]) < 0.01 and abs(cd - polar.table[2][i]) < 0.002


@pytest.mark.parametrize("name, edit, words", [
    ("NRELOffshrBsline5MW_AeroDyn_blade.dat", lambda ls: ls[:10], ["end of file", "blade node 5 of NumBlNds = 19"]),
    ("NRELOffshrBsline5MW_AeroDyn_blade.dat", lambda ls: ls[:8] + ["1.0 x 2 3 4 5 6"] + ls[9:], [":9:", "blade node 3"]),
    ("NRELOffshrBsline5MW_AeroDyn_blade.dat", lambda ls: [l.replace("19   NumBlNds", "0   NumBlNds") for l in ls], ["NumBlNds = 0"]),
    ("Airfoils/DU40_A17.dat", lambda ls: [l.replace("136   NumAlf", "300   NumAlf") for l in ls], ["end of file", "NumAlf = 300"]),
    ("Airfoils/DU40_A17.dat", lambda ls: [ln for ln in ls if "NumTabs" not in ln], ["no line with NumTabs"]),
])
def test_bad_input_files_name_file_and_line(tmp_path, name, edit, words):
    src = EXAMPLES / name
    bad = tmp_path / src.name
    bad.write_text("\n".join(edit(src.read_text().splitlines())) + "\n")
    reader = aero.read_polar if "Airfoils" in name else aero.read_aerodyn_blade
    with pytest.raises(aero.InputError) as e:
        reader(bad)
    msg = str(e.value)
    assert str(bad) in msg and all(w in msg for w in words), msg


# (wind m/s, rotor speed rpm, pitch deg, precone deg, tilt deg, shear exponent): regions 2 and 3. Precone
# and tilt in CCBlade's sense (positive cones the blades upwind, away from the tower, and raises the
# rotor end): the NREL 5-MW's 2.5 and 5 deg.
POINTS = [(6.0, 7.5, 0.0, 0.0, 0.0, 0.0), (8.0, 9.2, 0.0, 2.5, 0.0, 0.0), (11.4, 12.1, 0.0, 2.5, 5.0, 0.2),
          (14.0, 12.1, 8.7, 2.5, 5.0, 0.2), (18.0, 12.1, 14.9, 2.5, 5.0, 0.0), (24.0, 12.1, 22.4, 2.5, 5.0, 0.2)]


@pytest.mark.parametrize("U, rpm, pitch, precone, tilt, shear", POINTS)
def test_rotor_thrust_and_torque_match_ccblade(rotor, ccblade, U, rpm, pitch, precone, tilt, shear):
    """Thrust and torque within 0.2 % of CCBlade's `evaluate` (measured within 1.1e-12: the same
    equations, the same smoothed polars, the same root)."""
    r = math.radians
    want = cc_rotor(ccblade, rotor, r(precone), r(tilt), shear).evaluate([U], [rpm], [pitch])[0]
    T, Q, P = aero.evaluate(rotor, U, rpm * math.pi / 30, r(pitch), r(precone), r(tilt), shear, 90.0)
    assert T == pytest.approx(want["T"][0], rel=2e-3) and Q == pytest.approx(want["Q"][0], rel=2e-3)
    assert P == pytest.approx(want["P"][0], rel=2e-3)


def ccblade_station_loads(cc, Vx, Vy, pitch):
    """CCBlade's per-station solution for given inflow components (Vx, Vy): its own residual
    (`__errorFunction`), bracketed and solved by brentq as `distributedAeroLoads` does, and its own
    `__loads`. (Its `distributedAeroLoads` documents a per-station `Uinf`, but the compiled
    windComponents of wisdem 4.2.9 takes a scalar and f2py silently keeps the array's first element.)"""
    from scipy.optimize import brentq
    cc.pitch = math.radians(pitch)
    err, loads = cc._CCBlade__errorFunction, cc._CCBlade__loads
    out = {"Np": [], "Tp": [], "W": [], "alpha": []}
    for i in range(len(cc.r)):
        args = (cc.r[i], cc.chord[i], cc.theta[i], cc.af[i], Vx[i], Vy[i])
        lo, hi = 1e-6, math.pi / 2
        if err(lo, *args) * err(hi, *args) > 0:
            lo, hi = (-math.pi / 4, -1e-6) if err(-math.pi / 4, *args) < 0 and err(-1e-6, *args) > 0 else (math.pi / 2, math.pi - 1e-6)
        res = loads(brentq(err, lo, hi, args=args), True, *args)
        for k, v in zip(("Np", "Tp", "alpha", "W"), (res[2], res[3], res[4], res[10])):
            out[k].append(v)
    return {k: np.array(v) for k, v in out.items()}


def test_motion_terms_match_ccblade(rotor, ccblade):
    """The inflow a moving, deflected blade sees, given to CCBlade through its own inputs: a deflection
    through precurve and presweep (its distributedAeroLoads), an elastic twist through the twist, and an
    out-of-plane station velocity through the inflow components of each station (its per-station
    solution); per-station Np and Tp within 0.2 % (measured within 3e-12 of the largest), and the
    pitching moment against ½ ρ W² c² cm from CCBlade's W and α and the same polar's cm."""
    s = (rotor.r - rotor.Rhub) / (rotor.Rtip - rotor.Rhub)
    shape = lambda c: (c * s ** 2, c)      # noqa: E731  (at the stations, at Rtip: CCBlade's precurveTip)
    d_twist = np.deg2rad(0.8) * s ** 2       # elastic twist towards feather, rad
    (curve, curve_tip), (sweep, sweep_tip) = shape(4.0), shape(-0.6)  # deflection downwind, against rotation
    v_oop = 1.5 * np.sin(3.0 * s)            # station velocity downwind, m/s
    U, rpm, pitch, precone, azimuth = 11.4, 12.1, 1.0, math.radians(2.5), 30.0
    afs = [ccblade.CCAirfoil(p.table[0], [], p.table[1], p.table[2], p.table[3]) for p in rotor.polars]
    cc = ccblade.CCBlade(rotor.r, rotor.chord, np.rad2deg(rotor.twist + d_twist), afs, rotor.Rhub, rotor.Rtip,
                         B=3, rho=rotor.rho, precone=math.degrees(precone), shearExp=0.0, hubHt=90.0,
                         precurve=curve, precurveTip=curve_tip, presweep=sweep, presweepTip=sweep_tip)
    omega = rpm * math.pi / 30
    Vx, Vy = aero.wind_components(rotor.r, curve, sweep, precone, 0.0, math.radians(azimuth), U, omega, 90.0, 0.0)
    cases = [("deflection and twist", cc.distributedAeroLoads(U, rpm, pitch, azimuth)[0], Vx),
             ("station velocity", None, Vx - v_oop * np.cos(curvature_cone(rotor, curve, sweep, precone)))]
    for what, want, vx in cases:
        if want is None:
            want = ccblade_station_loads(cc, vx, Vy, pitch)
        got = rotor.solve(vx, Vy, math.radians(pitch), twist=rotor.twist + d_twist)
        for k in ("Np", "Tp"):
            big = np.abs(want[k]) > 0.01 * np.abs(want[k]).max()
            assert big.sum() >= len(s) - 2, what
            assert np.all(np.abs(got[k] - want[k])[big] <= 2e-3 * np.abs(want[k])[big]), (what, k, got[k], want[k])
        cm = np.array([af.evaluate(math.radians(a), 1e6, return_cm=True)[2] for af, a in zip(afs, want["alpha"])])
        mp = 0.5 * rotor.rho * want["W"] ** 2 * rotor.chord ** 2 * cm
        assert np.allclose(got["Mp"], mp, rtol=2e-3, atol=1e-3 * np.abs(mp).max()), what


def curvature_cone(rotor, curve, sweep, precone):
    """The local cone angle CCBlade takes for each station of the deflected blade."""
    return aero.curvature(rotor.r, curve, sweep, precone)[3]


def test_lumped_point_loads_integrate_as_ccblade(rotor):
    """The point loads (`Rotor.lump`) sum to CCBlade's trapezoid over Rhub, the stations and Rtip
    (loads zero at both ends) for a straight, uncone blade: Σ F_i = ∫ Np and Σ F_i r_i = ∫ Tp r, to
    round-off."""
    Vx, Vy = aero.wind_components(rotor.r, 0 * rotor.r, 0 * rotor.r, 0.0, 0.0, 0.0, 11.4, 12.1 * math.pi / 30, 90.0, 0.0)
    loads = rotor.solve(Vx, Vy)
    T, Q = aero.thrust_torque(loads["Np"], loads["Tp"], rotor.r, 0 * rotor.r, 0 * rotor.r, 0.0, rotor.Rhub, rotor.Rtip)
    assert rotor.lump(loads["Np"]).sum() == pytest.approx(T, rel=1e-12)
    assert (rotor.lump(loads["Tp"]) * rotor.r).sum() == pytest.approx(Q, rel=1e-12)


def read_cp_table(path):
    """ROSCO's Cp_Ct_Cq table: pitch (deg), TSR, and the Cp and Ct matrices (rows TSR, columns pitch)."""
    lines = [" ".join(ln.split()) for ln in pathlib.Path(path).read_text().splitlines()]
    def after(title, rows=1):
        i = next(k for k, ln in enumerate(lines) if ln.startswith(title))
        data = [ln for ln in lines[i + 1:] if ln][:rows]
        return np.array([[float(v) for v in ln.split()] for ln in data])
    pitch = after("# Pitch angle vector")[0]
    tsr = after("# TSR vector")[0]
    return pitch, tsr, after("# Power coefficient", len(tsr)), after("# Thrust coefficient", len(tsr))


@pytest.mark.parametrize("tsr, pitch", [(7.5, 0.0), (5.0, 4.0), (9.0, 2.0)])
def test_rigid_cp_and_ct_match_roscos_table(rotor, tsr, pitch):
    """ROSCO's Cp_Ct_Cq.NREL5MW.txt, run as the ROSCO toolbox runs CCBlade for it (`rosco.toolbox.turbine`):
    11.4 m/s, precone 2.5 deg and tilt 5 deg in CCBlade's sense (the deck's PreCone and ShftTilt with
    their signs turned), shear exponent 0.2 (hard-coded there), Ω = λ U / TipRad; Cp and Ct as CCBlade
    forms them, on its rotor radius Rtip cos(precone). Within 2 % (measured: Cp −4.7e-4, +9.4e-4, −3.5e-3,
    Ct −7.6e-3, −7.3e-5, −1.6e-2 at the three points)."""
    p, t, cp, ct = read_cp_table(EXAMPLES / "Cp_Ct_Cq.NREL5MW.txt")
    i, j = int(np.argmin(np.abs(t - tsr))), int(np.argmin(np.abs(p - pitch)))
    assert t[i] == tsr and p[j] == pitch
    U, precone, tilt = 11.4, math.radians(2.5), math.radians(5.0)
    R = rotor.Rtip * math.cos(precone)
    T, Q, P = aero.evaluate(rotor, U, tsr * U / rotor.Rtip, math.radians(pitch), precone, tilt, 0.2, 90.0)
    q = 0.5 * rotor.rho * math.pi * R ** 2
    assert P / (q * U ** 3) == pytest.approx(cp[i, j], rel=2e-2)
    assert T / (q * U ** 2) == pytest.approx(ct[i, j], rel=2e-2)


# The compiled kernel (`aero.Compiled`, src/aero/) against the vectorized implementation above, which the
# tests above hold to CCBlade.

@pytest.fixture(scope="module")
def compiled(rotor, unzipdir, md):
    c = aero.Compiled(rotor, pathlib.Path(unzipdir) / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so")
    yield c
    c.close()


def inflows(rotor, count, seed):
    """`count` blades of random inflows over the whole range the residual has branches for: the
    momentum region, Buhl's high induction, the propeller brake (V_x < 0 at some stations) and dead
    stations (V_x = 0)."""
    rng = np.random.default_rng(seed)
    n = len(rotor.r)
    vx = rng.uniform(-4.0, 25.0, (count, n))
    vy = rng.uniform(0.3, 1.3, (count, n)) * (1.3 * rotor.r)
    theta = rotor.twist + rng.uniform(-0.15, 0.6, (count, n))
    vx[0, 3] = 0.0
    return vx, vy, theta


def test_compiled_bem_finds_the_vectorized_roots(rotor, compiled):
    """The same algorithm station by station: over 40 blades of random inflows, with no guess and with
    guesses off by 1e-5 to 0.3 rad (and a NaN one, which is ignored), every inflow angle within 1e-11 rad
    of the vectorized solve's (the tolerance is 2e-12 rad; measured: identical without guesses) and
    every load within 1e-9 of the largest, including the high-induction and propeller-brake stations."""
    vx, vy, theta = inflows(rotor, 40, seed=3)
    ref = rotor.solve(vx, vy, 0.0, twist=theta)
    assert np.any(ref["a"] > 0.45) and np.any((ref["phi"] < 0) & (vx != 0)) and np.any(ref["phi"] > math.pi / 2)
    rng = np.random.default_rng(4)
    for off in (None, 1e-5, 1e-3, 0.05, 0.3):
        phi0 = None if off is None else ref["phi"] + off * rng.standard_normal(vx.shape)
        if phi0 is not None:
            phi0[1, 2] = np.nan
        want = ref if phi0 is None else rotor.solve(vx, vy, 0.0, twist=theta, phi0=np.nan_to_num(phi0, nan=0.3))
        got = compiled.solve(vx, vy, 0.0, twist=theta, phi0=phi0)
        if phi0 is not None:
            # The NaN guess is dropped: that station is solved without one.
            want = {k: v.copy() for k, v in want.items()}
            lone = rotor.solve(vx[1:2, :], vy[1:2, :], 0.0, twist=theta[1:2, :])
            for k in want:
                want[k][1, 2] = lone[k][0, 2]
        assert np.all(np.abs(got["phi"] - want["phi"]) <= 1e-11), (off, np.abs(got["phi"] - want["phi"]).max())
        for k in ("Np", "Tp", "Mp", "a", "ap", "W", "cl", "cd", "cm"):
            scale = np.abs(want[k]).max()
            assert np.all(np.abs(got[k] - want[k]) <= 1e-9 * scale), (off, k, np.abs(got[k] - want[k]).max() / scale)


def test_compiled_bem_refuses_bad_input_naming_it(rotor, compiled, unzipdir, md):
    vx, vy, theta = inflows(rotor, 2, seed=5)
    vx[1, 4] = np.nan
    with pytest.raises(aero.InputError, match="blade 2 station 5: inflow Vx = NaN"):
        compiled.solve(vx, vy, 0.0, twist=theta)
    bad = aero.Rotor(rotor.r, np.where(np.arange(len(rotor.r)) == 6, -1.0, rotor.chord), rotor.twist, rotor.polars,
                     rotor.Rhub, rotor.Rtip)
    with pytest.raises(aero.InputError, match="station 7: chord = -1 m must be > 0"):
        aero.Compiled(bad, pathlib.Path(unzipdir) / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so")


def station_motion(rotor, seed):
    """Three blades' station motion as the FMU's `station[i].*` outputs give it, (3, n, 18): the coned,
    tilted blades at their azimuths, deflected, twisted and moving at random."""
    from flexblade.turbine import rot
    rng = np.random.default_rng(seed)
    n = len(rotor.r)
    out = np.zeros((3, n, 18))
    hub = rot(1, math.radians(5.0))
    for b in range(3):
        base = hub @ rot(0, 2 * math.pi * b / 3 + 0.4)
        for i in range(n):
            tilt = rng.normal(0.0, 0.05, 3)  # the deformed frame's small rotation
            k = np.array([[0, -tilt[2], tilt[1]], [tilt[2], 0, -tilt[0]], [-tilt[1], tilt[0], 0]])
            R = base @ rot(1, math.radians(-2.5)) @ (np.eye(3) + k + 0.5 * k @ k)
            R, _ = np.linalg.qr(R)
            R *= np.sign(np.diag(R))  # the QR's columns along the original ones
            x = base @ np.array([rng.normal(0, 1.0), rng.normal(0, 0.3), rotor.r[i]]) + [0.0, 0.0, 90.0]
            out[b, i, 0:3] = x
            out[b, i, 3:6] = rng.normal(0.0, 2.0, 3) + np.cross([1.27, 0.0, 0.0], x - [0.0, 0.0, 90.0])
            out[b, i, 6:15] = R.T.ravel()
            out[b, i, 15:18] = rng.normal(0.0, 0.5, 3)
    return out


def cross(a, b):
    """a × b over the last axis."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def numpy_station_loads(rotor, motion, u_hub, shear, axis, omega, rigid_motion, ac_transfer, phi0=None):
    """The turbine master's aerodynamics as numpy wrote it before it was compiled (the independent
    transcription the compiled one is checked against): (F_blade, M_blade, F_fixed, M_fixed, Vx, Vy,
    elastic twist)."""
    x, v = motion[..., 0:3], motion[..., 3:6]
    R = motion[..., 6:15].reshape(3, -1, 3, 3).transpose(0, 1, 3, 2)
    hub = np.array([0.0, 0.0, 90.0])
    if rigid_motion:
        v = cross(omega * axis, x - hub)
    a, c = R[..., :, 2], R[..., :, 1]
    xb = axis - np.sum(axis * a, axis=-1, keepdims=True) * a
    xb /= np.linalg.norm(xb, axis=-1, keepdims=True)
    yb = cross(a, xb)
    W = -v
    W[..., 0] += u_hub * (np.maximum(x[..., 2], 1e-3) / 90.0) ** shear
    Vx, Vy = np.sum(W * xb, axis=-1), np.sum(W * yb, axis=-1)
    theta = np.arctan2(np.sum(c * xb, axis=-1), np.sum(c * yb, axis=-1))
    loads = rotor.solve(Vx, Vy, 0.0, twist=rotor.twist + theta, phi0=phi0)
    Np, Tp, Mp = (rotor.lump(loads[k]) for k in ("Np", "Tp", "Mp"))
    F = Np[..., None] * xb - Tp[..., None] * yb
    d = rotor.ac_offset[:, :1] * R[..., :, 0] + rotor.ac_offset[:, 1:] * R[..., :, 1]
    M = Mp[..., None] * a + (cross(d, F) if ac_transfer else 0.0)
    Fb, Mb = np.einsum("bsji,bsj->bsi", R, F), np.einsum("bsji,bsj->bsi", R, M)
    return Fb, Mb, F, M, Vx, Vy, theta


def test_compiled_station_loads_equal_the_numpy_transcription(rotor, compiled):
    """Station loads from station motion (the turbine's aerodynamics, src/aero/stations.rs) against the
    numpy transcription of the same formulas, on three deflected, twisted, moving blades with shear,
    for both inflow options and with the aerodynamic centre's arm on and off: the loads within 1e-9 of
    the largest and the inflow within 1e-12; and `power` (Σ F·v + M·ω, thrust, torque) against the
    same sums in numpy, within 1e-12 relative."""
    motion = station_motion(rotor, seed=6)
    axis = np.array([math.cos(math.radians(5.0)), 0.0, -math.sin(math.radians(5.0))])
    for rigid, arm in ((False, True), (True, True), (False, False)):
        compiled.motion_buffer(3)[:] = motion
        lb, lf, inflow, _ = compiled.station_loads(11.4, 0.2, 90.0, axis, 1.27, rigid_motion=rigid, ac_transfer=arm)
        want = numpy_station_loads(rotor, motion, 11.4, 0.2, axis, 1.27, rigid, arm)
        for got, ref, what in ((lb[:, 0], want[0], "F_blade"), (lb[:, 1], want[1], "M_blade"), (lf[:, 0], want[2], "F"),
                               (lf[:, 1], want[3], "M")):
            assert np.abs(got - ref).max() <= 1e-9 * np.abs(ref).max(), (rigid, arm, what)
        for k in range(3):
            assert np.abs(inflow[k] - want[4 + k]).max() <= 1e-12 * max(1.0, np.abs(want[4 + k]).max()), (rigid, arm, k)
        R = motion[..., 6:15].reshape(3, -1, 3, 3).transpose(0, 1, 3, 2)
        F, M = np.einsum("bsij,bsj->bsi", R, lb[:, 0]), np.einsum("bsij,bsj->bsi", R, lb[:, 1])
        x, v, w = motion[..., 0:3], motion[..., 3:6], motion[..., 15:18]
        ref = (np.sum(F * v) + np.sum(M * w), np.sum(F @ axis), np.sum(np.cross(x - [0.0, 0.0, 90.0], F) @ axis))
        got = compiled.power(lb, axis, 90.0)
        assert np.allclose(got, ref, rtol=1e-12, atol=0.0), (got, ref)
