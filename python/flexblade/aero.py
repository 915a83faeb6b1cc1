"""Blade-element momentum aerodynamics for the turbine master (`flexblade.aero`): the equations of
CCBlade (Ning, "A simple solution method for the blade element momentum equations with guaranteed
convergence", Wind Energy 17, 2014; NREL's implementation in `wisdem.ccblade`), vectorized over every
station of every blade, and the readers of the AeroDyn files they take their data from.

What is CCBlade's and what is not:
- One residual in the inflow angle φ per station (CCBlade's `inductionFactors`): Prandtl tip and hub
  losses, Buhl's high-induction correction, wake rotation, drag in the induction; bracketed as
  CCBlade brackets it and solved by a safeguarded regula falsi (Illinois) to CCBlade's tolerance,
  |Δφ| ≤ 2e-12 rad, instead of Brent's method: the same root.
- The polars as CCBlade smooths them (`CCAirfoil`: a bicubic smoothing spline in α with s = 0.01 for
  cl, 0.001 for cd, 0.0001 for cm, one Reynolds number), built here with the same scipy call.
- The inflow of CCBlade's `windComponents` (precone, precurve, presweep, tilt, power-law shear) and its
  trapezoidal thrust and torque (`thrustTorque`, the loads zero at Rhub and Rtip), for checking against
  CCBlade; the turbine master forms the inflow from the stations' own motion instead.
- The pitching moment per unit length ½ ρ W² c² cm, which CCBlade does not report.
Quasi-steady: no dynamic inflow, no unsteady airfoil aerodynamics.
"""

import math
import pathlib

import numpy as np


class InputError(ValueError):
    """A malformed input file: the message names the file and the line."""


def _lines(path):
    path = pathlib.Path(path)
    try:
        return path, path.read_text().splitlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from e


def _numbers(path, lines, i, count, what):
    """The first `count` numbers of line i (0-based), or InputError naming file, line and what."""
    if i >= len(lines):
        raise InputError(f"{path}:{len(lines)}: end of file: expected {what}")
    fields = lines[i].split()
    try:
        values = [float(f) for f in fields[:count]]
    except ValueError:
        values = []
    if len(values) < count:
        raise InputError(f"{path}:{i + 1}: expected {what} ({count} numbers), found '{lines[i].strip()}'")
    return values


def _keyword(path, lines, key):
    """Line index and value (the first field) of the line whose second field is `key`."""
    for i, line in enumerate(lines):
        fields = line.split()
        if len(fields) >= 2 and fields[1] == key:
            return i, fields[0]
    raise InputError(f"{path}: no line with {key}")


def _count(path, lines, key):
    i, v = _keyword(path, lines, key)
    try:
        n = int(v)
    except ValueError:
        raise InputError(f"{path}:{i + 1}: {key} = '{v}' is not an integer") from None
    if n < 1:
        raise InputError(f"{path}:{i + 1}: {key} = {n} must be at least 1")
    return i, n


def read_aerodyn_blade(path):
    """An AeroDyn v15 blade file: exactly NumBlNds rows after the two header lines (anything after them,
    such as the extra row and comment of the NREL 5-MW file, is not read). Returns a dict of arrays:
    span (m from the root along the blade), crv_ac and swp_ac (m, the aerodynamic centre's offsets),
    crv_ang (rad), twist (rad), chord (m), af_id (1-based airfoil index)."""
    path, lines = _lines(path)
    i, n = _count(path, lines, "NumBlNds")
    rows = [_numbers(path, lines, i + 3 + k, 7, f"blade node {k + 1} of NumBlNds = {n} (BlSpn BlCrvAC BlSwpAC "
                                                   "BlCrvAng BlTwist BlChord BlAFID)") for k in range(n)]
    a = np.array(rows)
    span = a[:, 0]
    if np.any(np.diff(span) <= 0):
        k = int(np.argmax(np.diff(span) <= 0)) + 1
        raise InputError(f"{path}:{i + 4 + k}: BlSpn = {span[k]} does not increase")
    if np.any(a[:, 5] <= 0):
        k = int(np.argmax(a[:, 5] <= 0))
        raise InputError(f"{path}:{i + 4 + k}: BlChord = {a[k, 5]} must be > 0")
    ids = a[:, 6]
    if np.any(ids != np.round(ids)) or np.any(ids < 1):
        k = int(np.argmax((ids != np.round(ids)) | (ids < 1)))
        raise InputError(f"{path}:{i + 4 + k}: BlAFID = {ids[k]} is not an airfoil number (1, 2, ...)")
    return {"span": span, "crv_ac": a[:, 1], "swp_ac": a[:, 2], "crv_ang": np.deg2rad(a[:, 3]),
            "twist": np.deg2rad(a[:, 4]), "chord": a[:, 5], "af_id": ids.astype(int)}


