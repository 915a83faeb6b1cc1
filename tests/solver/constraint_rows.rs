//! The constraint rows (Eqs. 16-19) against their own definition: the value-only evaluation that the
//! constraint checks and the joint closing use equals the value of the full evaluation, and the
//! gradients B agree with central differences of the values.

use flexblade::analysis::constraint_jacobian;
use flexblade::assembly::Row;
use flexblade::scene::{Inputs, Reduction, RootJoint, Scene, SceneConfig};

/// A Section 5 scene advanced to t = 12 s (loaded, rotating, deflected), for a root joint, model and
/// hub radius (the hinge's root rows then carry the arm).
fn loaded_scene(root_joint: RootJoint, reduction: Reduction, hub_radius: f64) -> Scene {
    let cfg = SceneConfig { root_joint, reduction, hub_radius, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    // The prescribed rotor speed (root joint 3) and a pitch ramp up over the first 10 s.
    for k in 0..600 {
        let ramp = ((k + 1) as f64 / 500.0).min(1.0);
        s.advance(0.02, &Inputs { rotor_speed_in: 1.6 * ramp, pitch: 0.05 * ramp, ..Inputs::default() }).unwrap();
    }
    s
}

#[test]
fn value_only_rows_equal_the_full_evaluation_and_gradients_match_differences() {
    for (root_joint, hub_radius) in [(RootJoint::Hinge, 0.0), (RootJoint::Hinge, 1.5), (RootJoint::Clamped, 0.0), (RootJoint::PrescribedSpeed, 0.0)] {
        for reduction in [Reduction::Full, Reduction::FixedFixed] {
            let scene = loaded_scene(root_joint, reduction, hub_radius);
            let (model, st) = (&scene.system().model, scene.state());
            let hub = st.hub_pose();
            let ends = model.ends(&st.z, &st.frames);
            let value = |z: &[f64], i: usize| model.row_value_at(i, &st.frames, &model.ends(z, &st.frames), &hub);
            let b = constraint_jacobian(model, &st.frames, &st.z, &hub);
            // The rotation rows' gradients take the spin of the rotated vectors, exact at φ = 0 and
            // within O(|φ|) otherwise (`Model::eval_row_at`); |φ| is read from the joined nodes.
            let phi = (0..model.bodies.len())
                .flat_map(|k| [false, true].map(|at_b| model.node_values(flexblade::assembly::End { body: k, at_b }, &st.z).phi.norm()))
                .fold(0.0, f64::max);
            assert!(phi > 1e-3, "the scene should turn the nodes against their frames ({phi})");
            for i in 0..model.n_constraints() {
                let full = model.eval_row_at(i, &st.frames, &ends, &hub).value;
                assert_eq!(model.row_value_at(i, &st.frames, &ends, &hub).to_bits(), full.to_bits(), "row {i}: value-only evaluation differs");
                let h = 1e-6;
                let norm = (0..model.n_dof()).map(|j| b[(i, j)].abs()).fold(0.0, f64::max);
                // Exact for the rows that hold positions alone; the hinge's root rows with a hub arm
                // turn the arm with the root node as the rotation rows turn their vectors.
                let exact = match model.rows[i] {
                    Row::Position { .. } => true,
                    Row::RootOnHub { arm, spinning, .. } => spinning || arm == 0.0,
                    Row::Orientation { .. } => false,
                };
                let tol = if exact { 1e-6 } else { 2.0 * phi + 1e-6 };
                for j in 0..model.n_dof() {
                    let (mut zp, mut zm) = (st.z.clone(), st.z.clone());
                    zp[j] += h;
                    zm[j] -= h;
                    let fd = (value(&zp, i) - value(&zm, i)) / (2.0 * h);
                    assert!((fd - b[(i, j)]).abs() <= tol * norm, "{root_joint:?} {reduction:?} row {i}, coordinate {j}: B {} against the difference {fd} (tolerance {tol:e} of {norm:e})", b[(i, j)]);
                }
            }
        }
    }
}
