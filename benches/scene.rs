//! Wall time of the Section 5 scene (30 s in 1500 steps of 0.02 s), one thread, median of repeats,
//! for the full FE model and the paper's reduced models, in one run with the same policies, with the
//! outputs computed after every step as the FMU computes them for a master that reads the loads and
//! the motion (`Scene::loads_and_motion`); two rows add the energies and momenta of a master that
//! reads every output (`Scene::outputs`).
//! `cargo bench --bench scene`.

use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
use std::time::Instant;

/// Which outputs are read after every step.
#[derive(Clone, Copy)]
enum Reads {
    LoadsAndMotion,
    Everything,
    /// An aerodynamic code's coupling (issue 19): 19 stations whose motion is read and whose forces and
    /// moments are set in the blade frame every step (`station_load_frame` = 1), as a toy aerodynamic
    /// load: a flapwise force with a damping term on the station's velocity, an edgewise force and a
    /// pitching moment.
    Coupled,
}

/// The 19 stations of the coupled case, spread over the paper blade as AeroDyn's NREL 5-MW nodes are
/// over theirs (root to tip).
fn coupled(cfg: SceneConfig) -> SceneConfig {
    let radii: Vec<String> = (0..19).map(|i| format!("{}", 2.0 + 42.8 * i as f64 / 18.0)).collect();
    SceneConfig { load_stations: radii.join(","), station_load_frame: flexblade::scene::StationLoadFrame::Blade, ..cfg }
}

fn run(cfg: &SceneConfig, reads: Reads) -> Result<f64, String> {
    let mut s = Scene::new(cfg).map_err(|e| e.to_string())?;
    let steps = (30.0 / cfg.dt).round() as usize;
    let t = Instant::now();
    let mut inputs = Inputs::default();
    for _ in 0..steps {
        s.advance(cfg.dt, &inputs).map_err(|e| e.to_string())?;
        match reads {
            Reads::LoadsAndMotion => {
                std::hint::black_box(s.loads_and_motion());
            }
            Reads::Everything => {
                std::hint::black_box(s.outputs());
            }
            Reads::Coupled => {
                // The outputs the FMU computes once a step hold the station motion.
                for (i, st) in std::hint::black_box(s.loads_and_motion()).stations.iter().enumerate() {
                    // The velocity along the station's own x1 (row 1 of its dcm).
                    let vn: f64 = (0..3).map(|c| st.dcm[0][c] * st.v[c]).sum();
                    let r = i as f64 / 18.0;
                    inputs.f_station[i] = [2000.0 * r - 50.0 * vn, -300.0 * r, 0.0];
                    inputs.m_station[i] = [0.0, 0.0, -100.0 * r];
                }
            }
        }
    }
    Ok(t.elapsed().as_secs_f64())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let full = SceneConfig::full_fe();
    const REPEATS: usize = 11;
    println!("Section 5 scene, 30 s, dt = 0.02 s, alpha = 0.08 (median of {REPEATS}, one thread, the cases taken in turn)");
    println!("{:<58} {:>5} {:>9} {:>10} {:>9}", "model", "DOF", "wall s", "us/step", "x real");
    let lm = Reads::LoadsAndMotion;
    let cases: Vec<(String, SceneConfig, Reads)> = vec![
        ("full FE".into(), full.clone(), lm),
        ("fixed-fixed 3+12 modes (default)".into(), SceneConfig::default(), lm),
        ("fixed-free 9+12 modes".into(), SceneConfig { reduction: Reduction::FixedFree, ..full.clone() }, lm),
        ("full FE 2 x 40 elements".into(), SceneConfig { elements: 40, ..full.clone() }, lm),
        ("fixed-fixed 2 x 40 elements".into(), SceneConfig { elements: 40, ..SceneConfig::default() }, lm),
        ("full FE, frame_update_tol = 1 mm".into(), SceneConfig { frame_update_tol: 1e-3, ..full.clone() }, lm),
        ("fixed-fixed, frame_update_tol = 1 mm".into(), SceneConfig { frame_update_tol: 1e-3, ..SceneConfig::default() }, lm),
        ("full FE, refactorized every step".into(), SceneConfig { reuse_factorization: false, ..full.clone() }, lm),
        ("fixed-fixed 3+12, refactorized every step".into(), SceneConfig { reuse_factorization: false, ..SceneConfig::default() }, lm),
        ("full FE, every output read (energies too)".into(), full.clone(), Reads::Everything),
        ("fixed-fixed 3+12, every output read (energies too)".into(), SceneConfig::default(), Reads::Everything),
        ("fixed-fixed 3+12, 19 stations coupled (blade-frame loads)".into(), coupled(SceneConfig::default()), Reads::Coupled),
        ("full FE, 19 stations coupled (blade-frame loads)".into(), coupled(full.clone()), Reads::Coupled),
    ];
    // Round by round, every case once per round: a slow spell of the machine then falls on every case
    // alike instead of on the one running (this VM's speed drifts by tens of percent over minutes).
    let mut times: Vec<Result<Vec<f64>, String>> = vec![Ok(Vec::new()); cases.len()];
    for _ in 0..REPEATS {
        for ((_, cfg, reads), t) in cases.iter().zip(times.iter_mut()) {
            if let Ok(v) = t {
                match run(cfg, *reads) {
                    Ok(x) => v.push(x),
                    Err(e) => *t = Err(e),
                }
            }
        }
    }
    for ((name, cfg, _), t) in cases.iter().zip(&times) {
        let dof = Scene::new(cfg).map(|s| s.n_dof()).unwrap_or(0);
        match t {
            Ok(v) => {
                let t = median(v.clone());
                println!("{name:<58} {dof:>5} {t:>9.3} {:>10.1} {:>9.0}", t / 1500.0 * 1e6, 30.0 / t)
            }
            Err(e) => println!("{name:<58} {dof:>5} failed: {e}"),
        }
    }
    // Full over reduced, round by round (the two ran back to back in each round).
    for (what, f, r) in [("2 x 10 (the paper's mesh)", 0, 1), ("2 x 40", 3, 4)] {
        if let (Ok(tf), Ok(tr)) = (&times[f], &times[r]) {
            let ratios: Vec<f64> = tf.iter().zip(tr).map(|(a, b)| a / b).collect();
            let (lo, hi) = ratios.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), x| (l.min(*x), h.max(*x)));
            println!("reduced (fixed-fixed) against full at {what}: {:.2}x faster (median of the rounds; {lo:.2}-{hi:.2})", median(ratios.clone()));
        }
    }
}
