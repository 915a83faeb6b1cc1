//! Where a reduced model's constant modes hold: an estimate of its fixed-base frequency error at a
//! rotor speed other than the one its modes were built at (`modes_omega`, Eq. 56).
//!
//! The reduced model is a Rayleigh-Ritz projection of the FE model (y = A w), so its eigenvalues lie
//! above the FE model's, by about what the basis misses of each mode's interior response. For a
//! reduced fixed-base mode (λ, w) at speed Ω and each reduced substructure, the FE interior residual
//! r = [(K(Ω) − λ M) A w]_I (I: the DOF the substructure is not joined at, where no constraint force
//! acts) gives one step of the static-dynamic correction of the interior DOF, (K_II − λ M_II) δy_I =
//! −r, taken in the M-orthogonal complement of the kept fixed-interface modes Φ (the truncated
//! modes, which lie above the modes judged; the kept ones the basis holds already), and the
//! eigenvalue's
//!   λ_FE ≈ λ − Σ_substructures rᵀ δy_I   (w M-normalized),
//! the classic a-posteriori estimate of component mode synthesis (e.g. Craig & Kurdila, Fundamentals
//! of Structural Dynamics, 2006, Sec. 19.5). Cheap: per mode and substructure one dense solve of the
//! FE substructure's size, no FE eigenproblem.
//!
//! A fixed-free substructure's error lies at its joined interface, where the constraint forces act
//! and the residual is not known (issue 18's soft-torsion blade at 12 rad/s: the fixed-free 9 + 12
//! model's first flap frequency 4.5 % high, 13.80 against 13.17 rad/s, the estimate 1e-4). A model
//! with a fixed-free substructure is judged instead against the full FE model's own fixed-base
//! modes, exactly, at the cost of one FE eigenproblem per speed judged.

use crate::assembly::{HubPose, Model};
use crate::frame::Frame;
use crate::substructure::Substructure;
use faer::Mat;
use faer::linalg::solvers::Solve;

/// One reduced substructure's FE matrices and basis, for the residual.
#[derive(Debug, Clone)]
struct Body {
    /// Index of the substructure in the model.
    k: usize,
    fe: Substructure,
    a: Mat<f64>,
    /// FE DOF where no constraint force acts.
    interior: Vec<usize>,
    /// The kept fixed-interface modes on those DOF (columns).
    kept: Mat<f64>,
    /// The mass's interior rows (all columns), its interior block and M_II Φ: constant, so formed once.
    m_rows: Mat<f64>,
    m_ii: Mat<f64>,
    m_phi: Mat<f64>,
}

/// The estimator of a model's reduced substructures.
#[derive(Debug, Clone)]
pub struct SpeedCheck {
    bodies: Vec<Body>,
    /// How many of the lowest flexible fixed-base modes are judged.
    pub modes: usize,
    /// The full FE model on the same substructures and joints, when the error is judged exactly (a
    /// fixed-free substructure, whose error the interior residual does not see).
    full: Option<Model>,
}

impl SpeedCheck {
    /// From the FE substructures `fe` (inner to outer, before reduction) and the model whose reduced
    /// bodies carry their bases; None when no substructure is reduced. With `exact` (a fixed-free
    /// substructure), the error is the full FE model's modal analysis against the reduced one's.
    pub fn new(fe: &[Substructure], model: &Model, modes: usize, exact: bool) -> Option<SpeedCheck> {
        if !model.bodies.iter().any(|b| b.basis.is_some()) {
            return None;
        }
        let nb = model.bodies.len();
        // Judged exactly, the interior residual's matrices are not needed.
        let bodies: Vec<Body> = model
            .bodies
            .iter()
            .enumerate()
            .filter(|_| !exact)
            .filter_map(|(k, b)| {
                let basis = b.basis.as_ref()?;
                let nodes = fe[k].n / 6;
                let joined = super::joined_dofs(nodes, k + 1 == nb);
                let interior: Vec<usize> = (0..fe[k].n).filter(|i| !joined.contains(i)).collect();
                let nb = basis.boundary.len();
                let kept = Mat::from_fn(interior.len(), basis.a.ncols() - nb, |i, j| basis.a[(interior[i], nb + j)]);
                let m = fe[k].mass.to_dense();
                let m_rows = Mat::from_fn(interior.len(), fe[k].n, |i, j| m[(interior[i], j)]);
                let m_ii = Mat::from_fn(interior.len(), interior.len(), |i, j| m_rows[(i, interior[j])]);
                let m_phi = &m_ii * &kept;
                Some(Body { k, fe: fe[k].clone(), a: basis.a.clone(), interior, kept, m_rows, m_ii, m_phi })
            })
            .collect();
        let full = exact.then(|| Model::new(fe.to_vec(), model.rows.clone()));
        Some(SpeedCheck { bodies, modes, full })
    }