def read_airfoil_names(path):
    """The airfoil files of an AeroDyn v15 main file (AFNames, NumAFfiles of them), as paths resolved
    against the main file's folder."""
    path, lines = _lines(path)
    i, n = _count(path, lines, "NumAFfiles")
    names = []
    for k in range(n):
        j = i + 1 + k
        if j >= len(lines) or not lines[j].strip().startswith('"'):
            raise InputError(f"{path}:{j + 1}: expected airfoil file {k + 1} of NumAFfiles = {n} (a quoted name)")
        names.append(path.parent / lines[j].strip().split('"')[1])
    return names


class Polar:
    """One airfoil's cl, cd, cm against α, smoothed as CCBlade's CCAirfoil does (one Reynolds number)."""

    def __init__(self, alpha_deg, cl, cd, cm, name=""):
        from scipy.interpolate import RectBivariateSpline
        self.name = name
        alpha = np.deg2rad(np.asarray(alpha_deg, dtype=float))
        re = [1e1, 1e15]
        k = min(len(alpha) - 1, 3)
        self._cl = RectBivariateSpline(alpha, re, np.c_[cl, cl], kx=k, ky=1, s=0.01)
        self._cd = RectBivariateSpline(alpha, re, np.c_[cd, cd], kx=k, ky=1, s=0.001)
        self._cm = RectBivariateSpline(alpha, re, np.c_[cm, cm], kx=k, ky=1, s=0.0001)
        self.table = (np.asarray(alpha_deg, dtype=float), np.asarray(cl), np.asarray(cd), np.asarray(cm))

    def evaluate(self, alpha):
        """(cl, cd, cm) at α (rad, any shape)."""
        a = np.asarray(alpha, dtype=float)
        re = np.full(a.shape, 1e6)
        return self._cl.ev(a, re), self._cd.ev(a, re), self._cm.ev(a, re)


def read_polar(path):
    """An AeroDyn v15 (AirfoilInfo) airfoil file with one table: NumAlf rows of α (deg), cl, cd, cm."""
    path, lines = _lines(path)
    i, tabs = _count(path, lines, "NumTabs")
    if tabs != 1:
        raise InputError(f"{path}:{i + 1}: NumTabs = {tabs}; only one table (one Reynolds number) is read")
    i, n = _count(path, lines, "NumAlf")
    j = i + 1
    rows = []
    while len(rows) < n:
        if j >= len(lines):
            raise InputError(f"{path}:{len(lines)}: end of file after {len(rows)} of NumAlf = {n} rows")
        if not lines[j].strip().startswith("!"):
            rows.append(_numbers(path, lines, j, 4, f"polar row {len(rows) + 1} of NumAlf = {n} (alpha cl cd cm)"))
        j += 1
    a = np.array(rows)
    if np.any(np.diff(a[:, 0]) <= 0):
        raise InputError(f"{path}: the angles of attack do not increase")
    return Polar(a[:, 0], a[:, 1], a[:, 2], a[:, 3], name=path.stem)


# The polar table's step, rad (0.01°).
TABLE_STEP = math.radians(0.01)
# The inflow angle's tolerance, rad: CCBlade's (scipy's brentq default xtol, 2e-12).
XTOL = 2e-12


