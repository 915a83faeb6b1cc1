//! Component mode synthesis (Section 3): constraint modes plus truncated fixed-interface normal
//! modes, kept constant over the run, with every matrix and inertia integral projected once.

pub mod nodal;
pub mod speed;

use crate::modal;
use crate::profile::ProfileMatrix;
use crate::substructure::{Observer, Substructure};
use faer::linalg::solvers::Solve;
use faer::Mat;
use nalgebra::Vector3;

/// Which DOF of a substructure are boundary DOF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Craig-Bampton fixed-fixed (Section 3.1): both end nodes, or only the inboard node of the
    /// outermost substructure, whose outer end is free.
    FixedFixed,
    /// Fixed-free (Section 3.2): the inboard node only; the first six columns of A are rigid-body modes.
    FixedFree,
}

/// How many fixed-interface normal modes to keep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModeSelection {
    /// The lowest n modes.
    Count(usize),
    /// Every interior mode (the basis is then a complete change of coordinates).
    All,
    /// The modes below a threshold circular frequency ω0 (Eq. 26), rad/s.
    Cutoff(f64),
    /// The fewest modes whose truncation estimate (`truncation_estimates`) stays under a target.
    Auto(AutoSpec),
}

/// What `ModeSelection::Auto` needs to know about the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutoSpec {
    /// The estimate must stay at or below this: the `tolerance` parameter divided by the number of
    /// reduced substructures, whose truncation errors add.
    pub target: f64,
    /// The load band ω_L, rad/s: the highest load frequency or rotor speed of the scene.
    pub omega_load: f64,
    /// Position s3 of the scene's point load on this substructure, m, if it lies on it.
    pub load_s3: Option<f64>,
    /// Both end nodes are boundary DOF (fixed-fixed, not the outermost): the outputs the tolerance is
    /// about (tip x̄1 on the outermost substructure, root F1 at a boundary) then see only the dynamic
    /// part of the truncation error (`auto_count`; the outermost substructure is told apart by
    /// `basis_in_blade`'s `outermost`).
    pub joined_both_ends: bool,
    /// For a substructure joined at its inboard node only but not the outermost (fixed-free with
    /// substructures outboard of it): the distance from its outboard node B to the blade tip, m. Its
    /// node B is then interior, loaded by the outboard substructures through the joint
    /// (`interface_patterns`), and a static error in B's motion moves everything outboard of it:
    /// the tip x̄1 by Δu1(B) + tip_lever · Δφ2(B) (`auto_count`). None otherwise.
    pub tip_lever: Option<f64>,
}

/// Every fixed-interface mode below `AUTO_CUTOFF` · ω_L is kept whatever the estimate says: a mode
/// near the load band responds dynamically, which a static correction does not describe.
pub const AUTO_CUTOFF: f64 = 3.0;

/// What the auto selection found for one substructure.
#[derive(Debug, Clone, PartialEq)]
pub struct AutoReport {
    /// The load band ω_L, rad/s.
    pub omega_load: f64,
    /// Modes kept because they lie below AUTO_CUTOFF · ω_L.
    pub below_cutoff: usize,
    /// The estimate with the chosen count (the largest over the load patterns).
    pub estimate: f64,
    /// The estimate with one mode fewer (None when no fewer was possible).
    pub estimate_one_fewer: Option<f64>,
    /// The load pattern that sets the estimate.
    pub worst: &'static str,
    /// The output whose estimate that is: "tip x1" (the static tip residual of the outermost
    /// substructure, or the tip x̄1 that a fixed-free inner substructure's outboard node carries out)
    /// or "F1" (the inertia of the missing deflection, dynamic only).
    pub output: &'static str,
    /// For a tip estimate: the share of the whole clamped blade's
    /// static tip x̄1 under the worst pattern that the substructure's own elastic deflection makes up
    /// (`auto_count`), None otherwise.
    pub share: Option<f64>,
}

/// What a reduction asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReductionSpec {
    pub interface: Interface,
    pub modes: ModeSelection,
    /// Rotor speed Ωn at which the normal modes are computed, K = Ke + Kg(Ωn) + D([Ωn, 0, 0]) (Eq. 56).
    pub omega_n: f64,
    /// Include Kg in the mode stiffness.
    pub geometric_stiffness: bool,
    /// Leave out modes dominated by torsion (the paper's mode set had no torsional inertia).
    pub skip_torsion: bool,
}

