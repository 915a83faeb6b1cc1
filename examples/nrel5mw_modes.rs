//! Prints the fixed-base frequencies of the NREL 5-MW blade (BeamDyn files) at rest and at 12.1 rpm on
//! its 1.5 m hub: `cargo run --release --example nrel5mw_modes`.
use flexblade::scene::{BladeSource, RootJoint, Scene, SceneConfig};
fn main() {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat");
    for hub in [0.0, 1.5] {
        let cfg = SceneConfig { blade: BladeSource::File(p.clone()), root_joint: RootJoint::Clamped, substructures: 4, elements: 12, scene_load: false, hub_radius: hub, ..SceneConfig::default() };
        let s = Scene::new(&cfg).unwrap();
        for om in [0.0, 12.1 * std::f64::consts::PI / 30.0] {
            let (f, _) = s.fixed_base_modes(om).unwrap();
            let hz: Vec<String> = f.iter().take(5).map(|w| format!("{:.4}", w / (2.0 * std::f64::consts::PI))).collect();
            println!("hub {hub} m, Omega {om:.4} rad/s: {} Hz", hz.join(", "));
        }
    }
}