class Rotor:
    """The aerodynamic description of a rotor: stations at radii r (m from the rotation axis along the
    undeformed coned blade, CCBlade's r), their chord, twist (rad, positive towards feather, so that it
    lowers the angle of attack), airfoil polars, Rhub, Rtip, B blades, air density."""

    def __init__(self, r, chord, twist, polars, Rhub, Rtip, B=3, rho=1.225, ac_offset=None):
        # The aerodynamic centre's offset from the pitch axis at zero pitch (AeroDyn's BlCrvAC, positive
        # downwind, and BlSwpAC, positive against the rotation), m, per station; zero if not given.
        self.ac_offset = np.zeros((len(r), 2)) if ac_offset is None else np.asarray(ac_offset, dtype=float)
        self.r = np.asarray(r, dtype=float)
        self.chord = np.asarray(chord, dtype=float)
        self.twist = np.asarray(twist, dtype=float)
        self.polars = list(polars)
        self.Rhub, self.Rtip, self.B, self.rho = float(Rhub), float(Rtip), int(B), float(rho)
        # The splines tabulated every TABLE_STEP from −π to π, one row per station, for a lookup of every
        # station at once (8 spline evaluations per residual were 60 % of a turbine step).
        unique = {id(p): p for p in self.polars}
        grid = np.arange(-math.pi, math.pi + TABLE_STEP / 2, TABLE_STEP)
        tables = {k: np.stack(p.evaluate(grid)) for k, p in unique.items()}
        table = np.stack([tables[id(p)] for p in self.polars], axis=1)  # (3, n, grid)
        # Row g of station i at i·grid + g, its (cl, cd, cm) contiguous: one gather a lookup.
        self._grid_len = table.shape[-1]
        self._rows = np.ascontiguousarray(table.transpose(1, 2, 0)).reshape(-1, 3)
        self._row0 = np.arange(len(self.r)) * self._grid_len
        self._grid0 = grid[0]
        self._losses = loss_constants(self.r, self.chord, self.Rhub, self.Rtip, self.B)

    @classmethod
    def nrel5mw(cls, examples, hub_radius=1.5, tip_radius=63.0, rho=1.225):
        """The NREL 5-MW rotor from an OpenFAST NREL-5MW case folder (ROSCO's `Examples/Test_Cases/
        NREL-5MW`): the AeroDyn blade's nodes at r = hub_radius + span, Rhub = hub_radius and Rtip =
        ElastoDyn's TipRad (63 m; the last AeroDyn node lies at 62.9999 m), the node on Rhub moved inward as
        CCBlade moves it (to 1 % of the span), so that both codes see the same stations, as ROSCO's
        toolbox sets CCBlade up for this rotor."""
        examples = pathlib.Path(examples)
        blade = read_aerodyn_blade(examples / "NRELOffshrBsline5MW_AeroDyn_blade.dat")
        names = read_airfoil_names(examples / "NRELOffshrBsline5MW_Onshore_AeroDyn15.dat")
        polars = [read_polar(p) for p in names]
        if blade["af_id"].max() > len(polars):
            raise InputError(f"{examples}: BlAFID {blade['af_id'].max()} but {len(polars)} airfoil files")
        r = hub_radius + blade["span"]
        return cls(ccblade_radii(r, hub_radius, tip_radius), blade["chord"], blade["twist"],
                   [polars[k - 1] for k in blade["af_id"]], hub_radius, tip_radius, B=3, rho=rho,
                   ac_offset=np.column_stack([blade["crv_ac"], blade["swp_ac"]]))

    def coefficients(self, alpha):
        """(cl, cd, cm) of every station (last axis) at α (rad, shape (..., n), wrapped into [−π, π)):
        the polars' smoothing splines tabulated every TABLE_STEP, linear in between (within 2e-6 of the
        splines, `tests/test_aero.py`)."""
        alpha = (np.asarray(alpha, dtype=float) + math.pi) % (2 * math.pi) - math.pi
        u = (alpha - self._grid0) / TABLE_STEP
        # u ≥ 0 but for round-off, so truncation is the floor; the bounds catch the round-off.
        k = np.minimum(np.maximum(u.astype(np.intp), 0), self._grid_len - 2)
        f = (u - k)[..., None]
        at = k + self._row0
        lo = self._rows[at]
        v = lo + f * (self._rows[at + 1] - lo)
        return v[..., 0], v[..., 1], v[..., 2]

    def residual(self, phi, Vx, Vy, theta):
        """CCBlade's inductionFactors (all options on) at inflow angle φ: (fzero, a, ap, cl, cd, cm)."""
        cl, cd, cm = self.coefficients(phi - theta)
        return induction(phi, self.r, self.chord, self.Rhub, self.Rtip, cl, cd, self.B, Vx, Vy, self._losses) + (cl, cd, cm)

    def solve(self, Vx, Vy, pitch=0.0, twist=None, phi0=None):
        """Loads per unit length at every station for inflow (Vx, Vy) (m/s, CCBlade's blade-aligned
        components: Vx normal to the rotor plane, Vy in it, against the rotation; shape (..., n)) and
        blade pitch (rad, towards feather; scalar or broadcastable). `twist` replaces the stations'
        twist (the elastic twist added, say). `phi0`, inflow angles of a nearby solution (the last
        step's, or extrapolated from the last two), narrows the bracket to ±1e-4, ±2e-3 or ±0.02 rad around them where the residual changes sign there
        (the same root, found in fewer iterations). Returns a dict of arrays: Np, Tp (N/m, normal to
        and in the plane, CCBlade's), Mp (N m/m, the pitching moment ½ ρ W² c² cm, positive nose up),
        phi, alpha, a, ap, W, cl, cd, cm."""
        Vx, Vy = np.broadcast_arrays(np.asarray(Vx, dtype=float), np.asarray(Vy, dtype=float))
        theta = (self.twist if twist is None else np.asarray(twist, dtype=float)) + pitch
        theta = np.broadcast_to(theta, Vx.shape)
        phi, (_, a, ap, cl, cd, cm) = self._inflow_angle(Vx, Vy, theta, phi0)
        # CCBlade's relativeWind.
        W = np.where(np.abs(a) > 10, Vy * (1 + ap) / np.cos(phi),
                     np.where(np.abs(ap) > 10, Vx * (1 - a) / np.sin(phi), np.hypot(Vx * (1 - a), Vy * (1 + ap))))
        cn = cl * np.cos(phi) + cd * np.sin(phi)
        ct = cl * np.sin(phi) - cd * np.cos(phi)
        q = 0.5 * self.rho * W ** 2
        live = (Vx != 0) & (Vy != 0)
        out = {"Np": cn * q * self.chord, "Tp": ct * q * self.chord, "Mp": cm * q * self.chord ** 2, "phi": phi,
               "alpha": phi - theta, "a": a, "ap": ap, "W": W, "cl": cl, "cd": cd, "cm": cm}
        if live.all():
            return out
        return {k: np.where(live, v, 0.0) for k, v in out.items()}

    def _inflow_angle(self, Vx, Vy, theta, phi0=None):
        """The root of the residual in φ, bracketed as CCBlade brackets it: (ε, π/2); when the residual
        has one sign there, (−π/4, −ε) if it changes sign there, else (π/2, π − ε). Returns the root
        and the residual's tuple (`residual`) there, from the iteration's last evaluation."""
        eps = 1e-6
        f = lambda p: self.residual(p, Vx, Vy, theta)[0]  # noqa: E731

        def at(*points):
            """The residual at several angles of every station, in one evaluation (a residual on 57
            stations costs its numpy calls, not its arithmetic: four angles cost 1.3 times one)."""
            return f(np.stack(np.broadcast_arrays(*points, Vx)[:-1]))

        lo, hi = np.full(Vx.shape, eps), np.full(Vx.shape, math.pi / 2)
        if phi0 is None:
            flo, fhi = at(lo, hi)
        else:
            # Inside CCBlade's first bracket only, so that the root is the one it would find: ±1e-4 rad
            # around the guess (a turbine step's extrapolated angles are within 5e-5 rad), then ±2e-3
            # and ±0.02 rad where that holds no sign change. (With ±0.02 alone the tip station, whose
            # root lies near 0.01 rad and whose tip loss makes the residual steep towards φ = 0, took 20
            # regula-falsi steps where the others took 6.)
            # The guess itself is evaluated with them: with both ends of a bracket it gives the first
            # iterate by inverse quadratic interpolation (two regula-falsi steps fewer).
            # (np.minimum and np.maximum rather than np.clip, whose Python wrapper costs more than
            # the arithmetic on 57 stations.)
            inside = lambda p: np.minimum(np.maximum(p, eps), math.pi / 2)  # noqa: E731
            p0 = inside(np.broadcast_to(phi0, Vx.shape))
            for k, w in enumerate((1e-4, 2e-3, 0.02)):
                near_lo, near_hi = inside(p0 - w), inside(p0 + w)
                if k == 0:
                    flo, fhi, fl, fh, f0 = at(lo, hi, near_lo, near_hi, p0)
                    todo = flo * fhi <= 0
                elif np.any(todo):
                    fl, fh = at(near_lo, near_hi)
                else:
                    break
                tight = todo & (fl * fh <= 0) & (near_lo < near_hi)
                lo, hi = np.where(tight, near_lo, lo), np.where(tight, near_hi, hi)
                flo, fhi = np.where(tight, fl, flo), np.where(tight, fh, fhi)
                todo &= ~tight

        same = flo * fhi > 0
        if np.any(same):
            fm, fe = at(-math.pi / 4, -eps)
            brake = same & (fm < 0) & (fe > 0)
            lo = np.where(brake, -math.pi / 4, np.where(same, math.pi / 2, lo))
            hi = np.where(brake, -eps, np.where(same, math.pi - eps, hi))
            flo, fhi = at(lo, hi)
        # Illinois regula falsi, bisecting where it leaves the bracket; the bracket always holds the root.
        # A station is done when its bracket, its step or the secant's estimate of its distance to the
        # root is below XTOL, its residual is zero, or the secant lands on an end of the bracket (no
        # progress left at double precision).
        side = np.zeros(Vx.shape)
        x = 0.5 * (lo + hi)
        prev = np.full(Vx.shape, np.inf)
        done = np.zeros(Vx.shape, dtype=bool)
        first = None
        if phi0 is not None:
            # Inverse quadratic interpolation through the bracket's ends and the guess, where that lies
            # inside the bracket (all three are the residual's own values).
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                quad = (lo * f0 * fhi / ((flo - f0) * (flo - fhi)) + p0 * flo * fhi / ((f0 - flo) * (f0 - fhi))
                        + hi * flo * f0 / ((fhi - flo) * (fhi - f0)))
            first = np.where((lo < p0) & (p0 < hi), quad, np.nan)
        # Every bracket has lo < hi, and x stays within it.
        with np.errstate(divide="ignore", invalid="ignore"):
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                sec = np.where(fhi != flo, hi - fhi * (hi - lo) / (fhi - flo), mid)
                if first is not None:
                    # The first iterate from the three points where they give one inside the bracket.
                    sec = np.where((first > lo) & (first < hi), first, sec)
                    first = None
                stuck = (sec == lo) | (sec == hi)
                out = ~((sec >= lo) & (sec <= hi))  # outside, infinite or NaN
                x = np.where(done, x, np.where(out, mid, sec))
                done |= stuck & ~out
                at_x = self.residual(x, Vx, Vy, theta)
                fx = at_x[0]
                going = ~done
                left = (np.sign(fx) == np.sign(flo)) & going
                right = going & ~left
                # The end kept twice in a row has its value halved (Illinois).
                lo, flo, fhi = np.where(left, x, lo), np.where(left, fx, flo), np.where(left & (side == 1), 0.5 * fhi, fhi)
                hi, fhi, flo = np.where(right, x, hi), np.where(right, fx, fhi), np.where(right & (side == -1), 0.5 * flo, flo)
                side = np.where(left, 1, np.where(right, -1, side))
                # x is now an end of the bracket, with its own residual: the secant through the bracket
                # estimates its distance to the root (an overestimate where an end's value was halved).
                width = hi - lo
                near_root = np.abs(fx) * width <= XTOL * np.abs(fhi - flo)
                done |= (width <= XTOL) | (np.abs(x - prev) <= XTOL) | (fx == 0) | near_root
                if np.all(done):
                    break
                prev = x
        return x, at_x

    def lump(self, per_length):
        """Point loads at the stations from loads per unit length (last axis): the trapezoid rule over
        Rhub, the stations and Rtip with the loads zero at Rhub and Rtip (CCBlade's integration of
        thrust and torque), so that Σ point loads = CCBlade's integral for a straight blade. Station i
        takes (r_{i+1} − r_{i−1}) / 2 of it, with r_0 = Rhub and r_{n+1} = Rtip."""
        full = np.concatenate(([self.Rhub], self.r, [self.Rtip]))
        return np.asarray(per_length) * 0.5 * (full[2:] - full[:-2])


