//! The global system: substructures joined, and the root held, by displacement and rotation
//! constraints with Lagrange multipliers (Eqs. 16-21, 32-33).

use crate::frame::{Frame, rodrigues};
use crate::profile::ProfileMatrix;
use crate::substructure::{Observer, Substructure};
use nalgebra::{Matrix3, Vector3};

/// The prescribed motion the root rows hold the blade to: the hub centre x̄_hub and the hub rotation
/// R_hub (fixed components; the inputs `hub.x*`, `hub.theta*`), then, in the hub's axes, the hub angle
/// ψ about x1 (root joints 2 and 3), the precone β about the coned x2 and the pitch about the root's
/// x3: the root is held at R_hub · R_x1(ψ) · R_x2(β) · R_x3(pitch).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HubPose {
    pub psi: f64,
    pub pitch: f64,
    pub precone: f64,
    pub x: Vector3<f64>,
    pub r: Matrix3<f64>,
    /// `spin_vector`, formed once (the rows read it for every evaluation).
    spin: Vector3<f64>,
    /// The direction of the coned blade axis, R_hub R_x1(ψ) (sin β, 0, cos β): the hub arm.
    arm: Vector3<f64>,
    /// R_x3(−pitch) R_x2(−β), which turns the root's body vectors of the rows against the hub; none
    /// when both angles are zero.
    root_turn: Option<Matrix3<f64>>,
}

impl HubPose {
    pub fn new(psi: f64, pitch: f64, precone: f64, x: Vector3<f64>, r: Matrix3<f64>) -> Self {
        let (s, c) = psi.sin_cos();
        let (sb, cb) = precone.sin_cos();
        let root_turn = (pitch != 0.0 || precone != 0.0).then(|| rodrigues(&Vector3::new(0.0, 0.0, -pitch)) * rodrigues(&Vector3::new(0.0, -precone, 0.0)));
        HubPose { psi, pitch, precone, x, r, spin: r * Vector3::new(0.0, -s, c), arm: r * Vector3::new(sb, -s * cb, c * cb), root_turn }
    }

    /// The hub at the origin, unrotated, at angle ψ with the given pitch and no precone.
    pub fn fixed(psi: f64, pitch: f64) -> Self {
        HubPose::new(psi, pitch, 0.0, Vector3::zeros(), Matrix3::identity())
    }

    /// R_x3(−pitch) R_x2(−β): a root triad R* held at R_hub R_x1(ψ) R_x2(β) R_x3(pitch) times this is
    /// R_hub R_x1(ψ).
    pub fn root_turn(&self) -> Matrix3<f64> {
        self.root_turn.unwrap_or_else(Matrix3::identity)
    }

    /// The hub's x3 axis turned by ψ about its x1, R_hub (0, −sin ψ, cos ψ), fixed components.
    fn spin_vector(&self) -> Vector3<f64> {
        self.spin
    }
}

/// A boundary node of a substructure: A (s3 = 0) or B (s3 = length).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct End {
    pub body: usize,
    pub at_b: bool,
}

/// What the second vector of a rotation constraint (Eq. 18) is attached to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Partner {
    /// A body vector n (frame components of the undeformed triad) at a boundary node.
    Body(End, Vector3<f64>),
    /// A vector of the hub in the hub's axes, R_hub m in fixed components.
    Hub(Vector3<f64>),
    /// The hub's x3 axis rotated by the prescribed angle ψ about the hub's x1: R_hub (0, −sin ψ, cos ψ).
    SpinningHub,
}