/// The reduction basis of one substructure: y = A w (Eqs. 28-29).
#[derive(Debug, Clone, PartialEq)]
pub struct Basis {
    /// A, FE DOF × reduced DOF, in the FE ordering.
    pub a: Mat<f64>,
    /// The projection back from FE values, w = P y: M-orthogonal onto span(A), exact at the joined
    /// nodes (`interface_preserving_projector`).
    pub projector: Mat<f64>,
    /// Boundary FE DOF (the first reduced coordinates, in this order).
    pub boundary: Vec<usize>,
    /// Circular frequencies of the kept fixed-interface modes, rad/s.
    pub kept: Vec<f64>,
    /// Number of interior DOF (the most modes there are).
    pub interior: usize,
    /// Why this many modes, for `ModeSelection::Auto`.
    pub auto: Option<AutoReport>,
    /// The joined nodes' motions this basis cannot reproduce independently of its boundary DOF
    /// (`joined_conditions`): one entry per such direction, the FE DOF that dominates it (e.g. the
    /// twist "phi3" of node B of a fixed-free substructure whose kept modes leave torsion out).
    /// Empty for every fixed-fixed basis and for a fixed-free one whose modes move node B in all
    /// six directions.
    pub joined_deficient: Vec<usize>,
}

/// Boundary DOF of a substructure with `nodes` nodes.
pub fn boundary_dofs(interface: Interface, nodes: usize, outermost: bool) -> Vec<usize> {
    let mut b: Vec<usize> = (0..6).collect();
    if interface == Interface::FixedFixed && !outermost {
        b.extend(6 * (nodes - 1)..6 * nodes);
    }
    b
}

