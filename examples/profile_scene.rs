//! Runs the Section 5 scene once (for profilers): `profile_scene [reduction] [frame_update_tol] [elements]
//! [everything]`, reading the loads and motion after every step (`Scene::loads_and_motion`), or every
//! output when `everything` is 1 (`Scene::outputs`).
use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let cfg = SceneConfig { reduction: Reduction::from_code(*a.first().unwrap_or(&0.0) as i64).unwrap(), frame_update_tol: *a.get(1).unwrap_or(&0.0), elements: *a.get(2).unwrap_or(&10.0) as usize, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    let t = std::time::Instant::now();
    let (mut it, mut up) = (0, 0);
    for _ in 0..1500 {
        s.advance(0.02, &Inputs::default()).unwrap();
        let o = if a.get(3) == Some(&1.0) { s.outputs() } else { s.loads_and_motion() };
        it += o.newton_iterations;
        up += o.frame_updates;
    }
    eprintln!("{:.3} s, {} iterations, {} frame updates", t.elapsed().as_secs_f64(), it, up);
}
