//! Free vibration of the clamped paper blade in its first mode (diagnostics).
//! `cargo run --release --example freevib -- alpha dt t_end update_frames(0/1)`
use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (alpha, dt, t_end, upd) = (a[0], a[1], a[2], a[3] != 0.0);
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, alpha, dt, newton_tol: 1e-10, update_frames: upd, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    s.start_in_fixed_base_mode(0, 0.1).unwrap();
    let e0 = { let o = s.outputs(); o.kinetic_energy + o.strain_energy };
    let steps = (t_end / dt).round() as usize;
    for i in 0..steps {
        if let Err(e) = s.advance(dt, &Inputs::default()) { println!("FAILED {e}"); return; }
        if (i + 1) % (steps / 10).max(1) == 0 {
            let o = s.outputs();
            println!("t={:.3} E/E0={:.6} tip1={:.9} F={:.3e} it={} up={}", o.time, (o.kinetic_energy + o.strain_energy) / e0, o.tip[0], o.root_force.iter().map(|x| x.abs()).fold(0.0, f64::max), o.newton_iterations, o.frame_updates);
        }
    }
}