fn sub(a: &Mat<f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// Constraint modes V = −Ke,ee⁻¹ Ke,eb (Eq. 29), from the elastic stiffness alone so that they hold
/// the rigid-body motions exactly.
pub fn constraint_modes(ke: &Mat<f64>, boundary: &[usize], interior: &[usize]) -> Mat<f64> {
    let kee = sub(ke, interior, interior);
    let keb = sub(ke, interior, boundary);
    let lu = kee.partial_piv_lu();
    let mut v = lu.solve(&keb);
    v *= faer::Scale(-1.0);
    v
}

/// The mode stiffness of Eq. 56 on the FE DOF.
pub fn mode_stiffness(b: &Substructure, omega_n: f64, geometric_stiffness: bool) -> Mat<f64> {
    let w = Vector3::new(omega_n, 0.0, 0.0);
    let (d, s) = Substructure::centrifugal_softening_terms(&w);
    let kg = if geometric_stiffness { omega_n * omega_n } else { 0.0 };
    let mut k = b.ke.clone();
    k.set_lincomb(&[(1.0, &b.ke), (kg, &b.kg_unit), (d[0], &b.s_diag[0]), (d[1], &b.s_diag[1]), (d[2], &b.s_diag[2]), (s[0], &b.s_sym[0]), (s[1], &b.s_sym[1]), (s[2], &b.s_sym[2])]);
    k.to_dense()
}

/// The fixed-interface normal modes of an FE substructure (Eq. 26) with the Eq. 56 stiffness.
pub struct InteriorModes {
    pub boundary: Vec<usize>,
    pub interior: Vec<usize>,
    /// Circular frequencies, ascending, rad/s.
    pub freqs: Vec<f64>,
    /// Eigenvalues ω², the modal stiffnesses (the modes are Mee-orthonormal).
    pub lambda: Vec<f64>,
    /// Mode shapes on the interior DOF, one per column.
    pub phi: Mat<f64>,
    /// Modes eligible for keeping, ascending (all but the torsional ones with `skip_torsion`).
    pub candidates: Vec<usize>,
}

/// Computes the fixed-interface modes of `fe`.
pub fn interior_modes(fe: &Substructure, spec: &ReductionSpec, outermost: bool) -> Result<InteriorModes, String> {
    let n = fe.n;
    let nodes = n / 6;
    let boundary = boundary_dofs(spec.interface, nodes, outermost);
    let interior: Vec<usize> = (0..n).filter(|i| !boundary.contains(i)).collect();
    let m = fe.mass.to_dense();
    let k = mode_stiffness(fe, spec.omega_n, spec.geometric_stiffness);
    let (lambda, phi) = modal::generalized_eigen(&sub(&k, &interior, &interior), &sub(&m, &interior, &interior))?;
    let freqs: Vec<f64> = lambda.iter().map(|l| l.max(0.0).sqrt()).collect();
    let ne = interior.len();
    // Torsion modes: most of their modal mass on φ3.
    let torsional: Vec<bool> = (0..ne)
        .map(|j| {
            let mut tm = 0.0;
            for (a, &ia) in interior.iter().enumerate() {
                if ia % 6 != 5 {
                    continue;
                }
                for (b, &ib) in interior.iter().enumerate() {
                    if ib % 6 == 5 {
                        tm += phi[(a, j)] * m[(ia, ib)] * phi[(b, j)];
                    }
                }
            }
            tm > 0.5
        })
        .collect();
    let candidates: Vec<usize> = (0..ne).filter(|&j| !(spec.skip_torsion && torsional[j])).collect();
    Ok(InteriorModes { boundary, interior, freqs, lambda, phi, candidates })
}

/// The load patterns of the auto estimate, FE DOF of the substructure: the flapwise loads, those
/// along the frame's x1, which is the fixed x̄1 of the outputs the tolerance is about (tip x̄1 and root
/// F1) up to the deflection: the point load at `load_s3` along x1 when it lies on the substructure, and
/// M times the rigid-body fields of the frame's motion that load the blade flapwise, a translation
/// along x1 (an acceleration of the frame origin) and a rotation about x2 through node A (an angular
/// acceleration, the flapping of the frame). The other patterns are left out: edgewise loads (x2, the
/// rotor's own angular acceleration) reach the flapwise outputs only through the blade's flap-edge
/// coupling, and axial and torsional ones (x3, the centrifugal field x3 e3) not to first order, while
/// their static correction would need edgewise and axial fixed-interface modes (the first axial one is
/// at about 400 rad/s on the outer and 1300 rad/s on the inner substructure of the paper blade) at every
/// tolerance; and every mode kept makes the dense reduced step dearer (README, "The reduced models").
/// That the flapwise patterns suffice is checked on the Section 5 scene (tests/solver/cms_auto.rs).
pub fn load_patterns(fe: &Substructure, load_s3: Option<f64>) -> Vec<(&'static str, Vec<f64>)> {
    let n = fe.n;
    let nodes = n / 6;
    let mut out = Vec::new();
    if let Some(s3) = load_s3 {
        let o = fe.mesh.observer(s3);
        let mut f = vec![0.0; n];
        for &(i, v) in &o.rows[0] {
            f[i] += v;
        }
        out.push(("point load x1", f));
    }
    let m = fe.mass.to_dense();
    let field = |g: &dyn Fn(f64) -> [f64; 6]| -> Vec<f64> {
        let mut u = vec![0.0; n];
        for k in 0..nodes {
            let v = g(fe.mesh.node_s3(k));
            u[6 * k..6 * k + 6].copy_from_slice(&v);
        }
        (0..n).map(|i| (0..n).map(|j| m[(i, j)] * u[j]).sum()).collect()
    };
    // Rotation about x2 through node A: u = e2 × (0, 0, s3) = (s3, 0, 0), φ = e2.
    out.push(("translation x1", field(&|_| [1.0, 0.0, 0.0, 0.0, 0.0, 0.0])));
    out.push(("rotation x2", field(&|s| [s, 0.0, 0.0, 0.0, 1.0, 0.0])));
    out
}

/// The interface load patterns of a substructure joined at its inboard node only that has
/// substructures outboard of it (fixed-free, not the outermost): the joint at its outboard node B,
/// an interior node of the fixed-free basis, carries the outboard substructures' loads into it. The
/// blade being a cantilever chain, that joint load is their resultant (statics alone), whatever the
/// deflection, so for a static estimate it is a load on the substructure like any other. The flapwise
/// ones, as in `load_patterns`: a unit force along x1 and a unit moment about x2 at node B (the
/// outboard point load and the outboard inertia of a frame translation along x1 or rotation about
/// x2 reach B as such a force and, through their lever arm, such a moment).
pub fn interface_patterns(fe: &Substructure) -> Vec<(&'static str, Vec<f64>)> {
    let n = fe.n;
    let b = n - 6;
    let unit = |i: usize| -> Vec<f64> { (0..n).map(|j| if j == i { 1.0 } else { 0.0 }).collect() };
    vec![("interface force x1", unit(b)), ("interface moment x2", unit(b + 4))]
}

/// The truncation estimate of a load pattern f for every count k = 0..=candidates: the relative
/// static-correction residual of the modes left out, in the load's own work-conjugate measure,
///   r_k(f) = fₑᵀ (Kₑₑ⁻¹ − Σ_{j kept} φ_j φ_jᵀ / ω_j²) fₑ / fₑᵀ Kₑₑ⁻¹ fₑ = Σ_{j not kept} c_j² / ω_j² / Σ_j c_j² / ω_j²,
/// c_j = φ_jᵀ fₑ (the squared energy norm of the residual over that of the static response, which is
/// the relative error of the displacement conjugate to f: for a point load, of the load point's
/// displacement along it), times the dynamic amplification 1 / |1 − (ω_L / ω_next)²| of the lowest
/// mode left out. Kₑₑ is the Eq. 56 mode stiffness, whose inverse the complete mode set spans. With
/// `skip_torsion` the torsional modes are never candidates and are left out of the sums.
pub fn truncation_estimates(modes: &InteriorModes, f: &[f64], omega_load: f64) -> Vec<f64> {
    let cand = &modes.candidates;
    let w: Vec<f64> = cand
        .iter()
        .map(|&j| {
            let c: f64 = modes.interior.iter().enumerate().map(|(r, &ie)| modes.phi[(r, j)] * f[ie]).sum();
            c * c / modes.lambda[j]
        })
        .collect();
    let total: f64 = w.iter().sum();
    let mut out = Vec::with_capacity(cand.len() + 1);
    for k in 0..=cand.len() {
        if total <= 0.0 || k == cand.len() {
            out.push(0.0);
            continue;
        }
        let rest: f64 = w[k..].iter().sum();
        let next = modes.freqs[cand[k]];
        let amp = 1.0 / (1.0 - (omega_load / next).powi(2)).abs();
        out.push(rest / total * amp);
    }
    out
}

/// The whole clamped blade's static influence vector of the tip x̄1 displacement, per substructure
/// on its FE DOF: G = K⁻¹ e_tip for the blade assembled from `bodies` (FE substructures, inner to
/// outer, each with its Eq. 56 mode stiffness `mode_stiffness(b, omega_n, geometric_stiffness)`, the
/// joined nodes shared, the root node clamped), e_tip the unit x1 load at the last node. Since K is
/// symmetric, Gᵀ f is the blade's static tip x̄1 under any load f (Maxwell-Betti), one solve for every
/// load pattern. The frames are those of the blade at rest (every substructure's axes parallel), so
/// a joined node's DOF are the same numbers in both substructures. The clamp is the fixed base the
/// modes are computed for (Eq. 56); a hinge about x̄1 is free only in the rotor's own rotation, which
/// the flapwise patterns of `load_patterns` do not drive.
pub fn tip_influence(bodies: &[Substructure], omega_n: f64, geometric_stiffness: bool) -> Result<Vec<Vec<f64>>, String> {
    if bodies.is_empty() {
        return Err("the blade has no substructure".into());
    }
    // Node offset of each substructure in the blade (its inboard node is the previous one's outboard).
    let mut node0 = Vec::with_capacity(bodies.len());
    let mut nodes = 0usize;
    for b in bodies {
        if b.basis.is_some() || b.n % 6 != 0 || b.n < 12 {
            return Err("the tip influence needs FE substructures".into());
        }
        node0.push(nodes);
        nodes += b.n / 6 - 1;
    }
    let n = 6 * (nodes + 1);
    let mut k = Mat::<f64>::zeros(n, n);
    for (b, &n0) in bodies.iter().zip(&node0) {
        let kb = mode_stiffness(b, omega_n, geometric_stiffness);
        for i in 0..b.n {
            for j in 0..b.n {
                k[(6 * n0 + i, 6 * n0 + j)] += kb[(i, j)];
            }
        }
    }
    // Clamp the root node: solve on DOF 6.. only.
    let kc = Mat::from_fn(n - 6, n - 6, |i, j| k[(i + 6, j + 6)]);
    let e = Mat::from_fn(n - 6, 1, |i, _| if i + 6 == n - 6 { 1.0 } else { 0.0 });
    let g = kc.partial_piv_lu().solve(&e);
    if g.col(0).iter().any(|v| !v.is_finite()) {
        return Err("the clamped blade's stiffness is singular".into());
    }
    let at = |i: usize| if i < 6 { 0.0 } else { g[(i - 6, 0)] };
    Ok(bodies.iter().zip(&node0).map(|(b, &n0)| (0..b.n).map(|i| at(6 * n0 + i)).collect()).collect())
}

/// The static response of an output h (a row on the interior DOF, FE indexing of the substructure)
/// to a load f with the boundary clamped, and what truncation leaves of it: for every count
/// k = 0..=candidates, with the candidates up to k kept,
///   d_k = |Σ_{j not kept} (hₑᵀ φ_j)(φ_jᵀ fₑ) / ω_j²| = |hₑᵀ (Kₑₑ⁻¹ − Σ_{j kept} φ_j φ_jᵀ / ω_j²) fₑ|,
/// the output's static residual: what the static deflection of the kept modes misses of hₑᵀ Kₑₑ⁻¹ fₑ.
/// Unlike `truncation_estimates`, whose energy measure is the error of the displacement conjugate to
/// f (the load point's), this is the error of the output itself, for the tip far less than at the load
/// point (a point load's local deflection needs many modes, its effect on the tip few). The terms have
/// either sign, and a count at which they happen to cancel is not to be trusted, so the residual is
/// replaced by its largest value at that count or any larger one (a non-increasing bound in k; it
/// ends at 0 with every mode), and multiplied by the dynamic amplification 1 / |1 − (ω_L / ω_next)²|
/// of the lowest candidate left out. Modes that are not candidates (`skip_torsion`) are never kept,
/// so they stay in the residual at every count. Returns (d_k for every k, hₑᵀ Kₑₑ⁻¹ fₑ).
pub fn output_residuals(modes: &InteriorModes, f: &[f64], h: &[f64], omega_load: f64) -> (Vec<f64>, f64) {
    let ne = modes.interior.len();
    let term = |j: usize| -> f64 {
        let (mut a, mut c) = (0.0, 0.0);
        for (r, &ie) in modes.interior.iter().enumerate() {
            a += modes.phi[(r, j)] * h[ie];
            c += modes.phi[(r, j)] * f[ie];
        }
        a * c / modes.lambda[j]
    };
    let terms: Vec<f64> = (0..ne).map(term).collect();
    let own: f64 = terms.iter().sum();
    let cand = &modes.candidates;
    let never: f64 = (0..ne).filter(|j| !cand.contains(j)).map(|j| terms[j]).sum();
    let nc = cand.len();
    // Residual with the first k candidates kept, summed from the top so that a small one is accurate.
    let mut resid = vec![0.0; nc + 1];
    let mut acc = never;
    resid[nc] = acc.abs();
    for k in (0..nc).rev() {
        acc += terms[cand[k]];
        resid[k] = acc.abs();
    }
    let mut out = vec![0.0; nc + 1];
    let mut tail = 0.0f64;
    for k in (0..=nc).rev() {
        tail = tail.max(resid[k]);
        let amp = if k < nc { 1.0 / (1.0 - (omega_load / modes.freqs[cand[k]]).powi(2)).abs() } else { 1.0 };
        out[k] = tail * amp;
    }
    (out, own)
}

/// The auto choice: the fewest candidates k that keep every mode below AUTO_CUTOFF · ω_L and whose
/// largest estimate over the load patterns (`load_patterns`, and `interface_patterns` for a
/// fixed-free substructure with substructures outboard of it) and the outputs is at most the
/// target. The tolerance is about the outputs, tip x̄1 and root F1, relative to the whole blade's
/// response, so each estimate is a relative error of an output, not of the substructure's own
/// response:
///
/// - **Root F1, every substructure.** The root force of a static load is its resultant, whatever the
///   modes: the reduced stiffness is block-diagonal, [K̄_bb 0; 0 Λ], and the interior load reaches
///   the boundary as f_b + Vᵀ fₑ for any mode count, so the static boundary response is exact.
///   The root force feels only the inertia of the missing interior deflection, the excess of the
///   dynamic response over the static one: `truncation_estimates` times (ω_L / ω_next)², i.e.
///   amplification − 1 in place of the amplification.
/// - **Tip x̄1, a substructure whose static error reaches the tip.** The static boundary response
///   being exact, what truncation misses of an output h is d_k(f) = |hₑᵀ Rₖ fₑ|
///   (`output_residuals`). For the outermost substructure the tip is one of its interior nodes and hₑ
///   is the tip's x1 row. For a fixed-free substructure with substructures outboard of it
///   (`AutoSpec::tip_lever` = L, the distance from its outboard node B to the tip) node B is interior
///   and the outboard blade follows B's motion, so hₑ = e_u1(B) + L e_φ2(B), the tip x̄1 that B's
///   displacement and rotation carry out; its loads include the joint's (`interface_patterns`). The
///   output is the tip x̄1 of the whole blade, Gᵀ f (`tip_influence`): the relative tip error is
///     d_k(f) / |Gᵀ f| = [d_k(f) / |hₑᵀ Kₑₑ⁻¹ fₑ|] · s(f),  s(f) = |hₑᵀ Kₑₑ⁻¹ fₑ| / |Gᵀ f|,
///   the substructure's own relative truncation error of the tip weighed by its share s(f) of the
///   blade's static tip response to that pattern (0.28 for the Section 5 point load at 29.12 m on
///   the outermost substructure, whose tip x̄1 comes mostly from the inner substructure; 1 for the
///   interface patterns, which deflect nothing outboard). Without the blade's influence (`influence`
///   None) s = 1, which is exact for one substructure. Each pattern is taken as if it were the whole
///   load, relative to its own blade response.
/// - **Joined at both ends** (fixed-fixed, not the outermost): its static error stays inside it,
///   where neither output sees it, so only the root-force rule applies (the inertia of the missing
///   deflection reaches the tip through the joints too, with the same relative size).
pub fn auto_count(fe: &Substructure, modes: &InteriorModes, auto: &AutoSpec, outermost: bool, influence: Option<&[f64]>) -> (usize, AutoReport) {
    let mut patterns = load_patterns(fe, auto.load_s3);
    let nodes = fe.n / 6;
    // The output row whose static error reaches the tip, if any.
    let mut h = vec![0.0; fe.n];
    let tip_row = if outermost {
        h[6 * (nodes - 1)] = 1.0;
        true
    } else if let Some(lever) = auto.tip_lever.filter(|_| !auto.joined_both_ends) {
        patterns.extend(interface_patterns(fe));
        h[6 * (nodes - 1)] = 1.0;
        h[6 * (nodes - 1) + 4] = lever;
        true
    } else {
        false
    };
    let nc = modes.candidates.len();
    // (pattern, output, share, estimate for every k)
    let mut est: Vec<(&'static str, &'static str, Option<f64>, Vec<f64>)> = Vec::new();
    for (name, f) in &patterns {
        let mut dynamic = truncation_estimates(modes, f, auto.omega_load);
        for (k, v) in dynamic.iter_mut().enumerate().take(nc) {
            *v *= (auto.omega_load / modes.freqs[modes.candidates[k]]).powi(2);
        }
        est.push((*name, "F1", None, dynamic));
        if tip_row {
            let (d, own) = output_residuals(modes, f, &h, auto.omega_load);
            let blade = influence.map(|g| g.iter().zip(f).map(|(a, b)| a * b).sum::<f64>()).unwrap_or(own);
            // A pattern the blade's tip does not see at all is measured against its own response.
            let denom = if blade.abs() > 0.0 { blade.abs() } else { own.abs() };
            if denom > 0.0 {
                est.push((*name, "tip x1", Some(own.abs() / denom), d.iter().map(|v| v / denom).collect()));
            }
        }
    }
    let worst = |k: usize| est.iter().map(|(n, o, s, e)| (*n, *o, *s, e[k])).fold(("none", "none", None, 0.0), |a, b| if b.3 > a.3 { b } else { a });
    let below_cutoff = modes.candidates.iter().filter(|&&j| modes.freqs[j] < AUTO_CUTOFF * auto.omega_load).count();
    let k = (below_cutoff..=nc).find(|&k| worst(k).3 <= auto.target).unwrap_or(nc);
    let (name, output, share, e) = worst(k);
    let report = AutoReport { omega_load: auto.omega_load, below_cutoff, estimate: e, estimate_one_fewer: (k > below_cutoff).then(|| worst(k - 1).3), worst: name, output, share };
    (k, report)
}

/// Builds the basis of an FE substructure (for `ModeSelection::Auto` on the outermost substructure
/// as if it were the whole blade; `basis_in_blade` gives it the blade's tip influence).
pub fn basis(fe: &Substructure, spec: &ReductionSpec, outermost: bool) -> Result<Basis, String> {
    basis_in_blade(fe, spec, outermost, None)
}

/// Builds the basis of an FE substructure; `influence` is the blade's tip influence on its DOF
/// (`tip_influence`), used by `ModeSelection::Auto` on the outermost substructure (`auto_count`).
pub fn basis_in_blade(fe: &Substructure, spec: &ReductionSpec, outermost: bool, influence: Option<&[f64]>) -> Result<Basis, String> {
    let n = fe.n;
    let nodes = n / 6;
    let modes = interior_modes(fe, spec, outermost)?;
    let ke = fe.ke.to_dense();
    let m = fe.mass.to_dense();
    let v = constraint_modes(&ke, &modes.boundary, &modes.interior);
    let InteriorModes { boundary, interior, freqs, phi, candidates, .. } = &modes;
    let ne = interior.len();
    let mut auto = None;
    let chosen: Vec<usize> = match spec.modes {
        ModeSelection::All => candidates.clone(),
        ModeSelection::Count(c) => {
            if c > candidates.len() {
                return Err(format!("{c} modes asked for, but the substructure has only {} interior modes", candidates.len()));
            }
            candidates[..c].to_vec()
        }
        ModeSelection::Cutoff(w0) => candidates.iter().copied().filter(|&j| freqs[j] <= w0).collect(),
        ModeSelection::Auto(a) => {
            let (k, report) = auto_count(fe, &modes, &a, outermost, influence);
            auto = Some(report);
            candidates[..k].to_vec()
        }
    };
    let nb = boundary.len();
    let nr = nb + chosen.len();
    let mut a = Mat::<f64>::zeros(n, nr);
    for (c, &ib) in boundary.iter().enumerate() {
        a[(ib, c)] = 1.0;
        for (r, &ie) in interior.iter().enumerate() {
            a[(ie, c)] = v[(r, c)];
        }
    }
    for (c, &j) in chosen.iter().enumerate() {
        for (r, &ie) in interior.iter().enumerate() {
            a[(ie, nb + c)] = phi[(r, j)];
        }
    }
    let conditions = joined_conditions(&a, &joined_dofs(nodes, outermost), fe.length);
    let projector = interface_preserving_projector(&a, &m, &conditions)?;
    Ok(Basis { a, projector, boundary: boundary.clone(), kept: chosen.iter().map(|&j| freqs[j]).collect(), interior: ne, auto, joined_deficient: conditions.deficient })
}

/// FE DOF of the nodes a substructure is joined at: the inboard node, and the outboard node unless
/// the substructure is the outermost.
pub fn joined_dofs(nodes: usize, outermost: bool) -> Vec<usize> {
    boundary_dofs(Interface::FixedFixed, nodes, outermost)
}

/// Relative singular value below which a combination of the joined nodes' motions counts as out of
/// the basis's reach (`joined_conditions`). On the paper blade the genuine ones are ≥ 0.09 and the
/// round-off ones (a bending mode's twist, exactly 0 in the uncoupled beam) ≤ 3e-12.
pub const JOINED_RANK_TOL: f64 = 1e-8;

/// The conditions (A w)_E = y_E that a projection can hold at the joined DOF E: rows C and the
/// matching combinations S of FE values, C w = S y.
#[derive(Debug, Clone, PartialEq)]
pub struct JoinedConditions {
    /// Condition rows, conditions × reduced DOF.
    pub c: Mat<f64>,
    /// The FE values each condition reproduces, conditions × FE DOF.
    pub s: Mat<f64>,
    /// One FE DOF per dropped direction: the joined DOF that dominates it.
    pub deficient: Vec<usize>,
}

/// The joined-node conditions of `interface_preserving_projector`. Rows of E that are boundary
/// coordinates (unit rows of A: the inboard node, and the outboard one of a fixed-fixed basis) are
/// held exactly. The other joined rows (node B of a fixed-free substructure that is not the
/// outermost, which only the kept modes move relative to node A) are independent only if the
/// kept modes' values at B, Φ_B, have full rank: with fewer than six suitable modes, or with
/// `skip_torsion` (no mode twists B, so B's twist is A's), some motions of B cannot be produced,
/// and asking for them made the KKT system of the projector singular (a pivot of 1e-16 relative:
/// P A = I failed by 0.9, and a twist of 1e-6 rad at B came back as modal amplitudes of order 1).
/// Those rows are then replaced by the r combinations Uᵣᵀ W (A w − y)_B = 0 that the modes do
/// reach (the left singular vectors of W Φ_B with columns normalized, σ > `JOINED_RANK_TOL` σ_max;
/// W weighs displacements by 1/`length` so that they compare with rotations), which A w = y meets
/// for every y in span(A); what y asks beyond them is left to the joint closure that follows a
/// frame update. With full rank the conditions are A_E w = y_E, as before.
pub fn joined_conditions(a: &Mat<f64>, exact: &[usize], length: f64) -> JoinedConditions {
    let (nf, nr) = (a.nrows(), a.ncols());
    let unit_col = |i: usize| -> Option<usize> {
        let nz: Vec<usize> = (0..nr).filter(|&j| a[(i, j)] != 0.0).collect();
        (nz.len() == 1 && a[(i, nz[0])] == 1.0).then(|| nz[0])
    };
    let coordinate: Vec<(usize, usize)> = exact.iter().filter_map(|&i| unit_col(i).map(|c| (i, c))).collect();
    let other: Vec<usize> = exact.iter().copied().filter(|&i| unit_col(i).is_none()).collect();
    let all = || JoinedConditions {
        c: Mat::from_fn(exact.len(), nr, |i, j| a[(exact[i], j)]),
        s: Mat::from_fn(exact.len(), nf, |i, j| if exact[i] == j { 1.0 } else { 0.0 }),
        deficient: Vec::new(),
    };
    if other.is_empty() {
        return all();
    }
    let fixed: Vec<usize> = coordinate.iter().map(|&(_, c)| c).collect();
    let free: Vec<usize> = (0..nr).filter(|j| !fixed.contains(j)).collect();
    let weight = |i: usize| if i % 6 < 3 { 1.0 / length } else { 1.0 };
    let mut g = Mat::from_fn(other.len(), free.len(), |r, c| weight(other[r]) * a[(other[r], free[c])]);
    for j in 0..g.ncols() {
        let norm = g.col(j).norm_l2();
        if norm > 0.0 {
            for i in 0..g.nrows() {
                g[(i, j)] /= norm;
            }
        }
    }
    let (no, nfree) = (other.len(), free.len());
    let (rank, u) = if nfree == 0 {
        // No free column reaches the other rows: they follow the boundary coordinates entirely.
        (0, Mat::<f64>::identity(no, no))
    } else {
        let svd = g.svd().expect("SVD of the joined rows");
        let sv = svd.S();
        let smax = (0..no.min(nfree)).map(|i| sv[i].abs()).fold(0.0, f64::max);
        let rank = (0..no.min(nfree)).filter(|&i| sv[i].abs() > JOINED_RANK_TOL * smax).count();
        (rank, svd.U().to_owned())
    };
    if rank == no {
        return all();
    }
    let nc = coordinate.len() + rank;
    let mut c = Mat::<f64>::zeros(nc, nr);
    let mut s = Mat::<f64>::zeros(nc, nf);
    for (k, &(i, col)) in coordinate.iter().enumerate() {
        c[(k, col)] = 1.0;
        s[(k, i)] = 1.0;
    }
    for q in 0..rank {
        let k = coordinate.len() + q;
        for (r, &i) in other.iter().enumerate() {
            let wu = u[(r, q)] * weight(i);
            for j in 0..nr {
                c[(k, j)] += wu * a[(i, j)];
            }
            s[(k, i)] += wu;
        }
    }
    // Each dropped direction (a left singular vector beyond the rank) named by its largest component.
    let deficient = (rank..no)
        .map(|q| other[(0..no).fold(0, |best, r| if u[(r, q)].abs() > u[(best, q)].abs() { r } else { best })])
        .collect();
    JoinedConditions { c, s, deficient }
}

/// The projection back from FE values, w = P y: the M-orthogonal projection onto span(A) among the
/// w that meet the joined-node conditions C w = S y (`joined_conditions`: (A w)_E = y_E exactly,
/// when the basis can move the joined nodes independently), i.e. min (y − A w)ᵀ M (y − A w)
/// subject to C w = S y. Exact for y in span(A). Keeping the joined nodes exact matters: a frame
/// update re-expresses the state every step, and a projection that moved the joined nodes would open
/// the constraints each time and let the multipliers ring.
pub fn interface_preserving_projector(a: &Mat<f64>, m: &Mat<f64>, joined: &JoinedConditions) -> Result<Mat<f64>, String> {
    let (nf, nr, ne) = (a.nrows(), a.ncols(), joined.c.nrows());
    let mr = a.transpose() * m * a;
    // KKT system [m  Cᵀ; C  0] [w; μ] = [Aᵀ M; S] y, solved for every unit y at once.
    let kkt = Mat::from_fn(nr + ne, nr + ne, |i, j| match (i < nr, j < nr) {
        (true, true) => mr[(i, j)],
        (true, false) => joined.c[(j - nr, i)],
        (false, true) => joined.c[(i - nr, j)],
        (false, false) => 0.0,
    });
    let atm = a.transpose() * m;
    let rhs = Mat::from_fn(nr + ne, nf, |i, j| if i < nr { atm[(i, j)] } else { joined.s[(i - nr, j)] });
    let sol = kkt.full_piv_lu().solve(&rhs);
    if sol.col_iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err("the reduction basis cannot reproduce the joined nodes' motion".into());
    }
    Ok(Mat::from_fn(nr, nf, |i, j| sol[(i, j)]))
}

