//! A reduced body's frame update in its own coordinates (`cms::reexpress`) against the route through
//! its FE nodes (y = A w, each node's motion re-expressed, projected back): the same linear algebra,
//! so the Section 5 scene must come out the same to round-off, on the paper's mesh and at 2 x 40
//! elements (where the cost rule picks the body's own coordinates).

use flexblade::scene::{Inputs, Outputs, Scene, SceneConfig};

fn run(cfg: &SceneConfig) -> Vec<Outputs> {
    let mut s = Scene::new(cfg).unwrap();
    (0..1500)
        .map(|_| {
            s.advance(cfg.dt, &Inputs::default()).unwrap();
            s.outputs()
        })
        .collect()
}

/// Tip x̄1 and root F1 over 0-30 s agree to 1e-9 of their maximum (refactorizing every step in both,
/// so that the reuse schedule, which depends on increment norms at round-off, is the same).
#[test]
fn own_coordinates_equal_the_route_through_the_fe_nodes() {
    for elements in [10, 40] {
        let base = SceneConfig { elements, reuse_factorization: false, ..SceneConfig::default() };
        let own = run(&SceneConfig { reduced_frame_updates: Some(true), ..base.clone() });
        let fe = run(&SceneConfig { reduced_frame_updates: Some(false), ..base.clone() });
        for (what, f) in [("tip x1", (|o: &Outputs| o.tip[0]) as fn(&Outputs) -> f64), ("root F1", |o: &Outputs| o.root_force[0])] {
            let scale = fe.iter().map(f).fold(0.0, |m: f64, x| m.max(x.abs()));
            let dev = own.iter().zip(&fe).map(|(a, b)| (f(a) - f(b)).abs()).fold(0.0, f64::max) / scale;
            eprintln!("2 x {elements}: {what} deviation {dev:.2e} of max");
            assert!(dev <= 1e-9, "2 x {elements}: {what} deviates by {dev:.2e} of its maximum");
        }
    }
}
