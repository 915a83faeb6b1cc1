//! Issue 18's fast-rotation scene at one setting: a uniform 31.6 m blade (G J = 1e7) on a prescribed
//! speed ramped from 0 to 12 rad/s over `ramp` s (0: at full speed from the start), a 2 kN tip pulse for
//! 0.05 s at `pulse` s; prints whether it ran to `t_end`, where it failed, and the edgewise tip
//! deflection's peak after the pulse, its amplitude over the last 2 s and in each 5 s window.
//!
//! `cargo run --release --example fast_rotation -- [key=value ...]`
//! Keys: dt, alpha, integrator (0/1), rho_inf, reduction, substructures, elements, t_end, ramp,
//! pulse, omega, trace (print the tip every so many s), update_frames (0/1), frame_update_tol,
//! geometric_stiffness (0/1), steady_start (0/1; with ramp=0).

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, Integrator, Reduction, RootJoint, Scene, SceneConfig};

fn main() {
    let length = 31.623;
    let gj = 1e7;
    let u = UniformBlade { length, area: 0.1, i1: 0.1, i2: 0.01, k: gj / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 };
    let mut cfg = SceneConfig {
        blade: BladeSource::Uniform(u),
        root_joint: RootJoint::PrescribedSpeed,
        scene_load: false,
        load_radius: length,
        dt: 0.04,
        modes_omega: Some(12.0),
        reduction: Reduction::Full,
        ..SceneConfig::default()
    };
    let (mut t_end, mut ramp, mut pulse, mut omega, mut trace) = (40.0, 5.0, 8.0, 12.0, 0.0);
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').unwrap_or_else(|| panic!("argument '{arg}' is not key=value"));
        let f = || v.parse::<f64>().unwrap_or_else(|_| panic!("{k}: '{v}' is not a number"));
        match k {
            "dt" => cfg.dt = f(),
            "alpha" => cfg.alpha = f(),
            "integrator" => cfg.integrator = Integrator::from_code(f() as i64).unwrap(),
            "rho_inf" => cfg.rho_inf = f(),
            "reduction" => cfg.reduction = Reduction::from_code(f() as i64).unwrap(),
            "substructures" => cfg.substructures = f() as usize,
            "elements" => cfg.elements = f() as usize,
            "update_frames" => cfg.update_frames = f() != 0.0,
            "frame_update_tol" => cfg.frame_update_tol = f(),
            "steady_start" => cfg.steady_start = f() != 0.0,
            "geometric_stiffness" => cfg.geometric_stiffness = f() != 0.0,
            "t_end" => t_end = f(),
            "ramp" => ramp = f(),
            "pulse" => pulse = f(),
            "omega" => omega = f(),
            "trace" => trace = f(),
            _ => panic!("unknown key '{k}'"),
        }
    }
    cfg.modes_omega = Some(omega);
    if ramp <= 0.0 {
        cfg.rotor_speed0 = omega;
    }
    let h = cfg.dt;
    let mut s = Scene::new(&cfg).unwrap_or_else(|e| panic!("refused: {e}"));
    let steps = (t_end / h).round() as usize;
    let (mut peak, mut late) = (0.0_f64, 0.0_f64);
    // The edgewise deflection's largest magnitude in each 5 s window.
    let mut windows = vec![0.0_f64; (t_end / 5.0).ceil() as usize];
    let mut failed = None;
    for k in 1..=steps {
        let t = k as f64 * h;
        let f = if t > pulse + 1e-9 && t <= pulse + 0.05 + 1e-9 { 2000.0 } else { 0.0 };
        let speed = if ramp > 0.0 { omega * (t / ramp).min(1.0) } else { omega };
        let inputs = Inputs { f_ext: [f, 0.0, 0.0], rotor_speed_in: speed, ..Inputs::default() };
        if let Err(e) = s.advance(h, &inputs) {
            failed = Some(format!("failed at t = {t:.3} s: {e}"));
            break;
        }
        let lm = s.loads_and_motion();
        if trace > 0.0 && (t / trace - (t / trace).round()).abs() < 1e-6 {
            // `loads_and_motion` leaves the energies out (NaN); the rotor speed is the root node's.
            println!("t {t:.4} flap {:.5e} edge {:.5e} speed {:.6e}", lm.tip_flap, lm.tip_edge, lm.rotor_speed);
        }
        if t > pulse {
            peak = peak.max(lm.tip_edge.abs());
        }
        let w = (((t - 1e-9) / 5.0) as usize).min(windows.len() - 1);
        windows[w] = windows[w].max(lm.tip_edge.abs());
        if t > t_end - 2.0 {
            late = late.max(lm.tip_edge.abs());
        }
    }
    let w: Vec<String> = windows.iter().map(|x| format!("{x:.2e}")).collect();
    println!("edge by 5 s window, m: {}", w.join(" "));
    match failed {
        Some(e) => println!("FAIL peak_edge {peak:.4e} m; {e}"),
        None => println!("ran to {t_end} s: peak_edge {peak:.4e} m, last 2 s {late:.4e} m"),
    }
}
