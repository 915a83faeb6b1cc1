//! Scaling of the saddle-point system (issue 18; Bottasso, Dopico & Trainelli 2008): the iteration
//! matrix [K̂ Bᵀ; B 0], K̂ = M/(βΔt²) + γ C/(βΔt) + K, has a border of order one against a K̂ of order
//! Δt⁻², so its condition number grows as Δt⁻⁴ unscaled. The step scales the border by cs, the mean
//! |diagonal| of K̂ (`System::residual`), and the multipliers by 1/cs, which keeps it O(1); the Newton
//! stopping rule reads the unscaled increments and residuals. Exact Newton iterates do not change.

use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use flexblade::scene::{Inputs, Scene, SceneConfig};

/// 2-norm condition number from the singular values.
fn cond(m: &Mat<f64>) -> f64 {
    let s = m.singular_values().expect("SVD");
    let (hi, lo) = s.iter().fold((0.0_f64, f64::INFINITY), |(h, l), &v| (h.max(v), l.min(v)));
    hi / lo
}

/// The condition number of the unscaled matrix U = D⁻¹ S D⁻¹ (D = diag(I, cs I), S the scaled one):
/// ‖U‖ ‖D S⁻¹ D‖. Its own SVD would lose σ_min to round-off once the ratio passes 1e16, while S⁻¹,
/// from a matrix conditioned to about 1e7, keeps its digits.
fn unscaled_cond(m: &Mat<f64>, nd: usize, cs: f64) -> f64 {
    let d = |i: usize| if i >= nd { cs } else { 1.0 };
    let u = Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] / (d(i) * d(j)));
    let inv = m.partial_piv_lu().inverse();
    let w = Mat::from_fn(m.nrows(), m.ncols(), |i, j| inv[(i, j)] * d(i) * d(j));
    let top = |x: &Mat<f64>| x.singular_values().expect("SVD").into_iter().fold(0.0_f64, f64::max);
    top(&u) * top(&w)
}

pub const STEPS: [f64; 10] = [0.02, 0.01, 5e-3, 2.5e-3, 1.25e-3, 6.25e-4, 3.125e-4, 1.25e-4, 6.25e-5, 3.125e-5];

/// (Δt, unscaled, scaled) condition numbers at the loaded, spinning Section 5 state at 12 s.
pub fn conditions(cfg: &SceneConfig) -> Vec<(f64, f64, f64)> {
    let mut s = Scene::new(cfg).unwrap();
    for _ in 0..600 {
        s.advance(0.02, &Inputs::default()).unwrap();
    }
    let nd = s.system().model.n_dof();
    STEPS
        .iter()
        .map(|&dt| {
            let (m, cs) = s.iteration_matrix(dt);
            (dt, unscaled_cond(&m, nd, cs), cond(&m))
        })
        .collect()
}

/// Unscaled, the condition number grows as Δt⁻⁴ (the log-log slope between the two finest steps
/// within 3.5-4.5); scaled, it levels off: the slope there within ±0.1, and over the whole range from
/// Δt = 0.02 to 3.125e-5 s it grows by at most 20 times (while K still counts against M/(βΔt²) at the
/// coarse end), for the default reduced model (dense K̂) and the full FE model (sparse K̂).
/// Measured, fixed-fixed: unscaled 1.7e17 -> 1.1e28, scaled 4.9e6 -> 5.2e7 (level from 1e-3 s on).
/// The scaled level is the model's own, its rotations' and translations' different units in M and K,
/// which a diagonal scaling of the coordinates would take out; it does not grow with 1/Δt.
#[test]
fn the_scaled_iteration_matrix_stays_conditioned_as_the_step_shrinks() {
    for (name, cfg) in [("fixed-fixed 3 + 12", SceneConfig::default()), ("full FE", SceneConfig::full_fe())] {
        let c = conditions(&cfg);
        for (dt, u, sc) in &c {
            eprintln!("{name}: dt {dt:.3e}: unscaled {u:.3e}, scaled {sc:.3e}");
        }
        let n = c.len();
        let slope = (c[n - 1].1 / c[n - 2].1).ln() / (c[n - 2].0 / c[n - 1].0).ln();
        assert!((3.5..=4.5).contains(&slope), "{name}: unscaled condition number grows as Δt^-{slope:.2} at the finest steps");
        let scaled_slope = (c[n - 1].2 / c[n - 2].2).ln() / (c[n - 2].0 / c[n - 1].0).ln();
        assert!(scaled_slope.abs() <= 0.1, "{name}: the scaled condition number still grows as Δt^-{scaled_slope:.2}");
        let worst = c.iter().map(|x| x.2 / c[0].2).fold(0.0, f64::max);
        assert!(worst <= 20.0, "{name}: the scaled condition number grows by {worst:.2e} from Δt = 0.02 s");
    }
}
