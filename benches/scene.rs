//! Wall time of the Section 5 scene (full FE model, 132 DOF): per step and for the 0-30 s run,
//! median of repeats, one thread. `cargo bench --bench scene`.

use flexblade::scene::{Inputs, Scene, SceneConfig};
use std::time::Instant;

fn run(cfg: &SceneConfig) -> f64 {
    let mut s = Scene::new(cfg).unwrap();
    let t = Instant::now();
    for _ in 0..1500 {
        s.advance(0.02, &Inputs::default()).unwrap();
    }
    t.elapsed().as_secs_f64()
}

fn main() {
    let cfg = SceneConfig::default();
    let mut times: Vec<f64> = (0..5).map(|_| run(&cfg)).collect();
    times.sort_by(f64::total_cmp);
    let med = times[2];
    println!("Section 5 scene, full FE model (132 DOF), 1500 steps of 0.02 s:");
    println!("  wall time {:.3} s (median of 5), {:.1} us per step, {:.1}x faster than real time", med, med / 1500.0 * 1e6, 30.0 / med);
}
