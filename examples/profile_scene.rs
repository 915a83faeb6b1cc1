//! Runs the Section 5 scene once (for profilers): `profile_scene [reduction] [frame_update_tol] [elements]
//! [everything]`, reading the loads and motion after every step (`Scene::loads_and_motion`), or every
//! output when `everything` is 1 (`Scene::outputs`); with `coupled` 1, the benchmark's coupled case:
//! 19 stations, blade-frame loads set from the station motion after every step.
use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let cfg = SceneConfig { reduction: Reduction::from_code(*a.first().unwrap_or(&0.0) as i64).unwrap(), frame_update_tol: *a.get(1).unwrap_or(&0.0), elements: *a.get(2).unwrap_or(&10.0) as usize, ..SceneConfig::full_fe() };
    let coupled = a.get(4) == Some(&1.0);
    let cfg = if coupled {
        let radii: Vec<String> = (0..19).map(|i| format!("{}", 2.0 + 42.8 * i as f64 / 18.0)).collect();
        SceneConfig { load_stations: radii.join(","), station_load_frame: flexblade::scene::StationLoadFrame::Blade, ..cfg }
    } else {
        cfg
    };
    let mut s = Scene::new(&cfg).unwrap();
    let mut inputs = Inputs::default();
    let t = std::time::Instant::now();
    let (mut it, mut up) = (0, 0);
    for _ in 0..1500 {
        s.advance(0.02, &inputs).unwrap();
        let o = if a.get(3) == Some(&1.0) { s.outputs() } else { s.loads_and_motion() };
        if coupled {
            for (i, st) in o.stations.iter().enumerate() {
                let vn: f64 = (0..3).map(|c| st.dcm[0][c] * st.v[c]).sum();
                let r = i as f64 / 18.0;
                inputs.f_station[i] = [2000.0 * r - 50.0 * vn, -300.0 * r, 0.0];
                inputs.m_station[i] = [0.0, 0.0, -100.0 * r];
            }
        }
        it += o.newton_iterations;
        up += o.frame_updates;
    }
    eprintln!("{:.3} s, {} iterations, {} frame updates, {} factorizations", t.elapsed().as_secs_f64(), it, up, s.system().factorizations);
}