def ccblade_radii(r, Rhub, Rtip):
    """The radii CCBlade computes at: a first node on Rhub moved to 1 % of the span (or the mean of the
    first two fractions, if smaller), a last node on Rtip to 99 % (or the mean of the last two, if larger)."""
    r = np.array(r, dtype=float)
    nd = (r - r[0]) / (r[-1] - r[0])
    out = r.copy()
    if Rhub == r[0]:
        out[0] = np.interp(min(0.01, nd[:2].mean()), nd, r)
    if Rtip == r[-1]:
        out[-1] = np.interp(max(0.99, nd[-2:].mean()), nd, r)
    return out


def loss_constants(r, chord, Rhub, Rtip, B):
    """What `induction` needs of the stations alone: the exponents' numerators of Prandtl's tip and hub
    losses, −(B/2)(Rtip − r)/r and −(B/2)(r − Rhub)/Rhub, and the local solidity over four, σ'/4."""
    return -(B / 2.0) * (Rtip - r) / r, -(B / 2.0) * (r - Rhub) / Rhub, B / 2.0 / math.pi * chord / r / 4.0


def induction(phi, r, chord, Rhub, Rtip, cl, cd, B, Vx, Vy, losses=None):
    """CCBlade's `inductionFactors` with drag, hub and tip losses and wake rotation, vectorized:
    (fzero, a, ap). `losses`: `loss_constants` of the stations, when the caller keeps them."""
    tip, hub, sigma4 = loss_constants(r, chord, Rhub, Rtip, B) if losses is None else losses
    sphi, cphi = np.sin(phi), np.cos(phi)
    cn = cl * cphi + cd * sphi
    ct = cl * sphi - cd * cphi
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv = 1.0 / np.abs(sphi)
        F = np.arccos(np.exp(tip * inv)) * np.arccos(np.exp(hub * inv)) * (4.0 / math.pi ** 2)
        base = sigma4 / F / sphi
        k = base * cn / sphi
        kp = base * ct / cphi
        # Momentum region first; Buhl's correction (k > 2/3) and the propeller brake region (φ ≤ 0) only
        # where some station needs them (each a few percent of the turbine's stations and steps).
        a = k / (1 + k)
        positive = phi > 0
        high = positive & (k > 2.0 / 3.0)
        if high.any():
            g1 = 2.0 * F * k - (10.0 / 9 - F)
            g2 = 2.0 * F * k - (4.0 / 3 - F) * F
            g3 = 2.0 * F * k - (25.0 / 9 - 2 * F)
            buhl = np.where(np.abs(g3) < 1e-6, 1.0 - 1.0 / 2.0 / np.sqrt(g2), (g1 - np.sqrt(g2)) / g3)
            a = np.where(high, buhl, a)
        brake = not positive.all()
        if brake:
            a = np.where(positive, a, np.where(k > 1, k / (k - 1), 0.0))
        ap = kp / (1 - kp)
        swirl = cphi * (Vx / Vy) * (1 - kp)  # cos φ / λ_r (1 − k'), λ_r = Vy / Vx
        fzero = sphi / (1 - a) - swirl
        if brake:
            fzero = np.where(positive, fzero, sphi * (1 - k) - swirl)
    return fzero, a, ap