/// One scalar constraint row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Row {
    /// Component k of x̄(a) − x̄(b) (Eq. 16); without b, x̄(a) minus the origin.
    Position { a: End, b: Option<End>, k: usize },
    /// The blade root on a rigid, massless hub arm of length `arm` from the hub centre x̄_hub
    /// (`HubPose`; the origin unless the hub is moved). On the hinge (`spinning` false) the hub turns
    /// with the root node: component k of x̄(a) − x̄_hub − arm R*(a) e3, along the root node's own axis (R* = R exp(φ̃) as in the rotation rows;
    /// with R* e1 held along x̄1 the root sits at R_x(θ)·(0, 0, arm) for the root's angle θ), and the
    /// φ gradient carries the moment of the multipliers about the hinge. With the hub angle ψ
    /// prescribed (`spinning`, root joints 2 and 3) the hub point is known: x̄(a) − x̄_hub − arm R_hub (0,
    /// −sin ψ, cos ψ), rheonomic like `Partner::SpinningHub` (the R* e3 form there couples the prescribed
    /// rotation into the position rows and lets the multipliers grow). arm = 0 is `Position`
    /// without b. The multipliers are the force the blade exerts on the hub.
    RootOnHub { a: End, k: usize, arm: f64, spinning: bool },
    /// (R_a* n_a)ᵀ m = 0 (Eqs. 18-19), with R* = R exp(φ̃) at the node (Eq. 17 taken exactly).
    Orientation { a: End, na: Vector3<f64>, b: Partner },
}

/// The motion needed by the constraints, read from the state.
pub struct NodeValues {
    pub u: Vector3<f64>,
    pub phi: Vector3<f64>,
}

/// exp(φ̃) and fixed-frame position of the boundary nodes A and B of every body for one coordinate vector,
/// read once for all the constraint rows (each rotation row would otherwise redo the observers and a
/// Rodrigues formula for every node it touches).
#[derive(Debug, Clone, Default)]
pub struct Ends {
    rot: Vec<Matrix3<f64>>,
    /// The nodes' rotation vectors φ (rot = exp(φ̃)), for the gradients' Jacobian (`rotvec`).
    phi: Vec<Vector3<f64>>,
    /// Fixed-frame positions x̄_c + R (s + u) (`Model::node_position`).
    x: Vec<Vector3<f64>>,
}

impl Ends {
    fn idx(e: End) -> usize {
        2 * e.body + e.at_b as usize
    }
}

/// The gradient of a position row with respect to the u_k of its own node.
fn unit(k: usize) -> [f64; 6] {
    let mut g = [0.0; 6];
    g[k] = 1.0;
    g
}

/// One constraint row evaluated: value and gradient (with respect to u and φ) at one or two nodes.
pub struct RowEval {
    pub value: f64,
    /// ∂Φ/∂(u, φ) at each node (φ the nodes' rotation vectors), the row of K̂'s constraint border.
    pub grads: [(Option<End>, [f64; 6]); 2],
    /// The generalized force per unit multiplier on each node: the column of K̂'s border and of Bᵀλ.
    /// For a rotation's part, the gradient with respect to the node's spin, without the Jacobian
    /// that `grads` carries: the element's rotational equations are moment balances of the linear
    /// beam, and a joint puts the same moment on both its nodes, so the blade's angular momentum is
    /// kept (Section 5: H1 within 1.3e-5 over 10-30 s; with Jᵀ in the column too it drifted by 8.7e-4).
    pub forces: [[f64; 6]; 2],
}

impl Row {
    /// True for rows whose multiplier is a force (the others are moments).
    pub fn is_position(&self) -> bool {
        matches!(self, Row::Position { .. } | Row::RootOnHub { .. })
    }
}

/// The substructures, their place in the global coordinate vector and the constraint rows.
#[derive(Debug, Clone)]
pub struct Model {
    pub bodies: Vec<Substructure>,
    /// Offset of each body's coordinates in the global vector; offsets[nb] = number of body DOF.
    pub offsets: Vec<usize>,
    pub rows: Vec<Row>,
    /// Whether a row reads boundary node `Ends::idx(e)` (the outermost tip is in none).
    constrained: Vec<bool>,
}

impl Model {
    pub fn new(bodies: Vec<Substructure>, rows: Vec<Row>) -> Self {
        let mut offsets = vec![0];
        for b in &bodies {
            offsets.push(offsets.last().unwrap() + b.n);
        }
        let mut constrained = vec![false; 2 * bodies.len()];
        for row in &rows {
            let (a, b) = match row {
                Row::Position { a, b, .. } => (*a, *b),
                Row::RootOnHub { a, .. } => (*a, None),
                Row::Orientation { a, b: Partner::Body(e, _), .. } => (*a, Some(*e)),
                Row::Orientation { a, .. } => (*a, None),
            };
            for e in std::iter::once(a).chain(b) {
                constrained[Ends::idx(e)] = true;
            }
        }
        Model { bodies, offsets, rows, constrained }
    }