/// Aᵀ X A for an X that is symmetric (sign = 1) or antisymmetric (sign = −1), made so bit for bit:
/// entries (i, j) and (j, i) are both ½ (P_ij + sign P_ji) of the product P, which holds the symmetry
/// only to round-off. The reduced body's products then read C and K by columns (`BodyMatrices`).
fn project(x: &ProfileMatrix, a: &Mat<f64>, sign: f64) -> ProfileMatrix {
    let p = a.transpose() * x.to_dense() * a;
    let n = p.nrows();
    ProfileMatrix::from_dense(&Mat::from_fn(n, n, |i, j| if i >= j { 0.5 * (p[(i, j)] + sign * p[(j, i)]) } else { sign * 0.5 * (p[(j, i)] + sign * p[(i, j)]) }))
}

fn project_vec(v: &[f64], a: &Mat<f64>) -> Vec<f64> {
    (0..a.ncols()).map(|j| (0..a.nrows()).map(|i| a[(i, j)] * v[i]).sum()).collect()
}

/// An observer of FE coordinates composed with y = A w.
pub fn project_observer(o: &Observer, a: &Mat<f64>) -> Observer {
    Observer::new(std::array::from_fn(|r| {
        let mut row = vec![0.0; a.ncols()];
        for &(i, v) in &o.rows[r] {
            for (j, x) in row.iter_mut().enumerate() {
                *x += v * a[(i, j)];
            }
        }
        row.into_iter().enumerate().filter(|(_, x)| *x != 0.0).collect()
    }))
}

