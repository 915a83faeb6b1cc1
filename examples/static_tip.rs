//! Linear static tip displacement of the non-rotating blade under a fixed-frame point force, from
//! the assembled model: Zᵀ Ke Z q = Zᵀ f, y = Z q, with Z the null space of the constraint gradient.
//! This is the independent value the fmpy input test compares the FMU's damped transient with.
//!
//! `cargo run --release --example static_tip -- root_joint=2 load_radius=29.12 fx=1000 fy=0 fz=0`
//! prints `ux uy uz` (m, fixed frame) on its last line.

use flexblade::scene::{RootJoint, Scene, SceneConfig};

fn main() {
    let mut cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, ..SceneConfig::full_fe() };
    let mut f = [0.0; 3];
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').expect("key=value");
        let x: f64 = v.parse().expect("a number");
        match k {
            "root_joint" => cfg.root_joint = RootJoint::from_code(x as i64).expect("root joint"),
            "load_radius" => cfg.load_radius = x,
            "substructures" => cfg.substructures = x as usize,
            "elements" => cfg.elements = x as usize,
            "fx" => f[0] = x,
            "fy" => f[1] = x,
            "fz" => f[2] = x,
            _ => panic!("unknown key {k}"),
        }
    }
    let scene = Scene::new(&cfg).expect("scene");
    let u = scene.linear_static_tip(f).expect("linear static tip");
    println!("{:.12e} {:.12e} {:.12e}", u[0], u[1], u[2]);
}
