//! Blade-element momentum theory per station: CCBlade's residual in the inflow angle φ (Ning 2014,
//! `inductionFactors` with Prandtl tip and hub losses, Buhl's high-induction correction, wake rotation
//! and drag in the induction) and its root, bracketed as CCBlade brackets it and found by the
//! safeguarded regula falsi of `flexblade.aero` (Illinois), station by station. It is the same algorithm,
//! operation for operation, as the vectorized `Rotor.solve` of `python/flexblade/aero.py`, which is
//! checked against CCBlade; `tests/test_aero.py` checks this one against that.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// The inflow angle's tolerance, rad: CCBlade's (scipy's brentq default xtol).
pub const XTOL: f64 = 2e-12;
/// The lower end of CCBlade's first bracket, rad.
const EPS: f64 = 1e-6;
/// The widths of the brackets tried around a guess, rad: one step's extrapolation error is within 5e-5.
const NEAR: [f64; 3] = [1e-4, 2e-3, 0.02];
/// Regula-falsi iterations at most.
const MAX_ITER: usize = 200;

/// What the residual needs of one station alone (`loss_constants`): the exponents' numerators of
/// Prandtl's tip and hub losses, −(B/2)(R_tip − r)/r and −(B/2)(r − R_hub)/R_hub, and σ'/4.
#[derive(Clone, Copy, Debug)]
pub struct Losses {
    pub tip: f64,
    pub hub: f64,
    pub sigma4: f64,
}

impl Losses {
    pub fn new(r: f64, chord: f64, r_hub: f64, r_tip: f64, b: f64) -> Losses {
        Losses { tip: -(b / 2.0) * (r_tip - r) / r, hub: -(b / 2.0) * (r - r_hub) / r_hub, sigma4: b / 2.0 / PI * chord / r / 4.0 }
    }
}

/// One station's polar tabulated every `step` from `grid0` (the smoothed splines sampled, rows of
/// cl, cd, cm), read by linear interpolation.
#[derive(Clone, Copy)]
pub struct Polar<'a> {
    pub rows: &'a [[f64; 3]],
    pub grid0: f64,
    pub step: f64,
}

impl Polar<'_> {
    /// (cl, cd, cm) at α (rad), α wrapped into [−π, π) (`Rotor.coefficients`).
    #[inline]
    pub fn at(&self, alpha: f64) -> [f64; 3] {
        // (α + π) mod 2π − π as numpy forms it, the remainder taken only where it changes something.
        let shifted = alpha + PI;
        let alpha = if (0.0..2.0 * PI).contains(&shifted) { shifted } else { shifted.rem_euclid(2.0 * PI) } - PI;
        let u = (alpha - self.grid0) / self.step;
        let k = (u as isize).clamp(0, self.rows.len() as isize - 2) as usize;
        let f = u - k as f64;
        let (lo, hi) = (self.rows[k], self.rows[k + 1]);
        [lo[0] + f * (hi[0] - lo[0]), lo[1] + f * (hi[1] - lo[1]), lo[2] + f * (hi[2] - lo[2])]
    }
}

/// The residual's value and what goes with it at one φ.
#[derive(Clone, Copy, Debug, Default)]
pub struct Residual {
    pub fzero: f64,
    pub a: f64,
    pub ap: f64,
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
}

/// One station's inflow: V_x normal to the rotor plane, V_y in it (m/s, CCBlade's), θ the twist plus
/// pitch (rad, towards feather).
#[derive(Clone, Copy, Debug)]
pub struct Inflow {
    pub vx: f64,
    pub vy: f64,
    pub theta: f64,
}

/// acos(exp(x)) for x ≤ 0, one factor of Prandtl's loss; below x = −40, exp(x) < 5e-18 lies far under
/// half an ulp of π/2 and the factor is π/2 (most stations' hub loss, the inner stations' tip loss).
#[inline]
fn prandtl(x: f64) -> f64 {
    if x < -40.0 { FRAC_PI_2 } else { x.exp().acos() }
}