def curvature(r, precurve, presweep, precone):
    """CCBlade's defineCurvature: azimuthal coordinates (x_az, y_az, z_az), the local cone angle and the
    path length s along the blade."""
    x_az = -r * math.sin(precone) + precurve * math.cos(precone)
    z_az = r * math.cos(precone) + precurve * math.sin(precone)
    y_az = presweep
    seg = np.arctan2(-np.diff(x_az), np.diff(z_az))
    cone = np.concatenate(([seg[0]], 0.5 * (seg[:-1] + seg[1:]), [seg[-1]]))
    s = np.concatenate(([0.0], np.cumsum(np.sqrt(np.diff(precurve) ** 2 + np.diff(presweep) ** 2 + np.diff(r) ** 2))))
    return x_az, y_az, z_az, cone, s


def wind_components(r, precurve, presweep, precone, tilt, azimuth, Uinf, omega, hub_height, shear):
    """CCBlade's windComponents without yaw (angles in rad, Ω in rad/s; Uinf scalar or per station):
    (Vx, Vy)."""
    sa, ca, st, ct = math.sin(azimuth), math.cos(azimuth), math.sin(tilt), math.cos(tilt)
    x_az, y_az, z_az, cone, _ = curvature(r, precurve, presweep, precone)
    sc, cc = np.sin(cone), np.cos(cone)
    height = (y_az * sa + z_az * ca) * ct - x_az * st
    V = Uinf * (1 + height / hub_height) ** shear
    Vx = V * ((st * ca) * sc + ct * cc) - omega * y_az * sc
    Vy = V * (st * sa) + omega * z_az
    return Vx, Vy