    pub fn n_dof(&self) -> usize {
        *self.offsets.last().unwrap()
    }

    pub fn n_constraints(&self) -> usize {
        self.rows.len()
    }

    pub fn observer(&self, e: End) -> &Observer {
        let b = &self.bodies[e.body];
        if e.at_b { &b.node_b } else { &b.node_a }
    }

    pub fn body_slice<'a>(&self, k: usize, z: &'a [f64]) -> &'a [f64] {
        &z[self.offsets[k]..self.offsets[k + 1]]
    }

    /// Node displacement and rotation (frame components) of a boundary node.
    #[inline]
    pub fn node_values(&self, e: End, z: &[f64]) -> NodeValues {
        let o = self.observer(e);
        let y = self.body_slice(e.body, z);
        NodeValues { u: o.displacement(y), phi: o.rotation(y) }
    }

    /// Fills `ends` with the boundary nodes' exp(φ̃) and fixed-frame positions for coordinates z, for the
    /// nodes a constraint row reads (the others keep what they held).
    pub fn fill_ends(&self, z: &[f64], frames: &[Frame], ends: &mut Ends) {
        let n = 2 * self.bodies.len();
        ends.rot.resize(n, Matrix3::identity());
        ends.phi.resize(n, Vector3::zeros());
        ends.x.resize(n, Vector3::zeros());
        for body in 0..self.bodies.len() {
            let f = &frames[body];
            for at_b in [false, true] {
                let e = End { body, at_b };
                if !self.constrained[Ends::idx(e)] {
                    continue;
                }
                let v = self.node_values(e, z);
                let s = Vector3::new(0.0, 0.0, if at_b { self.bodies[body].length } else { 0.0 });
                ends.rot[Ends::idx(e)] = rodrigues(&v.phi);
                ends.phi[Ends::idx(e)] = v.phi;
                ends.x[Ends::idx(e)] = f.xc + f.r * (s + v.u);
            }
        }
    }

    /// `fill_ends` into a new value.
    pub fn ends(&self, z: &[f64], frames: &[Frame]) -> Ends {
        let mut e = Ends::default();
        self.fill_ends(z, frames, &mut e);
        e
    }

    /// Fixed-frame position x̄_c + R (s + u) of a boundary node (Eq. 2).
    #[inline]
    fn node_position(&self, e: End, ends: &Ends) -> Vector3<f64> {
        ends.x[Ends::idx(e)]
    }

    /// J(φ)ᵀ v = J(−φ) v at a boundary node's rotation φ: the gradient of a row with respect to φ
    /// from its gradient c with respect to the node's spatial spin.
    #[inline]
    fn jacobian_transpose(&self, e: End, ends: &Ends, v: &Vector3<f64>) -> Vector3<f64> {
        crate::rotvec::left_jacobian_mul(&-ends.phi[Ends::idx(e)], v)
    }

    /// R* n of Eq. 17 with the node rotation taken exactly, R* = R exp(φ̃), in frame components
    /// (the body vector n*) and fixed components (R n*).
    ///
    /// Eq. 17 linearizes R* ≈ R (I + φ̃). With frames aligned to the chord, the root node turns
    /// against its frame by about the deflection slope, and the linearization error φ²/2 then
    /// changes whenever a frame update re-expresses φ: every update would leave a constraint
    /// violation for Newton to remove. The exact rotation keeps Eq. 18 invariant under updates.
    #[inline]
    fn node_vector(&self, e: End, n: &Vector3<f64>, frames: &[Frame], ends: &Ends) -> (Vector3<f64>, Vector3<f64>) {
        let body = ends.rot[Ends::idx(e)] * n;
        (body, frames[e.body].r * body)
    }

    /// The body vector of a rotation row: against the hub (the root rows) turned by R_x3(−pitch) R_x2(−β).
    #[inline]
    fn root_vector(&self, na: &Vector3<f64>, b: &Partner, hub: &HubPose) -> Vector3<f64> {
        match (b, &hub.root_turn) {
            (Partner::Body(..), _) | (_, None) => *na,
            (_, Some(t)) => t * na,
        }
    }

    #[inline]
    fn partner_vector(&self, p: &Partner, frames: &[Frame], ends: &Ends, hub: &HubPose) -> Vector3<f64> {
        match p {
            Partner::Body(e, n) => self.node_vector(*e, n, frames, ends).1,
            Partner::Hub(m) => hub.r * m,
            Partner::SpinningHub => hub.spin_vector(),
        }
    }

    /// Value and gradient of constraint row `i` (Eqs. 16, 19) for frames, coordinates z and the hub's
    /// prescribed pose. Pitch and precone turn the root's body vectors of the rows against the hub by
    /// R_x3(−pitch) R_x2(−β), so that the root is held at R_hub · R_x1(ψ) · R_x2(β) · R_x3(pitch).
    pub fn eval_row(&self, i: usize, frames: &[Frame], z: &[f64], hub: &HubPose) -> RowEval {
        self.eval_row_at(i, frames, &self.ends(z, frames), hub)
    }

    /// `eval_row` with the boundary nodes read already (`fill_ends`).
    #[inline]
    pub fn eval_row_at(&self, i: usize, frames: &[Frame], ends: &Ends, hub: &HubPose) -> RowEval {
        self.eval_row_imp::<true>(i, frames, ends, hub)
    }

    /// The value alone of `eval_row_at` (the constraint checks and the joint closing need no B).
    #[inline]
    pub fn row_value_at(&self, i: usize, frames: &[Frame], ends: &Ends, hub: &HubPose) -> f64 {
        self.eval_row_imp::<false>(i, frames, ends, hub).value
    }

    /// `eval_row_at`; without `GRADS` the gradients are left zero.
    #[inline(always)]
    fn eval_row_imp<const GRADS: bool>(&self, i: usize, frames: &[Frame], ends: &Ends, hub: &HubPose) -> RowEval {
        match &self.rows[i] {
            Row::Position { a, b, k } => {
                let ra = frames[a.body].r;
                let mut d = self.node_position(*a, ends);
                let gb = match b {
                    Some(b) => {
                        d -= self.node_position(*b, ends);
                        // Row k of Rₐᵀ R_b.
                        let (rk, rb) = (ra.column(*k), &frames[b.body].r);
                        (Some(*b), if GRADS { [-rk.dot(&rb.column(0)), -rk.dot(&rb.column(1)), -rk.dot(&rb.column(2)), 0.0, 0.0, 0.0] } else { [0.0; 6] })
                    }
                    None => (None, [0.0; 6]),
                };
                RowEval { value: ra.column(*k).dot(&d), grads: [(Some(*a), unit(*k)), gb], forces: [unit(*k), gb.1] }
            }
            Row::RootOnHub { a, k, arm, spinning: true } => {
                let at = hub.x + hub.arm * *arm;
                let value = frames[a.body].r.column(*k).dot(&(self.node_position(*a, ends) - at));
                RowEval { value, grads: [(Some(*a), unit(*k)), (None, [0.0; 6])], forces: [unit(*k), [0.0; 6]] }
            }
            Row::RootOnHub { a, k, arm, spinning: false } => {
                // δ(R exp(φ̃) e3) = R ((J δφ) × n*) (`rotvec`: J the left Jacobian at φ), so ∂/∂φ of
                // −arm n*_k (the arm in frame components) is arm Jᵀ (row k of [n*]×).
                let (n, _) = self.node_vector(*a, &Vector3::z(), frames, ends);
                let ra = frames[a.body].r;
                let value = ra.column(*k).dot(&(self.node_position(*a, ends) - hub.x)) - arm * n[*k];
                let (mut ga, mut fa) = (unit(*k), unit(*k));
                if GRADS {
                    let cross = nalgebra::Matrix3::new(0.0, -n[2], n[1], n[2], 0.0, -n[0], -n[1], n[0], 0.0);
                    let spin = cross.row(*k).transpose() * *arm;
                    ga[3..].copy_from_slice(self.jacobian_transpose(*a, ends, &spin).as_slice());
                    fa[3..].copy_from_slice(spin.as_slice());
                }
                RowEval { value, grads: [(Some(*a), ga), (None, [0.0; 6])], forces: [fa, [0.0; 6]] }
            }
            Row::Orientation { a, na, b } => {
                // Gradients with the spatial spin of the rotated vectors, δ(R exp(φ̃) n) =
                // R ((J δφ) × n*), J the left Jacobian at φ (`rotvec`), so that Newton converges
                // quadratically whatever the nodes' rotations (with J = I it contracted by about |φ|
                // per iteration, 0.3 at the joints of a substructure bent by 0.3 rad).
                let na = &self.root_vector(na, b, hub);
                let (na_star, va) = self.node_vector(*a, na, frames, ends);
                let m = self.partner_vector(b, frames, ends, hub);
                if !GRADS {
                    return RowEval { value: va.dot(&m), grads: [(Some(*a), [0.0; 6]), (None, [0.0; 6])], forces: [[0.0; 6]; 2] };
                }
                let rot6 = |c: Vector3<f64>| [0.0, 0.0, 0.0, c[0], c[1], c[2]];
                let sa = na_star.cross(&(frames[a.body].r.transpose() * m));
                let (ga, fa) = (rot6(self.jacobian_transpose(*a, ends, &sa)), rot6(sa));
                let (gb, fb) = match b {
                    Partner::Body(e, nb) => {
                        let nb_star = self.node_vector(*e, nb, frames, ends).0;
                        let sb = nb_star.cross(&(frames[e.body].r.transpose() * va));
                        ((Some(*e), rot6(self.jacobian_transpose(*e, ends, &sb))), rot6(sb))
                    }
                    _ => ((None, [0.0; 6]), [0.0; 6]),
                };
                RowEval { value: va.dot(&m), grads: [(Some(*a), ga), gb], forces: [fa, fb] }
            }
        }
    }

    /// Force on the hub, fixed components, of the multiplier λ of a root position row: λ along the
    /// row's axis, the k-th axis of the root body's frame; zero for the other rows.
    #[inline]
    pub fn hub_force(&self, i: usize, lambda: f64, frames: &[Frame]) -> Vector3<f64> {
        match &self.rows[i] {
            Row::RootOnHub { a, k, .. } | Row::Position { a, b: None, k } => frames[a.body].r.column(*k) * lambda,
            _ => Vector3::zeros(),
        }
    }

    /// Moment on the hub about the root point of the multiplier λ of a row against the hub: λ (R* n × m)
    /// for a rotation row; for a hinge root row (force λ e_k on the hub at the root, its φ gradient a
    /// moment on the blade), −arm λ (R* e3 × e_k), so that the sum is the moment at the blade root.
    /// `ends` are the boundary nodes of the state (`fill_ends`).
    #[inline]
    pub fn hub_moment(&self, i: usize, lambda: f64, frames: &[Frame], ends: &Ends, hub: &HubPose) -> Vector3<f64> {
        match &self.rows[i] {
            Row::RootOnHub { a, k, arm, spinning: false } => {
                let e3 = self.node_vector(*a, &Vector3::z(), frames, ends).1;
                e3.cross(&frames[a.body].r.column(*k).into_owned()) * (-arm * lambda)
            }
            Row::Orientation { a, na, b } if !matches!(b, Partner::Body(..)) => {
                let va = self.node_vector(*a, &self.root_vector(na, b, hub), frames, ends).1;
                va.cross(&self.partner_vector(b, frames, ends, hub)) * lambda
            }
            _ => Vector3::zeros(),
        }
    }
}