/// CCBlade's `inductionFactors` (all options on) at φ: the residual and the induction factors.
#[inline]
pub fn residual(phi: f64, s: &Inflow, l: &Losses, polar: &Polar) -> Residual {
    let [cl, cd, cm] = polar.at(phi - s.theta);
    let (sphi, cphi) = phi.sin_cos();
    let cn = cl * cphi + cd * sphi;
    let ct = cl * sphi - cd * cphi;
    let inv = 1.0 / sphi.abs();
    let f = prandtl(l.tip * inv) * prandtl(l.hub * inv) * (4.0 / (PI * PI));
    let base = l.sigma4 / f / sphi;
    let k = base * cn / sphi;
    let kp = base * ct / cphi;
    let positive = phi > 0.0;
    let a = if !positive {
        if k > 1.0 { k / (k - 1.0) } else { 0.0 }
    } else if k > 2.0 / 3.0 {
        // Buhl's high-induction correction.
        let g1 = 2.0 * f * k - (10.0 / 9.0 - f);
        let g2 = 2.0 * f * k - (4.0 / 3.0 - f) * f;
        let g3 = 2.0 * f * k - (25.0 / 9.0 - 2.0 * f);
        if g3.abs() < 1e-6 { 1.0 - 1.0 / 2.0 / g2.sqrt() } else { (g1 - g2.sqrt()) / g3 }
    } else {
        k / (1.0 + k)
    };
    let ap = kp / (1.0 - kp);
    let swirl = cphi * (s.vx / s.vy) * (1.0 - kp);
    let fzero = if positive { sphi / (1.0 - a) - swirl } else { sphi * (1.0 - k) - swirl };
    Residual { fzero, a, ap, cl, cd, cm }
}

/// The sign as numpy's `np.sign` gives it: 0 at 0, NaN at NaN.
#[inline]
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else if x == 0.0 {
        0.0
    } else {
        f64::NAN
    }
}

/// φ within CCBlade's first bracket [ε, π/2].
#[inline]
fn inside(p: f64) -> f64 {
    p.max(EPS).min(FRAC_PI_2)
}

/// The root φ of the residual and the residual there (`Rotor._inflow_angle`): bracketed in (ε, π/2);
/// where the residual has one sign there, in (−π/4, −ε) if it changes sign there, else in (π/2, π − ε).
/// With a guess `phi0` (a nearby solution), the bracket is first narrowed to ±1e-4, ±2e-3 or ±0.02 rad
/// around it where the residual changes sign there, and the first iterate is the inverse quadratic
/// interpolation through its ends and the guess. Returns (φ, residual, residual evaluations).
pub fn inflow_angle(s: &Inflow, l: &Losses, polar: &Polar, phi0: Option<f64>) -> (f64, Residual, usize) {
    let mut calls = 0;
    let mut f = |p: f64| {
        calls += 1;
        residual(p, s, l, polar).fzero
    };
    let (mut lo, mut hi) = (EPS, FRAC_PI_2);
    let (mut flo, mut fhi);
    let mut guess = None;
    match phi0 {
        None => {
            flo = f(lo);
            fhi = f(hi);
        }
        Some(p0) => {
            let p0 = inside(p0);
            flo = f(lo);
            fhi = f(hi);
            let f0 = f(p0);
            guess = Some((p0, f0));
            if flo * fhi <= 0.0 {
                for w in NEAR {
                    let (near_lo, near_hi) = (inside(p0 - w), inside(p0 + w));
                    let (fl, fh) = (f(near_lo), f(near_hi));
                    if fl * fh <= 0.0 && near_lo < near_hi {
                        (lo, hi, flo, fhi) = (near_lo, near_hi, fl, fh);
                        break;
                    }
                }
            }
        }
    }
    if flo * fhi > 0.0 {
        let (fm, fe) = (f(-FRAC_PI_4), f(-EPS));
        (lo, hi) = if fm < 0.0 && fe > 0.0 { (-FRAC_PI_4, -EPS) } else { (FRAC_PI_2, PI - EPS) };
        flo = f(lo);
        fhi = f(hi);
    }
    // The first iterate by inverse quadratic interpolation through the bracket's ends and the guess,
    // where the guess lies inside the bracket (NaN otherwise, and then unused).
    let mut first = match guess {
        Some((p0, f0)) if lo < p0 && p0 < hi => {
            lo * f0 * fhi / ((flo - f0) * (flo - fhi)) + p0 * flo * fhi / ((f0 - flo) * (f0 - fhi)) + hi * flo * f0 / ((fhi - flo) * (fhi - f0))
        }
        _ => f64::NAN,
    };
    // Illinois regula falsi, bisecting where it leaves the bracket; the bracket always holds the root.
    let mut side = 0i8;
    let mut x = 0.5 * (lo + hi);
    let mut prev = f64::INFINITY;
    let mut at_x = Residual::default();
    for _ in 0..MAX_ITER {
        let mid = 0.5 * (lo + hi);
        let mut sec = if fhi != flo { hi - fhi * (hi - lo) / (fhi - flo) } else { mid };
        if first > lo && first < hi {
            sec = first;
        }
        first = f64::NAN;
        let out = !(sec >= lo && sec <= hi);
        x = if out { mid } else { sec };
        calls += 1;
        at_x = residual(x, s, l, polar);
        if !out && (sec == lo || sec == hi) {
            // The secant lands on an end of the bracket: no progress left at double precision.
            break;
        }
        let fx = at_x.fzero;
        if sign(fx) == sign(flo) {
            if side == 1 {
                fhi *= 0.5;
            }
            (lo, flo, side) = (x, fx, 1);
        } else {
            if side == -1 {
                flo *= 0.5;
            }
            (hi, fhi, side) = (x, fx, -1);
        }
        // x is now an end of the bracket, with its own residual: the secant through the bracket
        // estimates its distance to the root (an overestimate where an end's value was halved).
        let width = hi - lo;
        let near_root = fx.abs() * width <= XTOL * (fhi - flo).abs();
        if width <= XTOL || (x - prev).abs() <= XTOL || fx == 0.0 || near_root {
            break;
        }
        prev = x;
    }
    (x, at_x, calls)
}