def thrust_torque(Np, Tp, r, precurve, presweep, precone, Rhub, Rtip, precurve_tip=0.0, presweep_tip=0.0):
    """CCBlade's thrustTorque: one blade's thrust and torque (trapezoid over Rhub, the stations and Rtip,
    the loads zero at both ends)."""
    rf = np.concatenate(([Rhub], r, [Rtip]))
    cf = np.concatenate(([0.0], precurve, [precurve_tip]))
    sf = np.concatenate(([0.0], presweep, [presweep_tip]))
    Nf = np.concatenate(([0.0], Np, [0.0]))
    Tf = np.concatenate(([0.0], Tp, [0.0]))
    _, _, z_az, cone, s = curvature(rf, cf, sf, precone)
    ds = np.diff(s)
    thrust, torque = Nf * np.cos(cone), Tf * z_az
    return float(np.sum(0.5 * (thrust[:-1] + thrust[1:]) * ds)), float(np.sum(0.5 * (torque[:-1] + torque[1:]) * ds))


def evaluate(rotor, Uinf, omega, pitch, precone=0.0, tilt=0.0, shear=0.0, hub_height=90.0, sectors=8):
    """Rotor thrust (N), torque (N m) and power (W) as CCBlade's `evaluate` forms them: every blade's
    loads averaged over `sectors` azimuths (one without tilt and shear). Angles in rad, Ω in rad/s."""
    n = len(rotor.r)
    zero = np.zeros(n)
    nsec = 1 if tilt == 0.0 and shear == 0.0 else max(4, sectors)
    azimuths = np.linspace(0.0, 2 * math.pi, nsec + 1)[:-1]
    V = np.array([wind_components(rotor.r, zero, zero, precone, tilt, az, Uinf, omega, hub_height, shear) for az in azimuths])
    loads = rotor.solve(V[:, 0], V[:, 1], pitch)
    T = Q = 0.0
    for k in range(nsec):
        t, q = thrust_torque(loads["Np"][k], loads["Tp"][k], rotor.r, zero, zero, precone, rotor.Rhub, rotor.Rtip)
        T += rotor.B * t / nsec
        Q += rotor.B * q / nsec
    return T, Q, Q * omega


