//! Station loads from station motion: what a master coupling the FMU's stations to BEM does every step
//! (`flexblade.turbine`'s aerodynamics). The inflow at each station is the free wind relative to the
//! station's own velocity, resolved in the plane normal to its deformed axis (the cone of the deflected
//! blade) with its chord reference direction giving the elastic twist; CCBlade's equations give the
//! loads per unit length, lumped into point loads and turned into the station's blade frame.

use nalgebra::{Matrix3, Vector3};

use super::Rotor;
use super::bem::{self, Inflow, Station};

/// One station's motion as the FMU's outputs `station[i].*` give it, in their order: position x,
/// velocity v, the direction cosines dcm (row-major, R = dcmᵀ the blade frame's axes as columns) and
/// the angular velocity ω, all in fixed-frame components.
pub const MOTION: usize = 18;

/// The free wind and the options of a step.
#[derive(Clone, Copy, Debug)]
pub struct Air {
    /// Wind speed at hub height along +x̄1, m/s.
    pub u_hub: f64,
    /// Power-law shear exponent.
    pub shear: f64,
    /// Hub height, m (the shear's reference and the rotor centre for `rigid_motion`).
    pub hub_height: f64,
    /// The shaft axis (unit, fixed frame): the rotor plane's normal.
    pub axis: Vector3<f64>,
    /// Rotor speed, rad/s, for `rigid_motion`.
    pub omega: f64,
    /// Take the stations' velocity as rigid rotation about the axis through (0, 0, hub_height) at ω
    /// instead of their own (no aerodynamic damping).
    pub rigid_motion: bool,
    /// Add the moment of the force at the aerodynamic centre about the station, d × F.
    pub ac_transfer: bool,
}

/// What `loads` gives for one station: the point loads in blade-frame and fixed-frame components,
/// the inflow (V_x, V_y, elastic twist θ) and the BEM solution.
#[derive(Clone, Copy, Debug, Default)]
pub struct StationLoads {
    pub f_blade: Vector3<f64>,
    pub m_blade: Vector3<f64>,
    pub f_fixed: Vector3<f64>,
    pub m_fixed: Vector3<f64>,
    pub inflow: [f64; 3],
    pub bem: Station,
}

/// The blade frame R (columns the station's axes, fixed components) of one station's motion row.
#[inline]
fn frame(m: &[f64]) -> Matrix3<f64> {
    // dcm is row-major and R = dcmᵀ: R's column k is dcm's row k.
    Matrix3::new(m[6], m[9], m[12], m[7], m[10], m[13], m[8], m[11], m[14])
}

impl Rotor {
    /// The point loads of every station of a whole number of blades from their motion (`motion`, MOTION
    /// numbers a station, station j the rotor's station j mod n), each BEM solve started from
    /// `phi0[j]` if given: into `out`; returns the residual evaluations. A non-finite inflow is refused
    /// with the station it is at.
    pub fn station_loads(&self, motion: &[f64], air: &Air, phi0: Option<&[f64]>, out: &mut [StationLoads]) -> Result<usize, String> {
        let n = self.len();
        let count = out.len();
        if motion.len() != MOTION * count || count % n != 0 || phi0.is_some_and(|p| p.len() != count) {
            return Err(format!("{} motion numbers for {count} stations ({MOTION} each, {n} a blade)", motion.len()));
        }
        let hub = Vector3::new(0.0, 0.0, air.hub_height);
        let mut calls = 0;
        for (j, (m, o)) in motion.chunks_exact(MOTION).zip(out.iter_mut()).enumerate() {
            let i = j % n;
            let x = Vector3::new(m[0], m[1], m[2]);
            let v = if air.rigid_motion { (air.omega * air.axis).cross(&(x - hub)) } else { Vector3::new(m[3], m[4], m[5]) };
            let r = frame(m);
            let (a, c) = (r.column(2).into_owned(), r.column(1).into_owned());
            // The rotor plane's normal and in-plane directions at the deformed station: x_b the axis
            // with its part along the blade removed, y_b = a × x_b.
            let mut xb = air.axis - air.axis.dot(&a) * a;
            xb /= xb.norm();
            let yb = a.cross(&xb);
            let mut w = -v;
            w[0] += air.u_hub * (x[2].max(1e-3) / air.hub_height).powf(air.shear);
            let (vx, vy) = (w.dot(&xb), w.dot(&yb));
            let theta = c.dot(&xb).atan2(c.dot(&yb));
            let inflow = Inflow { vx, vy, theta: self.twist[i] + theta };
            if !(vx.is_finite() && vy.is_finite() && inflow.theta.is_finite()) {
                return Err(format!("blade {} station {}: inflow Vx = {vx}, Vy = {vy}, theta = {theta}", j / n + 1, i + 1));
            }
            let guess = phi0.map(|p| p[j]).filter(|p| p.is_finite());
            let (s, used) = bem::solve(&inflow, &self.losses[i], &self.polar(i), self.chord[i], self.rho, guess);
            calls += used;
            let span = self.lump[i];
            let (np, tp, mp) = (s.np * span, s.tp * span, s.mp * span);
            let f = np * xb - tp * yb;
            // The pitching moment is about the aerodynamic centre, where the force acts too: its moment
            // about the station on the pitch axis is d × F, d the offset along the station's x1
            // (BlCrvAC, downwind at zero pitch) and x2 (BlSwpAC, against the rotation).
            let mut moment = mp * a;
            if air.ac_transfer {
                let d = self.ac[i][0] * r.column(0) + self.ac[i][1] * r.column(1);
                moment += d.cross(&f);
            }
            *o = StationLoads {
                f_blade: r.transpose() * f,
                m_blade: r.transpose() * moment,
                f_fixed: f,
                m_fixed: moment,
                inflow: [vx, vy, theta],
                bem: s,
            };
        }
        Ok(calls)
    }
}

/// The power the loads held in blade-frame components put into the stations at their motion `motion`
/// (Σ F·v + M·ω, W), their force along `axis` (N) and their force's moment about the axis through
/// (0, 0, hub_height) (N m): `[power, thrust, torque]`.
pub fn power(motion: &[f64], f_blade: &[Vector3<f64>], m_blade: &[Vector3<f64>], axis: &Vector3<f64>, hub_height: f64) -> [f64; 3] {
    let hub = Vector3::new(0.0, 0.0, hub_height);
    let mut out = [0.0; 3];
    for ((m, fb), mb) in motion.chunks_exact(MOTION).zip(f_blade).zip(m_blade) {
        let r = frame(m);
        let (f, moment) = (r * fb, r * mb);
        let (x, v, w) = (Vector3::new(m[0], m[1], m[2]), Vector3::new(m[3], m[4], m[5]), Vector3::new(m[15], m[16], m[17]));
        out[0] += f.dot(&v) + moment.dot(&w);
        out[1] += f.dot(axis);
        out[2] += (x - hub).cross(&f).dot(axis);
    }
    out
}
