//! Wall time of the Section 5 scene (30 s in 1500 steps of 0.02 s), one thread, median of repeats,
//! for the full FE model and the paper's reduced models, in one run with the same policies, with the
//! outputs computed after every step as the FMU does.
//! `cargo bench --bench scene`.

use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
use std::time::Instant;

fn run(cfg: &SceneConfig) -> Result<f64, String> {
    let mut s = Scene::new(cfg).map_err(|e| e.to_string())?;
    let steps = (30.0 / cfg.dt).round() as usize;
    let t = Instant::now();
    for _ in 0..steps {
        s.advance(cfg.dt, &Inputs::default()).map_err(|e| e.to_string())?;
        std::hint::black_box(s.outputs());
    }
    Ok(t.elapsed().as_secs_f64())
}

fn median(cfg: &SceneConfig, n: usize) -> Result<f64, String> {
    let mut v = (0..n).map(|_| run(cfg)).collect::<Result<Vec<_>, _>>()?;
    v.sort_by(f64::total_cmp);
    Ok(v[n / 2])
}

fn main() {
    let full = SceneConfig::full_fe();
    println!("Section 5 scene, 30 s, dt = 0.02 s, alpha = 0.08 (median of 11, one thread)");
    println!("{:<58} {:>5} {:>9} {:>10} {:>9}", "model", "DOF", "wall s", "us/step", "x real");
    let cases: Vec<(String, SceneConfig)> = vec![
        ("full FE".into(), full.clone()),
        ("fixed-fixed 3+12 modes (default)".into(), SceneConfig::default()),
        ("fixed-free 9+12 modes".into(), SceneConfig { reduction: Reduction::FixedFree, ..full.clone() }),
        ("full FE 2 x 40 elements".into(), SceneConfig { elements: 40, ..full.clone() }),
        ("fixed-fixed 2 x 40 elements".into(), SceneConfig { elements: 40, ..SceneConfig::default() }),
        ("full FE, frame_update_tol = 1 mm".into(), SceneConfig { frame_update_tol: 1e-3, ..full.clone() }),
        ("fixed-fixed, frame_update_tol = 1 mm".into(), SceneConfig { frame_update_tol: 1e-3, ..SceneConfig::default() }),
        ("full FE, refactorized every step".into(), SceneConfig { reuse_factorization: false, ..full.clone() }),
        ("fixed-fixed 3+12, refactorized every step".into(), SceneConfig { reuse_factorization: false, ..SceneConfig::default() }),
    ];
    for (name, cfg) in cases {
        let dof = Scene::new(&cfg).map(|s| s.n_dof()).unwrap_or(0);
        match median(&cfg, 11) {
            Ok(t) => println!("{name:<58} {dof:>5} {t:>9.3} {:>10.1} {:>9.0}", t / 1500.0 * 1e6, 30.0 / t),
            Err(e) => println!("{name:<58} {dof:>5} failed: {e}"),
        }
    }
}
