//! Loads from an aerodynamic code: point forces at the `load_stations` radii (`Inputs::f_station`).
//!
//! Reference, independent of the station code: the linear static tip displacement of the clamped,
//! non-rotating blade under each station force alone, computed as in `examples/static_tip.rs`
//! (Zᵀ Ke Z q = Zᵀ f with the force applied as the scene's single `load_radius` point load), summed
//! over the stations (superposition). The damped transient of the blade under all station forces at
//! once must settle on that sum.

use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
use nalgebra::Vector3;

fn clamped() -> SceneConfig {
    SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, damping_ratio: 0.1, damping_omega: 4.65, ..SceneConfig::full_fe() }
}

/// Linear static tip displacement (fixed frame) under force `f` at radius `r`, through the scene's
/// `load_radius` point load (not the station code).
fn static_tip(r: f64, f: [f64; 3]) -> Vector3<f64> {
    Scene::new(&SceneConfig { load_radius: r, ..clamped() }).unwrap().linear_static_tip(f).unwrap()
}

#[test]
fn station_forces_reach_the_superposed_static_deflection() {
    let length = Scene::new(&clamped()).unwrap().blade().length();
    // One station inside each substructure, one on their interface (two substructures), one at the tip.
    let radii = [0.3 * length, 0.5 * length, 0.8 * length, length];
    // Small enough for the linear reference: flap and edge bending couple geometrically at large
    // deflection (at 10 times these flapwise forces the edgewise tip moves 1.5 % off the linear sum).
    let forces = [[40.0, -3000.0, 0.0], [-20.0, 5000.0, 100.0], [60.0, 0.0, -200.0], [30.0, 2000.0, 0.0]];
    let text = radii.iter().map(|r| format!("{r}")).collect::<Vec<_>>().join(", ");
    let mut scene = Scene::new(&SceneConfig { load_stations: text, ..clamped() }).unwrap();
    let tip0 = Vector3::from(scene.outputs().tip);
    let mut inputs = Inputs::default();
    inputs.f_station[..4].copy_from_slice(&forces);
    // 30 s: the first mode (4.65 rad/s, 10 % damping) has decayed by exp(-0.1 * 4.65 * 30) ~ 1e-6.
    scene.advance(30.0, &inputs).unwrap();
    let deflection = Vector3::from(scene.outputs().tip) - tip0;
    let expected: Vector3<f64> = radii.iter().zip(forces.iter()).map(|(r, f)| static_tip(*r, *f)).sum();
    // Flapwise and edgewise each within 0.1 % (the blade is far stiffer edgewise: x2 moves ~1e-3 as much).
    for c in 0..2 {
        assert!(expected[c].abs() > 1e-5, "{expected}");
        assert!((deflection[c] - expected[c]).abs() <= 1e-3 * expected[c].abs(), "component {c}: {deflection} vs {expected}");
    }
    // work.external counts the station forces (the only loads): forces held from t = 0 on a linear
    // blade come to rest having done twice the strain energy (half went into damping).
    let o = scene.outputs();
    assert!(o.strain_energy > 0.0 && (o.external_work - 2.0 * o.strain_energy).abs() <= 1e-3 * o.external_work, "{o:?}");
}

#[test]
fn bad_load_stations_name_the_parameter() {
    let length = Scene::new(&clamped()).unwrap().blade().length();
    let many = (1..=33).map(|i| format!("{}", i as f64)).collect::<Vec<_>>().join(" ");
    for (text, why) in [
        (format!("10, {}", length + 1.0), "off the blade"),
        ("-1".to_string(), "off the blade"),
        ("10 5".to_string(), "strictly increasing"),
        ("10 10".to_string(), "strictly increasing"),
        (many, "at most 32"),
        ("10, ten".to_string(), "not a number"),
    ] {
        let e = Scene::new(&SceneConfig { load_stations: text.clone(), ..clamped() }).unwrap_err().to_string();
        assert!(e.contains("load_stations") && e.contains(why), "{text}: {e}");
    }
    // Comma and space separated alike, blank = none.
    assert_eq!(Scene::new(&SceneConfig { load_stations: "5 10,20".into(), ..clamped() }).unwrap().system().stations.len(), 3);
    assert_eq!(Scene::new(&SceneConfig { load_stations: "  ".into(), ..clamped() }).unwrap().system().stations.len(), 0);
}

#[test]
fn a_force_at_an_unused_station_is_an_error() {
    let mut scene = Scene::new(&SceneConfig { load_stations: "10, 20".into(), ..clamped() }).unwrap();
    let mut inputs = Inputs::default();
    inputs.f_station[2][1] = 1.0;
    let e = scene.advance(0.1, &inputs).unwrap_err().to_string();
    assert!(e.contains("F_station[3].x2") && e.contains("2 station"), "{e}");
    assert_eq!(scene.time(), 0.0);
    inputs.f_station[2][1] = 0.0;
    inputs.f_station[1][0] = f64::NAN;
    assert!(scene.advance(0.1, &inputs).unwrap_err().to_string().contains("F_station[2].x1"));
}