/// The frame-dependent matrices of one body: C = C0 + 2G (Eq. 14) and K = Ke + Ġ + D + Kg.
///
/// For a reduced body whose constant terms are exactly symmetric (M, C0, Ke, Kg, the S_pp and
/// S_pq + S_qp) or antisymmetric (the S_pq − S_qp of G and Ġ), C and K are stored transposed, formed
/// with the antisymmetric terms' signs turned, so that M ÿ + C ẏ + K y reads every stored row as a
/// column (`ProfileMatrix::mul_add3_transposed`: 0.68 k instructions a body at n = 15, 18 against
/// 1.06 k for the row kernel; callgrind, Section 5).
#[derive(Debug, Clone)]
pub struct BodyMatrices {
    c: ProfileMatrix,
    k: ProfileMatrix,
    /// C and K hold their transposes.
    transposed: bool,
}

impl BodyMatrices {
    pub fn new(b: &Substructure) -> Self {
        let sym = [&b.mass, &b.c0, &b.ke, &b.kg_unit].into_iter().chain(&b.s_diag).chain(&b.s_sym).all(|m| m.is_exactly_symmetric(1.0));
        let transposed = b.mass.dim() <= 20 && sym && b.s_skew.iter().all(|m| m.is_exactly_symmetric(-1.0));
        BodyMatrices { c: b.mass.clone(), k: b.mass.clone(), transposed }
    }

