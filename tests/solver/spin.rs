//! A freely spinning blade keeps its angular momentum: on the hinge, with no load, no damping and no
//! gravity, nothing exerts a moment about x̄1, so H1 is conserved exactly (a conservation law, for any
//! substructuring and any numerical damping that only acts on the elastic vibration).

use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};

fn spin_h1_drift(cfg: SceneConfig) -> f64 {
    let mut s = Scene::new(&cfg).unwrap();
    let h0 = s.outputs().angular_momentum;
    let mut worst: f64 = 0.0;
    for _ in 0..1500 {
        s.advance(0.02, &Inputs::default()).unwrap();
        worst = worst.max((s.outputs().angular_momentum / h0 - 1.0).abs());
    }
    worst
}

#[test]
fn a_freely_spinning_blade_keeps_its_angular_momentum() {
    // 30 s at 1.6 rad/s, α = 0.08, Δt = 0.02 s: the blade starts unstretched and vibrates axially
    // and in flap while the numerical damping removes that vibration; H1 must not move. The tolerance,
    // 1e-4, is what a start from an unstretched blade leaves through the Newton tolerance; before the
    // origin prediction kept a_c in moving components, two substructures lost 5.6 % (3.7e-5 per step).
    for (name, cfg) in [
        ("one full substructure", SceneConfig { substructures: 1, elements: 20, ..SceneConfig::full_fe() }),
        ("two full substructures", SceneConfig::full_fe()),
        ("four full substructures", SceneConfig { substructures: 4, elements: 5, ..SceneConfig::full_fe() }),
        ("fixed-fixed 3+12", SceneConfig::default()),
        ("fixed-free 9+12", SceneConfig { reduction: Reduction::FixedFree, ..SceneConfig::default() }),
    ] {
        let cfg = SceneConfig { scene_load: false, rotor_speed0: 1.6, ..cfg };
        let drift = spin_h1_drift(cfg);
        eprintln!("{name}: largest relative change of H1 over 30 s {drift:.2e}");
        assert!(drift < 1e-4, "{name}: H1 changed by {drift:.3e}");
    }
}