/// The reduced substructure (Eqs. 30-31): every matrix and inertia integral projected once, so that
/// a time step costs only in the reduced size. The damping projection is c = Aᵀ C0 A.
pub fn reduce(fe: &Substructure, basis: Basis) -> Substructure {
    let a = &basis.a;
    let m0 = std::array::from_fn(|p| project_vec(&fe.m0[p], a));
    let sv = std::array::from_fn(|p| project_vec(&fe.sv[p], a));
    let tors = project_vec(&fe.tors, a);
    Substructure {
        n: a.ncols(),
        length: fe.length,
        root_radius: fe.root_radius,
        mass: project(&fe.mass, a, 1.0),
        ke: project(&fe.ke, a, 1.0),
        c0: project(&fe.c0, a, 1.0),
        kg_unit: project(&fe.kg_unit, a, 1.0),
        s_diag: std::array::from_fn(|p| project(&fe.s_diag[p], a, 1.0)),
        s_sym: std::array::from_fn(|p| project(&fe.s_sym[p], a, 1.0)),
        s_skew: std::array::from_fn(|p| project(&fe.s_skew[p], a, -1.0)),
        moment_rows: Substructure::stack_moment_rows(&m0, &sv, &tors),
        m0,
        sv,
        tors,
        tors_total: fe.tors_total,
        mass_total: fe.mass_total,
        first_moment: fe.first_moment,
        second_moment: fe.second_moment,
        node_a: project_observer(&fe.node_a, a),
        node_b: project_observer(&fe.node_b, a),
        mesh: fe.mesh.clone(),
        basis: Some(Box::new(basis)),
    }
}
