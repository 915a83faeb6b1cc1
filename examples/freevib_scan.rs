//! Free vibration of the clamped paper blade in its first mode, key=value options (the measurements of
//! docs/issue2-reference.md): `cargo run --release --example freevib_scan -- dt=1.25e-4 alpha=0`.
//! Keys: alpha, dt, t_end, upd (0/1), fut (frame_update_tol), ntol, prints, amp (tip amplitude, m),
//! kg (0/1), paper (0/1, paper frame rates), subs, red (reduction code). Prints E/E0 − 1, tip x̄1, the
//! largest root force component, iterations and updates, then the largest |E/E0 − 1| of the run.
use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
fn main() {
    let mut cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, alpha: 0.0, dt: 1.25e-4, newton_tol: 1e-10, ..SceneConfig::full_fe() };
    let mut t_end = 2.0;
    let mut prints = 10usize;
    let mut amp = 0.1;
    for a in std::env::args().skip(1) {
        let (k, v) = a.split_once('=').unwrap();
        match k {
            "alpha" => cfg.alpha = v.parse().unwrap(),
            "dt" => cfg.dt = v.parse().unwrap(),
            "t_end" => t_end = v.parse().unwrap(),
            "upd" => cfg.update_frames = v != "0",
            "fut" => cfg.frame_update_tol = v.parse().unwrap(),
            "ntol" => cfg.newton_tol = v.parse().unwrap(),
            "prints" => prints = v.parse().unwrap(),
            "amp" => amp = v.parse().unwrap(),
            "kg" => cfg.geometric_stiffness = v != "0",
            "paper" => cfg.paper_frame_rates = v != "0",
            "subs" => cfg.substructures = v.parse().unwrap(),
            "red" => cfg.reduction = flexblade::scene::Reduction::from_code(v.parse().unwrap()).unwrap(),
            _ => panic!("unknown key {k}"),
        }
    }
    let dt = cfg.dt;
    let mut s = Scene::new(&cfg).unwrap();
    s.start_in_fixed_base_mode(0, amp).unwrap();
    let e0 = { let o = s.outputs(); o.kinetic_energy + o.strain_energy };
    let steps = (t_end / dt).round() as usize;
    let mut maxit = 0;
    let mut totit = 0;
    let mut worst: f64 = 0.0;
    for i in 0..steps {
        if let Err(e) = s.advance(dt, &Inputs::default()) { println!("FAILED {e}"); return; }
        let o = s.outputs();
        maxit = maxit.max(o.newton_iterations);
        totit += o.newton_iterations;
        worst = worst.max(((o.kinetic_energy + o.strain_energy) / e0 - 1.0).abs());
        if (i + 1) % (steps / prints).max(1) == 0 {
            println!("t={:.4} E/E0-1={:+.3e} tip1={:.10} Fmax={:.4e} it={} up={} res={:.2e}", o.time, (o.kinetic_energy + o.strain_energy) / e0 - 1.0, o.tip[0], o.root_force.iter().map(|x| x.abs()).fold(0.0, f64::max), o.newton_iterations, o.frame_updates, o.constraint_residual);
        }
    }
    println!("maxit={maxit} meanit={:.2} worst|E/E0-1|={worst:.3e}", totit as f64 / steps as f64);
}
