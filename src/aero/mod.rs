//! Blade-element momentum aerodynamics for a master that couples the FMU to the air: CCBlade's
//! equations per station (`bem`), over a rotor's stations with their polars tabulated (`Rotor`), and
//! C entry points for the turbine master (`abi`). The FMU itself never calls it: it takes the loads
//! through its station inputs, whoever computes them.

pub mod abi;
pub mod bem;
pub mod stations;

use bem::{Inflow, Losses, Polar, Station};

/// A rotor's stations for BEM: radius r (m from the axis), chord, twist (rad, towards feather), the
/// aerodynamic centre's offset from the pitch axis (m, along the station's x1 and x2), Prandtl's loss
/// constants, the span each station's point load stands for, and each station's polar tabulated every
/// `step` rad from `grid0` (rows of cl, cd, cm), for B blades in air of density ρ.
pub struct Rotor {
    pub r: Vec<f64>,
    pub chord: Vec<f64>,
    pub twist: Vec<f64>,
    pub ac: Vec<[f64; 2]>,
    pub losses: Vec<Losses>,
    /// Station i's share of the span, (r_{i+1} − r_{i−1})/2 with r_0 = R_hub and r_{n+1} = R_tip: the
    /// trapezoid rule over R_hub, the stations and R_tip with the loads zero at both ends (CCBlade's
    /// integration of thrust and torque; `Rotor.lump`).
    pub lump: Vec<f64>,
    pub rho: f64,
    grid_len: usize,
    grid0: f64,
    step: f64,
    rows: Vec<[f64; 3]>,
}

impl Rotor {
    /// From the stations (r increasing inside (R_hub, R_tip), chord > 0, twist, the aerodynamic
    /// centre's offsets `ac` as pairs, or none), the blade count, ρ and the polar tables (`table`:
    /// station i's grid_len rows of cl, cd, cm from index 3 i grid_len on). Bad input is refused with
    /// the reason.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        r: &[f64],
        chord: &[f64],
        twist: &[f64],
        ac: Option<&[f64]>,
        r_hub: f64,
        r_tip: f64,
        blades: f64,
        rho: f64,
        grid0: f64,
        step: f64,
        table: &[f64],
    ) -> Result<Rotor, String> {
        let n = r.len();
        if n == 0 || chord.len() != n || twist.len() != n || ac.is_some_and(|a| a.len() != 2 * n) {
            return Err(format!("{n} radii, {} chords, {} twists: need one of each per station, at least one", chord.len(), twist.len()));
        }
        if let Some(k) = twist.iter().chain(ac.unwrap_or(&[])).position(|v| !v.is_finite()) {
            return Err(format!("twist or aerodynamic-centre offset {k} is not finite"));
        }
        if !(r_hub > 0.0 && r_tip > r_hub) {
            return Err(format!("R_hub = {r_hub} m, R_tip = {r_tip} m: need 0 < R_hub < R_tip"));
        }
        for i in 0..n {
            if !(r[i] > r_hub && r[i] < r_tip) || (i > 0 && !(r[i] > r[i - 1])) {
                return Err(format!("station {}: r = {} m must increase and lie inside (R_hub, R_tip) = ({r_hub}, {r_tip})", i + 1, r[i]));
            }
            if !(chord[i] > 0.0 && chord[i].is_finite()) {
                return Err(format!("station {}: chord = {} m must be > 0", i + 1, chord[i]));
            }
        }
        if !(blades >= 1.0 && blades.is_finite()) || !(rho > 0.0 && rho.is_finite()) {
            return Err(format!("B = {blades}, rho = {rho}: need B >= 1 and rho > 0"));
        }
        if !(step > 0.0 && step.is_finite() && grid0.is_finite()) {
            return Err(format!("polar grid from {grid0} rad every {step} rad: need a finite start and step > 0"));
        }
        if table.len() % (3 * n) != 0 || table.len() / (3 * n) < 2 {
            return Err(format!("polar table of {} numbers: need 3 x (at least 2 rows) for each of {n} stations", table.len()));
        }
        if let Some(k) = table.iter().position(|v| !v.is_finite()) {
            return Err(format!("polar table entry {k} is {}", table[k]));
        }
        let grid_len = table.len() / (3 * n);
        let lump = (0..n).map(|i| 0.5 * (if i + 1 < n { r[i + 1] } else { r_tip } - if i > 0 { r[i - 1] } else { r_hub })).collect();
        Ok(Rotor {
            r: r.to_vec(),
            chord: chord.to_vec(),
            twist: twist.to_vec(),
            ac: ac.map_or(vec![[0.0; 2]; n], |a| a.chunks_exact(2).map(|c| [c[0], c[1]]).collect()),
            lump,
            losses: (0..n).map(|i| Losses::new(r[i], chord[i], r_hub, r_tip, blades)).collect(),
            rho,
            grid_len,
            grid0,
            step,
            rows: table.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
        })
    }

    /// Stations per blade.
    pub fn len(&self) -> usize {
        self.r.len()
    }

    pub fn is_empty(&self) -> bool {
        self.r.is_empty()
    }

    /// Station i's tabulated polar.
    pub fn polar(&self, i: usize) -> Polar<'_> {
        Polar { rows: &self.rows[i * self.grid_len..(i + 1) * self.grid_len], grid0: self.grid0, step: self.step }
    }

    /// Every station of any number of blades (`inflow[j]` is station j mod `len()`), each from its
    /// guess `phi0[j]` if given: the solutions into `out`; returns the residual evaluations. A
    /// non-finite inflow is refused with the station it is at.
    pub fn solve(&self, inflow: &[Inflow], phi0: Option<&[f64]>, out: &mut [Station]) -> Result<usize, String> {
        let n = self.len();
        if inflow.len() % n != 0 || out.len() != inflow.len() || phi0.is_some_and(|p| p.len() != inflow.len()) {
            return Err(format!("{} inflows for {n} stations a blade (and as many guesses and outputs)", inflow.len()));
        }
        let mut calls = 0;
        for (j, (s, o)) in inflow.iter().zip(out.iter_mut()).enumerate() {
            if !(s.vx.is_finite() && s.vy.is_finite() && s.theta.is_finite()) {
                return Err(format!("blade {} station {}: inflow Vx = {}, Vy = {}, theta = {}", j / n + 1, j % n + 1, s.vx, s.vy, s.theta));
            }
            let i = j % n;
            let guess = phi0.map(|p| p[j]).filter(|p| p.is_finite());
            let (station, c) = bem::solve(s, &self.losses[i], &self.polar(i), self.chord[i], self.rho, guess);
            *o = station;
            calls += c;
        }
        Ok(calls)
    }
}