/// One station's solution (`Rotor.solve`'s dict): loads per unit length Np, Tp (N/m, normal to and in
/// the rotor plane), Mp (N m/m, ½ ρ W² c² cm, nose up), and the inflow angle, angle of attack,
/// induction factors, relative speed and coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Station {
    pub phi: f64,
    pub alpha: f64,
    pub a: f64,
    pub ap: f64,
    pub w: f64,
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
    pub np: f64,
    pub tp: f64,
    pub mp: f64,
}

impl Station {
    /// The fields in the order of `flexblade.aero.Compiled`'s output rows.
    pub fn fields(&self) -> [f64; 11] {
        [self.phi, self.alpha, self.a, self.ap, self.w, self.cl, self.cd, self.cm, self.np, self.tp, self.mp]
    }
}

/// The loads of one station of chord `chord` in air of density ρ (`Rotor.solve`); a station with
/// V_x = 0 or V_y = 0 carries none (all zero, as CCBlade's). Returns it and the residual evaluations.
pub fn solve(s: &Inflow, l: &Losses, polar: &Polar, chord: f64, rho: f64, phi0: Option<f64>) -> (Station, usize) {
    if s.vx == 0.0 || s.vy == 0.0 {
        return (Station::default(), 0);
    }
    let (phi, r, calls) = inflow_angle(s, l, polar, phi0);
    // CCBlade's relativeWind.
    let w = if r.a.abs() > 10.0 {
        s.vy * (1.0 + r.ap) / phi.cos()
    } else if r.ap.abs() > 10.0 {
        s.vx * (1.0 - r.a) / phi.sin()
    } else {
        (s.vx * (1.0 - r.a)).hypot(s.vy * (1.0 + r.ap))
    };
    let (sphi, cphi) = phi.sin_cos();
    let cn = r.cl * cphi + r.cd * sphi;
    let ct = r.cl * sphi - r.cd * cphi;
    let q = 0.5 * rho * w * w;
    let station = Station {
        phi,
        alpha: phi - s.theta,
        a: r.a,
        ap: r.ap,
        w,
        cl: r.cl,
        cd: r.cd,
        cm: r.cm,
        np: cn * q * chord,
        tp: ct * q * chord,
        mp: r.cm * q * chord * chord,
    };
    (station, calls)
}