    /// Whether the error is computed against the full FE model rather than estimated.
    pub fn is_exact(&self) -> bool {
        self.full.is_some()
    }

    /// The largest relative frequency error (ω_reduced / ω_FE − 1, estimated) of the lowest `modes`
    /// flexible fixed-base modes of `model` at rotor speed Ω and of those below 3 Ω (at most 12), with
    /// the frames of the undeformed model.
    pub fn error_at(&self, model: &Model, frames: &[Frame], hub: &HubPose, omega: f64, geometric_stiffness: bool) -> Result<f64, String> {
        let (freqs, shapes) = crate::analysis::fixed_base_modes(model, frames, hub, omega, geometric_stiffness)?;
        // Skip rigid-body modes (a hinge's rotation): below 1e-6 of the highest frequency kept.
        let top = freqs.iter().copied().fold(0.0, f64::max);
        // The `modes` lowest flexible ones, and those below 3 Ω (the rotor's 3P harmonic, where a
        // turbine excites its blades) up to `MOST`: a blade whose torsion modes lie low has its flap
        // modes above the lowest few (issue 18's blade with G J = 1e5 at 12 rad/s: four torsion modes
        // below the first flap mode, whose frequency the default model put 0.7 % high, the tenth 7 %).
        const MOST: usize = 12;
        let flexible: Vec<usize> = (0..freqs.len()).filter(|&j| freqs[j] > 1e-6 * top).enumerate().take_while(|&(rank, j)| rank < self.modes || (freqs[j] <= 3.0 * omega.abs() && rank < MOST)).map(|(_, j)| j).collect();
        if let Some(full) = &self.full {
            // Rayleigh-Ritz: the reduced model's j-th eigenvalue lies above the FE model's j-th.
            let (fe, _) = crate::analysis::fixed_base_modes(full, frames, hub, omega, geometric_stiffness)?;
            return Ok(flexible.iter().map(|&j| if fe[j] > 0.0 { (freqs[j] / fe[j] - 1.0).clamp(0.0, 1.0) } else { 1.0 }).fold(0.0, f64::max));
        }
        // The stiffness's interior rows at this speed, once per body for all the modes judged.
        let k_rows: Vec<Mat<f64>> = self
            .bodies
            .iter()
            .map(|b| {
                let k = super::mode_stiffness(&b.fe, omega, geometric_stiffness);
                Mat::from_fn(b.interior.len(), b.fe.n, |i, j| k[(b.interior[i], j)])
            })
            .collect();
        let mut worst: f64 = 0.0;
        for &j in &flexible {
            let lambda = freqs[j] * freqs[j];
            let mut drop = 0.0;
            for (b, k_rows) in self.bodies.iter().zip(&k_rows) {
                let off = model.offsets[b.k];
                let w = Mat::from_fn(b.a.ncols(), 1, |i, _| shapes[(off + i, j)]);
                let y = &b.a * &w;
                // The interior residual r = [(K − λ M) y]_I.
                let r_i = k_rows * &y - &b.m_rows * &y * faer::Scale(lambda);
                // The correction in the M-orthogonal complement of the kept modes (the truncated
                // ones, which lie above the modes judged): [K_II − λ M_II, M_II Φ; Φᵀ M_II, 0].
                let (ni, nk) = (b.interior.len(), b.kept.ncols());
                let kd = Mat::from_fn(ni + nk, ni + nk, |p, q| match (p < ni, q < ni) {
                    (true, true) => k_rows[(p, b.interior[q])] - lambda * b.m_ii[(p, q)],
                    (true, false) => b.m_phi[(p, q - ni)],
                    (false, true) => b.m_phi[(q, p - ni)],
                    (false, false) => 0.0,
                });
                let r = Mat::from_fn(ni + nk, 1, |i, _| if i < ni { r_i[(i, 0)] } else { 0.0 });
                let c = kd.partial_piv_lu().solve(&r);
                drop += (0..ni).map(|i| r[(i, 0)] * c[(i, 0)]).sum::<f64>();
            }
            // ω = √λ: δω/ω = δλ / 2λ. A correction of λ itself or more (λ_FE ≤ 0) means the mode lies
            // above an interior mode the basis leaves out, which the estimate does not hold: reported
            // as 100 %, the basis misses a mode there.
            let lambda_fe = lambda - drop;
            worst = worst.max(if lambda_fe > 0.0 { ((lambda / lambda_fe).sqrt() - 1.0).min(1.0) } else { 1.0 });
        }
        Ok(worst)
    }
}
