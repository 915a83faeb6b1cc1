//! Invalid configurations are rejected before the first step with an error naming the parameter,
//! and a diverging step is reported with its time and reason while the scene stays as it was.

use flexblade::SolverError;
use flexblade::scene::{BladeSource, Inputs, Scene, SceneConfig, SceneLoad};

fn rejected(cfg: SceneConfig, name: &str) {
    match Scene::new(&cfg) {
        Ok(_) => panic!("configuration with bad '{name}' was accepted"),
        Err(SolverError::Parameter { name: n, reason }) => {
            assert_eq!(n, name, "wrong parameter named ({reason})");
            assert!(!reason.is_empty());
        }
        Err(e) => panic!("expected a parameter error for '{name}', got {e}"),
    }
}

#[test]
fn out_of_range_parameters_are_named() {
    let d = SceneConfig::default;
    rejected(SceneConfig { elements: 0, ..d() }, "elements");
    rejected(SceneConfig { substructures: 0, ..d() }, "substructures");
    rejected(SceneConfig { alpha: -0.01, ..d() }, "alpha");
    rejected(SceneConfig { alpha: 0.51, ..d() }, "alpha");
    rejected(SceneConfig { alpha: f64::NAN, ..d() }, "alpha");
    rejected(SceneConfig { dt: 0.0, ..d() }, "dt");
    rejected(SceneConfig { dt: -0.02, ..d() }, "dt");
    rejected(SceneConfig { load_radius: 44.9, ..d() }, "load_radius");
    rejected(SceneConfig { load_radius: -1.0, ..d() }, "load_radius");
    rejected(SceneConfig { load: SceneLoad { t2: 10.0, ..SceneLoad::default() }, ..d() }, "t2");
    rejected(SceneConfig { load: SceneLoad { p: 1.5, ..SceneLoad::default() }, ..d() }, "p");
    rejected(SceneConfig { load: SceneLoad { p: -0.1, ..SceneLoad::default() }, ..d() }, "p");
    rejected(SceneConfig { damping_ratio: 1.0, ..d() }, "damping_ratio");
    rejected(SceneConfig { newton_tol: 0.0, ..d() }, "newton_tol");
    rejected(SceneConfig { max_iterations: 0, ..d() }, "max_iterations");
    rejected(SceneConfig { frame_update_tol: -1.0, ..d() }, "frame_update_tol");
}

#[test]
fn malformed_blade_tables_are_rejected_with_their_location() {
    let text = "r_m,area_m2,i1_m4,i2_m4,k_m4,twist_deg,e_pa,g_pa,rho_kgm3\n0,1,1,1,1,0,1,1,1\n2,1,oops,1,1,0,1,1,1\n";
    let cfg = SceneConfig { blade: BladeSource::Text { name: "bad.csv".into(), text: text.into() }, ..SceneConfig::default() };
    match Scene::new(&cfg) {
        Err(SolverError::Blade(m)) => assert!(m.contains("bad.csv:3: column 3 (i1_m4)"), "{m}"),
        other => panic!("expected a blade error, got {other:?}"),
    }
    let cfg = SceneConfig { blade: BladeSource::File("/nonexistent/blade.csv".into()), ..SceneConfig::default() };
    assert!(matches!(Scene::new(&cfg), Err(SolverError::Blade(m)) if m.contains("/nonexistent/blade.csv")));
}

#[test]
fn a_diverging_step_is_an_error_and_leaves_the_scene_unchanged() {
    // A 1e12 N flap load cannot be followed by a linear substructure in one 0.02 s step: Newton
    // fails, the retries with smaller substeps fail, and the error carries the time.
    let mut scene = Scene::new(&SceneConfig { max_iterations: 8, ..SceneConfig::full_fe() }).unwrap();
    for _ in 0..5 {
        scene.advance(0.02, &Inputs::default()).unwrap();
    }
    let before = scene.state_vector();
    let out_before = scene.outputs();
    let err = scene.advance(0.02, &Inputs { f_ext: [1e12, 0.0, 0.0], ..Inputs::default() }).unwrap_err();
    match &err {
        SolverError::Step { time, reason } => {
            assert!(*time > 0.1 && *time <= 0.12 + 1e-9, "time {time}");
            // The reason is the whole step's, and says that the halvings failed too (it named only the
            // last 16th of the step, whose stalled Newton said little).
            assert!((*time - 0.12).abs() < 1e-9, "the failure of the step as asked, at its end: {time}");
            assert!(reason.contains("retried in halves down to 1/16 of the step") && reason.contains("failed too"), "{reason}");
        }
        e => panic!("expected a step error, got {e}"),
    }
    assert_eq!(scene.state_vector(), before, "the state changed on a failed step");
    assert_eq!(scene.outputs(), out_before);
    // Non-finite inputs are rejected before stepping.
    assert!(matches!(scene.advance(0.02, &Inputs { root_torque: f64::NAN, ..Inputs::default() }), Err(SolverError::Parameter { .. })));
    assert!(matches!(scene.advance(-1.0, &Inputs::default()), Err(SolverError::Parameter { .. })));
    // And it continues normally afterwards.
    scene.advance(0.02, &Inputs::default()).unwrap();
    assert!(scene.outputs().tip.iter().all(|v| v.is_finite()));
}

#[test]
fn a_saved_state_restores_into_a_fresh_scene_bit_for_bit() {
    for cfg in [SceneConfig::full_fe(), SceneConfig::default()] {
    let mut a = Scene::new(&cfg).unwrap();
    for _ in 0..20 {
        a.advance(0.02, &Inputs::default()).unwrap();
    }
    let mut b = Scene::new(&cfg).unwrap();
    b.set_state_vector(&a.state_vector()).unwrap();
    for _ in 0..20 {
        a.advance(0.02, &Inputs::default()).unwrap();
        b.advance(0.02, &Inputs::default()).unwrap();
    }
    assert_eq!(a.outputs(), b.outputs());
    assert!(b.set_state_vector(&[1.0, 2.0]).is_err());
    }
}