# The rows of the compiled kernel's output (src/aero/abi.rs, `FIELDS`), in order.
COMPILED_FIELDS = ("phi", "alpha", "a", "ap", "W", "cl", "cd", "cm", "Np", "Tp", "Mp")


class Compiled:
    """CCBlade's equations compiled, in the FMU's shared library (`flexblade_bem_*`, src/aero/), called
    through ctypes with their arrays allocated once per shape:
    - `solve`: `Rotor.solve` for given inflows, the same algorithm station by station (the same roots,
      loads within round-off: `tests/test_aero.py`);
    - `station_loads`: the turbine master's aerodynamics from the FMU's station outputs (inflow from the
      stations' motion, BEM, lumped point loads in the stations' blade frames), and `power`, what those
      loads do at the stations' motion.
    A turbine step's three blades take about 20 µs here; the vectorized numpy solve took 500-600 µs,
    the cost of its numpy calls rather than of its arithmetic. `library`: the path of the FMU's shared
    library (`binaries/linux64/<modelIdentifier>.so` of an extracted FMU)."""

    def __init__(self, rotor, library):
        import ctypes
        self._c = ctypes
        self.rotor = rotor
        lib = ctypes.CDLL(str(library))
        dp, sz, d = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double
        lib.flexblade_bem_rotor_new.restype = dp
        lib.flexblade_bem_rotor_new.argtypes = [sz, dp, dp, dp, dp, d, d, d, d, sz, d, d, dp, dp, sz]
        lib.flexblade_bem_solve.restype = ctypes.c_int32
        lib.flexblade_bem_solve.argtypes = [dp, sz, dp, dp, dp, dp, dp, dp, dp, sz]
        lib.flexblade_bem_station_loads.restype = ctypes.c_int32
        lib.flexblade_bem_station_loads.argtypes = [dp, sz, dp, dp, dp, dp, dp, dp, dp, dp, dp, sz]
        lib.flexblade_bem_power.restype = ctypes.c_int32
        lib.flexblade_bem_power.argtypes = [sz, sz, dp, dp, dp, d, dp, dp, sz]
        lib.flexblade_bem_rotor_free.restype = None
        lib.flexblade_bem_rotor_free.argtypes = [dp]
        self._lib = lib
        self._err = ctypes.create_string_buffer(512)
        self._calls = ctypes.c_size_t(0)
        n = len(rotor.r)
        r, chord, twist = (np.ascontiguousarray(rotor.r), np.ascontiguousarray(rotor.chord),
                           np.ascontiguousarray(rotor.twist))
        ac = np.ascontiguousarray(rotor.ac_offset, dtype=float).reshape(n, 2)
        table = np.ascontiguousarray(rotor._rows)
        self._handle = lib.flexblade_bem_rotor_new(n, r.ctypes.data, chord.ctypes.data, twist.ctypes.data, ac.ctypes.data,
                                                   rotor.Rhub, rotor.Rtip, float(rotor.B), rotor.rho, rotor._grid_len,
                                                   rotor._grid0, TABLE_STEP, table.ctypes.data, self._err, len(self._err))
        if not self._handle:
            raise InputError(self._err.value.decode())
        self._shape = self._blades = None
        self.calls = 0
        self._power = np.zeros(3)

    def _check(self, status):
        if status != 0:
            raise InputError(self._err.value.decode())

    def _buffers(self, shape):
        """Input and output arrays for inflows of `shape`, kept while the shape stays."""
        if self._shape != shape:
            n = int(np.prod(shape))
            self._in = np.zeros((4, n))
            self._out = np.zeros((len(COMPILED_FIELDS), n))
            self._ptr = [self._in[k].ctypes.data for k in range(4)] + [self._out.ctypes.data]
            self._views = {k: self._out[i].reshape(shape) for i, k in enumerate(COMPILED_FIELDS)}
            self._shape = shape
        return self._in, self._ptr

    def solve(self, Vx, Vy, pitch=0.0, twist=None, phi0=None):
        """As `Rotor.solve` (same arguments, same dict); the arrays returned are overwritten by the next
        call (copy them to keep them). Raises InputError on a non-finite inflow, naming the station."""
        Vx, Vy = np.broadcast_arrays(np.asarray(Vx, dtype=float), np.asarray(Vy, dtype=float))
        if Vx.shape[-1:] != (len(self.rotor.r),):
            raise ValueError(f"inflow of shape {Vx.shape}: the last axis must be the {len(self.rotor.r)} stations")
        buf, ptr = self._buffers(Vx.shape)
        buf[0], buf[1] = Vx.ravel(), Vy.ravel()
        buf[2] = np.broadcast_to((self.rotor.twist if twist is None else twist) + pitch, Vx.shape).ravel()
        guess = None
        if phi0 is not None:
            buf[3] = np.broadcast_to(phi0, Vx.shape).ravel()
            guess = ptr[3]
        self._check(self._lib.flexblade_bem_solve(self._handle, buf.shape[1], ptr[0], ptr[1], ptr[2], guess, ptr[4],
                                                  self._c.byref(self._calls), self._err, len(self._err)))
        self.calls = self._calls.value
        return self._views

    def motion_buffer(self, blades):
        """The array (blades, n, 18) that `station_loads` and `power` read the stations' motion from
        (the FMU's `station[i].*` outputs in their order: x, v, dcm, ω); fill it in place."""
        if self._blades != blades:
            n = len(self.rotor.r)
            self._motion = np.zeros((blades, n, 18))
            self._guess = np.zeros((blades, n))
            self._air = np.zeros(9)
            self._loads = np.zeros((2, blades, 2, n, 3))
            self._inflow = np.zeros((3, blades, n))
            self._bem = np.zeros((len(COMPILED_FIELDS), blades, n))
            self._axis = np.zeros(3)
            self._sptr = [a.ctypes.data for a in (self._motion, self._air, self._guess, self._loads[0], self._loads[1],
                                                  self._inflow, self._bem, self._axis, self._power)]
            self._blades = blades
        return self._motion

    def station_loads(self, u_hub, shear, hub_height, axis, omega=0.0, rigid_motion=False, ac_transfer=True,
                      phi0=None):
        """The point loads of every station from the motion in `motion_buffer` (src/aero/stations.rs):
        the free wind u_hub (m/s along +x̄1 at hub height, power-law shear about it) minus each
        station's velocity (or, with `rigid_motion`, its velocity in rigid rotation at `omega` about
        the shaft axis `axis` through (0, 0, hub_height)), resolved normal to the rotor plane and in it
        about the station's deformed axis, its chord direction giving the elastic twist; CCBlade's
        equations from the guesses `phi0` (or none); force and pitching moment (plus, with
        `ac_transfer`, the moment of the force at the aerodynamic centre) lumped as `Rotor.lump` lumps
        them. Returns (loads_blade, loads_fixed, inflow, bem): (blades, 2, n, 3) forces and moments in
        blade-frame and fixed-frame components, (3, blades, n) rows Vx, Vy and elastic twist, and a dict
        of the BEM rows as `solve` returns them; all overwritten by the next call."""
        p = self._sptr
        self._air[:] = (u_hub, shear, hub_height, axis[0], axis[1], axis[2], omega, float(rigid_motion), float(ac_transfer))
        guess = None
        if phi0 is not None:
            self._guess[:] = phi0
            guess = p[2]
        self._check(self._lib.flexblade_bem_station_loads(self._handle, self._guess.size, p[0], p[1], guess, p[3], p[4], p[5],
                                                          p[6], self._c.byref(self._calls), self._err, len(self._err)))
        self.calls = self._calls.value
        return self._loads[0], self._loads[1], self._inflow, dict(zip(COMPILED_FIELDS, self._bem))

    def power(self, loads_blade, axis, hub_height):
        """What blade-frame loads (laid out as `station_loads` returns them) do at the motion in
        `motion_buffer`: (Σ F·v + M·ω in W, the force along `axis` in N, its moment about the axis
        through (0, 0, hub_height) in N m)."""
        loads = np.ascontiguousarray(loads_blade, dtype=float)
        self._axis[:] = axis
        p = self._sptr
        self._check(self._lib.flexblade_bem_power(self._guess.size, len(self.rotor.r), p[0], loads.ctypes.data, p[7],
                                                  hub_height, p[8], self._err, len(self._err)))
        return float(self._power[0]), float(self._power[1]), float(self._power[2])

    def close(self):
        # (getattr: a constructor that failed before the rotor was built leaves no handle.)
        if getattr(self, "_handle", None):
            self._lib.flexblade_bem_rotor_free(self._handle)
            self._handle = None

    def __del__(self):
        self.close()