    /// Whether C and K are stored transposed and the products read them by columns.
    pub fn reads_by_columns(&self) -> bool {
        self.transposed
    }

    /// C's diagonal entry i.
    pub fn c_diag(&self, i: usize) -> f64 {
        self.c.get(i, i)
    }

    /// K's diagonal entry i.
    pub fn k_diag(&self, i: usize) -> f64 {
        self.k.get(i, i)
    }

    /// f(i, j, C[i, j]) in `ProfileMatrix::for_each`'s order.
    pub fn for_each_c(&self, f: impl FnMut(usize, usize, f64)) {
        if self.transposed { self.c.for_each_transposed(f) } else { self.c.for_each(f) }
    }

    /// f(i, j, K[i, j]) in `ProfileMatrix::for_each`'s order.
    pub fn for_each_k(&self, f: impl FnMut(usize, usize, f64)) {
        if self.transposed { self.k.for_each_transposed(f) } else { self.k.for_each(f) }
    }

    /// r −= M ÿ + C ẏ + K y.
    pub fn sub_products(&self, b: &Substructure, (y, yd, ydd): (&[f64], &[f64], &[f64]), r: &mut [f64]) {
        if self.transposed {
            // Mᵀ = M exactly.
            ProfileMatrix::mul_add3_transposed(-1.0, (&b.mass, ydd), (&self.c, yd), (&self.k, y), r);
        } else {
            ProfileMatrix::mul_add3(-1.0, (&b.mass, ydd), (&self.c, yd), (&self.k, y), r);
        }
    }

