//! Linear static tip displacement of the non-rotating blade under a fixed-frame point force, from
//! the assembled model: Zᵀ Ke Z q = Zᵀ f, y = Z q, with Z the null space of the constraint gradient.
//! This is the independent value the fmpy input test compares the FMU's damped transient with.
//!
//! `cargo run --release --example static_tip -- root_joint=2 load_radius=29.12 fx=1000 fy=0 fz=0`
//! prints `ux uy uz` (m, fixed frame) on its last line.

use faer::Mat;
use faer::linalg::solvers::Solve;
use flexblade::analysis::{constraint_jacobian, null_space};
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
    let sys = scene.system();
    let model = &sys.model;
    let st = scene.state();
    let n = model.n_dof();
    let z = null_space(&constraint_jacobian(model, &st.frames, &st.z, st.psi, st.pitch));
    let mut k = Mat::<f64>::zeros(n, n);
    for (i, b) in model.bodies.iter().enumerate() {
        let off = model.offsets[i];
        b.ke.for_each(|r, c, v| k[(off + r, off + c)] += v);
    }
    // Consistent nodal load of the point force (frames are aligned with the fixed frame at t = 0).
    let lp = &sys.load_point;
    let mut fv = Mat::<f64>::zeros(n, 1);
    let mut g = vec![0.0; model.bodies[lp.body].n];
    lp.observer.add_transpose(&[f[0], f[1], f[2], 0.0, 0.0, 0.0], &mut g);
    let rt = st.frames[lp.body].r.transpose();
    assert!((rt - nalgebra::Matrix3::identity()).norm() < 1e-12, "azimuth0 must be 0 here");
    for (j, v) in g.iter().enumerate() {
        fv[(model.offsets[lp.body] + j, 0)] = *v;
    }
    let kr = z.transpose() * &k * &z;
    let fr = z.transpose() * &fv;
    let q = kr.partial_piv_lu().solve(&fr);
    let y = &z * &q;
    let last = model.bodies.len() - 1;
    let tip = model.offsets[last] + model.bodies[last].n - 6;
    println!("{:.12e} {:.12e} {:.12e}", y[(tip, 0)], y[(tip + 1, 0)], y[(tip + 2, 0)]);
}