    /// Forms C and K for the frame's ω, α; the geometric stiffness uses Ω² = ω1² + ω2² (Eq. 9).
    pub fn form(&mut self, b: &Substructure, f: &Frame, geometric_stiffness: bool) {
        // The transposes take the antisymmetric terms with the other sign.
        let t = if self.transposed { -1.0 } else { 1.0 };
        let g = Substructure::gyroscopic_terms(&f.omega).map(|v| t * v);
        self.c.set_lincomb(&[(1.0, &b.c0), (2.0 * g[0], &b.s_skew[0]), (2.0 * g[1], &b.s_skew[1]), (2.0 * g[2], &b.s_skew[2])]);
        let gd = Substructure::gyroscopic_terms(&f.alpha).map(|v| t * v);
        let (d, s) = Substructure::centrifugal_softening_terms(&f.omega);
        let om2 = if geometric_stiffness { f.omega[0].powi(2) + f.omega[1].powi(2) } else { 0.0 };
        self.k.set_lincomb(&[
            (1.0, &b.ke),
            (om2, &b.kg_unit),
            (gd[0], &b.s_skew[0]),
            (gd[1], &b.s_skew[1]),
            (gd[2], &b.s_skew[2]),
            (d[0], &b.s_diag[0]),
            (d[1], &b.s_diag[1]),
            (d[2], &b.s_diag[2]),
            (s[0], &b.s_sym[0]),
            (s[1], &b.s_sym[1]),
            (s[2], &b.s_sym[2]),
        ]);
    }
}
