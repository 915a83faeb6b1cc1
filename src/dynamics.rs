//! One time step of the constrained multibody system: Newmark prediction and Newton iteration
//! together with the moving-frame updates (Section 4).

use crate::assembly::{BodyMatrices, End, Ends, HubPose, Model};
use crate::error::SolverError;
use crate::frame::{Frame, FrameRates, NodeMotion, spurrier};
use crate::newmark::Newmark;
use crate::substructure::{Observer, dot};
use crate::linsolve::SparseKkt;
use crate::loads::SceneLoad;
use nalgebra::Vector3;

mod multipliers;

/// Integration and iteration settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub newmark: Newmark,
    /// Relative tolerance on the error the Newton iteration leaves, estimated from the last increment
    /// and the contraction (`System::attempt`); constraints are held to this times the blade length.
    pub newton_tol: f64,
    pub max_iterations: usize,
    pub update_frames: bool,
    /// Update a frame only when its gap exceeds this, m; 0 updates every step.
    pub frame_update_tol: f64,
    /// With updates every step, the frames are iterated until each gap is below this times its
    /// substructure length.
    pub frame_gap_tol: f64,
    /// Take the updated frames' a_c and α from the nodal accelerations (Eqs. 43, 52-54) instead of
    /// the step differences of their velocities (`FrameRates`).
    pub paper_frame_rates: bool,
    pub geometric_stiffness: bool,
    /// Gravity, fixed frame, m/s².
    pub gravity: Vector3<f64>,
    /// Blade length, the scale of displacement and constraint tolerances, m.
    pub length: f64,
    /// Force scale below which multiplier increments count as absolute, N.
    pub force_scale: f64,
    /// Inertia J_hub of a rigid hub about x̄1 that turns with the root node (the hinge), kg m².
    pub hub_inertia: f64,
    /// Keep K̂'s factorization across steps of equal length (`REFACTOR_CONTRACTION`).
    pub reuse_factorization: bool,
    /// Station loads are along the stations' deformed blade frames (follower loads), not fixed
    /// components (`station`).
    pub station_loads_follow: bool,
    /// Start from the blade's steady state in its frames, z̈ = ż = 0 (`System::steady_state`), not
    /// undeformed.
    pub steady_start: bool,
}

/// A force applied at a fixed material point of one body.
#[derive(Debug, Clone, PartialEq)]
pub struct PointLoad {
    pub body: usize,
    pub observer: Observer,
    /// Reference position of the point in the body's frame.
    pub s3: f64,
}

/// Loads held over a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInputs {
    pub f_ext: Vector3<f64>,
    /// Forces at the load stations (`System::stations`, same order; the rest unused), fixed
    /// components or along the stations' blade frames (`Settings::station_loads_follow`).
    pub f_station: [[f64; 3]; crate::scene::config::MAX_STATIONS],
    /// Moments at the load stations, in the components of `Settings::station_loads_follow`.
    pub m_station: [[f64; 3]; crate::scene::config::MAX_STATIONS],
    pub root_torque: f64,
    /// Prescribed hub angular velocity about x̄1 at the end of the step, rad/s.
    pub hub_rate_end: f64,
    /// Prescribed pitch about the root's x3 axis at the end of the step, rad.
    pub pitch_end: f64,
    /// Prescribed hub centre (fixed components, m) and hub rotation vector (rad) at the end of the step.
    pub hub_x_end: Vector3<f64>,
    pub hub_theta_end: Vector3<f64>,
}

/// The rates of the prescribed hub motion over a step (the inputs interpolated linearly over the
/// communication step, ψ̇ linearly): the time dependence of the root rows, for
/// `System::consistent_multipliers`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HubRates {
    /// ψ̈, rad/s² (ψ̇ is the state's).
    pub psi_acc: f64,
    /// Pitch rate, rad/s.
    pub pitch_rate: f64,
    /// Hub centre velocity, m/s, and the rate of the hub rotation vector, rad/s.
    pub x_rate: Vector3<f64>,
    pub theta_rate: Vector3<f64>,
}

/// The complete dynamic state (a plain value: cloning it is an FMU state).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub t: f64,
    pub frames: Vec<Frame>,
    /// When each frame was last updated, s (its rates are then corrected for the time since).
    pub frame_times: Vec<f64>,
    pub z: Vec<f64>,
    pub zd: Vec<f64>,
    pub zdd: Vec<f64>,
    /// Generalized-α's pseudo-acceleration (`newmark`), a vector of its own; empty for Newmark, whose
    /// pseudo-acceleration is z̈.
    pub acc: Vec<f64>,
    pub lam: Vec<f64>,
    /// The multipliers of the index-1 equations at this state's position and velocity
    /// (`System::consistent_multipliers`), which the outputs read instead of `lam` when the step is
    /// the trapezoidal rule, whose raw multipliers do not converge; empty otherwise.
    pub lam_out: Vec<f64>,
    /// Prescribed hub angle ψ about x̄1 and its rate (root joints 2 and 3).
    pub psi: f64,
    pub psi_rate: f64,
    /// Prescribed pitch of the root about its x3 axis (input `pitch`), rad.
    pub pitch: f64,
    /// Precone of the root about the coned x2 axis (`SceneConfig::precone`), rad; constant.
    pub precone: f64,
    /// The station loads (F, M) of the step that ended here, as given (`StepInputs`), one per
    /// station: what the residual and K̂'s load stiffness read, so that K̂ is a function of the
    /// state alone (`KSource`).
    pub station_loads: Vec<[f64; 6]>,
    /// Prescribed hub centre, fixed components, m, and hub rotation vector, rad (inputs `hub.x*`, `hub.theta*`).
    pub hub_x: Vector3<f64>,
    pub hub_theta: Vector3<f64>,
    pub work_ext: f64,
    pub work_damp: f64,
    pub power_ext: f64,
    pub power_damp: f64,
    /// Unwrapped rotor azimuth.
    pub azimuth: f64,
    pub iterations: usize,
    pub updates: usize,
    pub residual: f64,
    pub gap: f64,
    /// The inputs of the last step (F_ext, root torque), for outputs.
    pub f_ext: Vector3<f64>,
    pub root_torque: f64,
    /// Where the Newton iteration matrix K̂ that the next step starts from was assembled
    /// (`KSource`); none before the first step.
    pub k_source: Option<Box<KSource>>,
    /// Each station's motion at this state where the step's power took it (`System::station_kinematics`
    /// of the stations with a load), none elsewhere: the outputs read it instead of computing it again.
    /// Derived from the rest, never serialized, and cleared wherever the state is changed in place.
    pub station_motion: Vec<Option<StationMotion>>,
}

/// A station's position, velocity, orientation R exp(φ̃) and angular velocity, fixed-frame components
/// (`System::station_kinematics`).
pub type StationMotion = (Vector3<f64>, Vector3<f64>, nalgebra::Matrix3<f64>, Vector3<f64>);

/// The iterate and step length K̂ was last assembled and factorized at: K̂ is a function of them
/// alone, so a state that carries its source continues exactly (bit for bit) in any instance, which
/// rebuilds that factorization when its own is another (`System::step`).
#[derive(Debug, Clone)]
pub struct KSource {
    pub dt: f64,
    /// The iterate (its own `k_source` is none).
    pub state: State,
    /// Which recording this is a copy of (`record_k_source` numbers them process-wide; 0 for a source
    /// built otherwise, e.g. from a serialized FMU state). Copies of one recording hold the same
    /// values, since a recorded source is never changed, so equal nonzero numbers skip comparing or
    /// copying the state (a deep copy and a comparison of it in every step).
    generation: u64,
}

/// Sources are equal by value (the recording number aside).
impl PartialEq for KSource {
    fn eq(&self, o: &Self) -> bool {
        (self.generation != 0 && self.generation == o.generation) || (self.dt == o.dt && self.state == o.state)
    }
}

impl KSource {
    /// Makes this source a copy of `o`, reusing its vectors; nothing to copy when it already is one.
    fn assign_from(&mut self, o: &KSource) {
        if self.generation == 0 || self.generation != o.generation {
            self.dt = o.dt;
            self.state.assign_from(&o.state);
            self.generation = o.generation;
        }
    }
}

/// The next `KSource::generation`.
fn next_generation() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl State {
    /// Makes this state a copy of `o`, reusing this one's vectors (no allocation once they have the size).
    pub fn assign_from(&mut self, o: &State) {
        let (mut frames, mut z, mut zd, mut zdd, mut acc, mut lam) = (std::mem::take(&mut self.frames), std::mem::take(&mut self.z), std::mem::take(&mut self.zd), std::mem::take(&mut self.zdd), std::mem::take(&mut self.acc), std::mem::take(&mut self.lam));
        let mut frame_times = std::mem::take(&mut self.frame_times);
        let mut lam_out = std::mem::take(&mut self.lam_out);
        lam_out.clone_from(&o.lam_out);
        let mut station_loads = std::mem::take(&mut self.station_loads);
        station_loads.clone_from(&o.station_loads);
        let mut k_source = self.k_source.take();
        let mut station_motion = std::mem::take(&mut self.station_motion);
        station_motion.clone_from(&o.station_motion);
        frames.clone_from(&o.frames);
        frame_times.clone_from(&o.frame_times);
        z.clone_from(&o.z);
        zd.clone_from(&o.zd);
        zdd.clone_from(&o.zdd);
        acc.clone_from(&o.acc);
        lam.clone_from(&o.lam);
        match (&mut k_source, &o.k_source) {
            (Some(mine), Some(theirs)) => mine.assign_from(theirs),
            (_, theirs) => k_source = theirs.clone(),
        }
        // Every other field is Copy (the compiler checks that here).
        *self = State { frames, frame_times, z, zd, zdd, acc, lam, lam_out, k_source, station_loads, station_motion, ..*o };
    }

    /// Records this iterate as the source of K̂ for steps of length dt (no allocation once recorded).
    fn record_k_source(&mut self, dt: f64) {
        let mut src = self.k_source.take();
        match &mut src {
            Some(b) => {
                b.dt = dt;
                b.state.assign_from(self);
            }
            None => src = Some(Box::new(KSource { dt, state: self.clone(), generation: 0 })),
        }
        // Sources compare by value (`System::step`); the diagnostics K̂ does not depend on are
        // cleared (the first frame round of a step leaves `residual` NaN, which equals nothing).
        if let Some(b) = &mut src {
            b.state.residual = 0.0;
            b.state.gap = 0.0;
            b.generation = next_generation();
        }
        self.k_source = src;
    }

    /// Flattens the state (for FMU state serialization).
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = vec![self.t, self.frames.len() as f64, self.z.len() as f64, self.lam.len() as f64];
        for f in &self.frames {
            v.extend(f.xc.iter().chain(f.vc.iter()).chain(f.ac.iter()).chain(f.r.iter()).chain(f.omega.iter()).chain(f.alpha.iter()));
        }
        for x in [&self.z, &self.zd, &self.zdd, &self.lam] {
            v.extend_from_slice(x);
        }
        v.push(self.acc.len() as f64);
        v.extend_from_slice(&self.acc);
        v.push(self.lam_out.len() as f64);
        v.extend_from_slice(&self.lam_out);
        v.extend_from_slice(&self.frame_times);
        v.extend([self.psi, self.psi_rate, self.work_ext, self.work_damp, self.power_ext, self.power_damp, self.azimuth, self.iterations as f64, self.updates as f64, self.residual, self.gap, self.f_ext[0], self.f_ext[1], self.f_ext[2], self.root_torque, self.pitch]);
        v.extend(self.hub_x.iter().chain(self.hub_theta.iter()));
        v.push(self.precone);
        v.push(self.station_loads.len() as f64);
        v.extend(self.station_loads.iter().flatten());
        match &self.k_source {
            Some(k) => {
                v.extend([1.0, k.dt]);
                v.extend(k.state.to_vec());
            }
            None => v.push(0.0),
        }
        v
    }

    /// Inverse of `to_vec`, checked against the expected dimensions.
    pub fn from_vec(v: &[f64], frames: usize, n: usize, nc: usize) -> Result<State, String> {
        // The pseudo-acceleration's length (0 or n) follows the multipliers.
        let at_acc = 4 + 24 * frames + 3 * n + nc;
        let na = match v.get(at_acc).copied() {
            Some(x) if x == 0.0 || x == n as f64 => x as usize,
            other => return Err(format!("state holds a pseudo-acceleration of length {other:?}; this model needs 0 or {n}")),
        };
        let at_lam_out = at_acc + 1 + na;
        let nl = match v.get(at_lam_out).copied() {
            Some(x) if x == 0.0 || x == nc as f64 => x as usize,
            other => return Err(format!("state holds consistent multipliers of length {other:?}; this model needs 0 or {nc}")),
        };
        let at_stations = at_lam_out + 1 + nl + frames + 23;
        let ns = match v.get(at_stations).copied() {
            Some(x) if x >= 0.0 && x <= crate::scene::config::MAX_STATIONS as f64 && x.fract() == 0.0 => x as usize,
            other => return Err(format!("state holds {other:?} load stations; at most {} are possible", crate::scene::config::MAX_STATIONS)),
        };
        let base = at_stations + 1 + 6 * ns;
        let flag = v.get(base).copied();
        let want = base + if flag == Some(1.0) { 2 + base + 1 } else { 1 };
        if v.len() != want || v[1] != frames as f64 || v[2] != n as f64 || v[3] != nc as f64 || !matches!(flag, Some(0.0) | Some(1.0)) {
            return Err(format!("state has {} numbers for dimensions {:?}; this model needs {want}", v.len(), v.get(1..4)));
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err("state holds non-finite numbers".into());
        }
        let k_source = match flag {
            Some(1.0) => {
                let state = State::from_vec(&v[base + 2..], frames, n, nc)?;
                if state.k_source.is_some() || !(v[base + 1] > 0.0) {
                    return Err("state holds a malformed K̂ source".into());
                }
                Some(Box::new(KSource { dt: v[base + 1], state, generation: 0 }))
            }
            _ => None,
        };
        let mut it = v[4..].iter().copied();
        let mut take = |k: usize| -> Vec<f64> { (&mut it).take(k).collect() };
        let mut fr = Vec::with_capacity(frames);
        for _ in 0..frames {
            let x = take(24);
            let v3 = |o: usize| Vector3::new(x[o], x[o + 1], x[o + 2]);
            fr.push(Frame { xc: v3(0), vc: v3(3), ac: v3(6), r: nalgebra::Matrix3::from_column_slice(&x[9..18]), omega: v3(18), alpha: v3(21) });
        }
        let (z, zd, zdd, lam) = (take(n), take(n), take(n), take(nc));
        let _ = take(1);
        let acc = take(na);
        let _ = take(1);
        let lam_out = take(nl);
        let frame_times = take(frames);
        let s = take(23);
        let _ = take(1);
        let station_loads = take(6 * ns).chunks_exact(6).map(|c| std::array::from_fn(|i| c[i])).collect();
        Ok(State {
            station_motion: Vec::new(),
            t: v[0],
            frames: fr,
            frame_times,
            z,
            zd,
            zdd,
            acc,
            lam,
            lam_out,
            psi: s[0],
            psi_rate: s[1],
            work_ext: s[2],
            work_damp: s[3],
            power_ext: s[4],
            power_damp: s[5],
            azimuth: s[6],
            iterations: s[7] as usize,
            updates: s[8] as usize,
            residual: s[9],
            gap: s[10],
            f_ext: Vector3::new(s[11], s[12], s[13]),
            root_torque: s[14],
            pitch: s[15],
            hub_x: Vector3::new(s[16], s[17], s[18]),
            hub_theta: Vector3::new(s[19], s[20], s[21]),
            precone: s[22],
            station_loads,
            k_source,
        })
    }

    /// The pose the root rows hold the blade to (hub centre and rotation, ψ, pitch).
    pub fn hub_pose(&self) -> HubPose {
        HubPose::new(self.psi, self.pitch, self.precone, self.hub_x, crate::frame::rodrigues(&self.hub_theta))
    }
}

/// Newton iterations of `System::steady_state`.
const STEADY_ITERATIONS: usize = 30;

/// The rotation rows (φ1, φ2, φ3) of body 0's root observer gathered by coordinate, sorted: the
/// coordinates a hub inertia acts on.
fn root_rotation_columns(model: &Model) -> Vec<(usize, Vector3<f64>)> {
    let o = &model.bodies[0].node_a;
    let mut cols: Vec<(usize, Vector3<f64>)> = Vec::new();
    for c in 0..3 {
        for &(j, v) in &o.rows[3 + c] {
            match cols.iter_mut().find(|(k, _)| *k == j) {
                Some((_, w)) => w[c] += v,
                None => {
                    let mut w = Vector3::zeros();
                    w[c] = v;
                    cols.push((j, w));
                }
            }
        }
    }
    cols.sort_by_key(|(j, _)| *j);
    cols
}

/// Modified Newton refactorizes K̂ when an iteration reduces the increment by less than this factor.
///
/// K̂ is kept across steps (`Settings::reuse_factorization`) and refactorized only when the
/// contraction shows it has drifted: with the constraint rows in body axes (`assembly::Row`) it
/// changes by about 1e-7 per step in the Section 5 scene, and what drifts over many steps is ω in
/// G, D and Kg. Measured over that scene (callgrind, 30 s, instructions in the step): 0.25 (the
/// earlier in-step value) let the stale K̂ contract by 0.05-0.2 per iteration; 0.05 then cost 473 M
/// for the 33-DOF model (624 M refactorizing every step; 0.01: 490 M) and 1293 M for the full model
/// (2061 M; 0.01: 1275 M). Measured again on 19 Dec with the cheaper iterations: 0.01 saves 1.6 % with
/// frames updated every step (33-DOF 116.3 -> 114.4 M, full 392 -> 386 M) but nearly doubles the
/// work with `frame_update_tol` = 1 mm (33-DOF 201 -> 381 M, full 609 -> 1160 M: fewer iterations,
/// far more factorizations); 0.03 and 0.04 lie between. So it stays at 0.05.
pub const REFACTOR_CONTRACTION: f64 = 0.05;

/// The K̂ source (`KSource`) the work storage holds factorized, if `valid`; the storage is kept when
/// it is invalidated, so that recording the next source allocates nothing. A clone holds none
/// (`SparseKkt`'s clone has no factors until it refactorizes).
#[derive(Debug, Default)]
struct Factored {
    src: Option<KSource>,
    valid: bool,
}

impl Clone for Factored {
    fn clone(&self) -> Self {
        Factored::default()
    }
}

impl Factored {
    /// What is factorized, if known.
    fn get(&self) -> Option<&KSource> {
        self.src.as_ref().filter(|_| self.valid)
    }

    fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Records k as what is factorized (no allocation once recorded).
    fn set(&mut self, k: &KSource) {
        match &mut self.src {
            Some(mine) => mine.assign_from(k),
            None => self.src = Some(k.clone()),
        }
        self.valid = true;
    }
}

/// The model with its loads and settings, plus reusable work storage.
#[derive(Debug, Clone)]
pub struct System {
    pub model: Model,
    pub settings: Settings,
    pub load_point: PointLoad,
    /// The load stations (`load_stations`), inner to outer.
    pub stations: Vec<PointLoad>,
    /// The stations of each reduced body stacked into one observer matrix (`station_block`), and for
    /// each station its block and place there (None: a full FE body's station, read through its own
    /// observer).
    station_blocks: Vec<crate::station_block::StationBlock>,
    block_of: Vec<Option<(usize, usize)>>,
    /// Work storage of the blocks' products (2 × the largest block's rows; every entry read is written
    /// first): a zeroed stack array each call showed in the plain scene's count, which has no block.
    block_work: std::cell::RefCell<Vec<f64>>,
    /// The last hub pose formed and the prescribed values it was formed from (`System::hub_pose`).
    hub_cache: std::cell::Cell<Option<([u64; 9], HubPose)>>,
    pub pulse: Option<SceneLoad>,
    mats: Vec<BodyMatrices>,
    /// Boxed: `residual` takes it out and puts it back, a pointer moved rather than the struct copied.
    kkt: Option<Box<SparseKkt>>,
    /// A second K̂ storage, for `consistent_multipliers` (made on first use), so that the step's
    /// factorization survives it.
    kkt_aux: Option<Box<SparseKkt>>,
    rhs: Vec<f64>,
    /// Frame-update work storage: FE values of (z, ż, z̈) before and after, and reduced columns.
    /// Newton increment work vector.
    dz: Vec<f64>,
    /// States no longer needed (`recycle`), reused by `copy_of` so that a step allocates nothing.
    spare: Vec<State>,
    /// What K̂'s factorization holds now, when a step made it (`step` reuses it); none after any
    /// other factorization (`initialize`).
    factored: Factored,
    /// Factorizations of K̂ so far (a diagnostic of the reuse policy).
    pub factorizations: u64,
    /// The boundary nodes as the constraint rows read them, and Φ before a frame update, work storage.
    ends: Ends,
    /// Bᵀλ gathered per boundary node (index 2 body + at_b), work storage of `residual`.
    end_loads: Vec<[f64; 6]>,
    phi_before: Vec<f64>,
    /// Frame gap of each body at the end of a Newton round, work storage of `attempt`.
    gaps: Vec<f64>,
    /// Each updated frame's origin velocity (fixed components), estimated free of the constrained
    /// nodes' alternation at the step's first frame round (`frame_velocities`), work storage of `step`.
    origin_v: Vec<Vector3<f64>>,
    /// The same for node B of each body but the outermost (its own, in its predicted frame), for
    /// ω (Eqs. 49-50).
    end_v: Vec<Vector3<f64>>,
    /// The frames C and K (`mats`) were last formed in.
    formed_at: Vec<Frame>,
    /// A reduced body's A and P for its frame updates through the FE nodes; none for an FE body.
    nodal: Vec<Option<crate::cms::nodal::NodalRoute>>,
    /// Reference positions s3 of each body's FE nodes, for its frame updates.
    node_s3: Vec<Vec<f64>>,
    /// Whether a body has structural damping (C0 ≠ 0; the Section 5 scene has none).
    damped: Vec<bool>,
    /// Work storage of `update_frame`: FE nodal (z, ż, z̈) and their re-expression (column-major,
    /// 6 × nodes rows padded to four for `dense`, 3 columns), and a reduced body's three columns.
    fe_work: Vec<f64>,
    fe_out: Vec<f64>,
    red_work: Vec<f64>,
    /// Scale of the constraint border of K̂.
    cscale: f64,
    /// The root node's rotation rows by coordinate of body 0, (j, ∂φ/∂z_j), when there is a hub inertia.
    hub_columns: Vec<(usize, Vector3<f64>)>,
    /// Each station's observer by column, for its load stiffness in K̂ (`station`).
    station_cols: Vec<StationColumns>,
    /// The relative Newton increments of the last step attempted, in order (a diagnostic: how
    /// Newton converged; across a frame update the equations change).
    pub newton_increments: Vec<f64>,
}

/// A station's observer O gathered by column: every column any row reads, with its six entries, and
/// the columns the rotation rows read, with their three; K̂'s load-stiffness block of the station is
/// −Oᵀ (∂[f; Jᵀ m]/∂φ) O_φ on those columns.
#[derive(Debug, Clone)]
struct StationColumns {
    all: Vec<(usize, [f64; 6])>,
    rot: Vec<(usize, Vector3<f64>)>,
}

impl StationColumns {
    fn new(o: &Observer) -> Self {
        let mut cols: Vec<usize> = o.rows.iter().flatten().map(|e| e.0).collect();
        cols.sort_unstable();
        cols.dedup();
        let entry = |r: usize, j: usize| o.rows[r].iter().filter(|e| e.0 == j).map(|e| e.1).sum::<f64>();
        let all: Vec<(usize, [f64; 6])> = cols.iter().map(|&j| (j, std::array::from_fn(|r| entry(r, j)))).collect();
        let rot = all.iter().filter(|(_, e)| e[3..].iter().any(|v| *v != 0.0)).map(|(j, e)| (*j, Vector3::new(e[3], e[4], e[5]))).collect();
        StationColumns { all, rot }
    }
}

impl System {
    pub fn new(model: Model, settings: Settings, load_point: PointLoad, stations: Vec<PointLoad>, pulse: Option<SceneLoad>) -> Self {
        let mats = model.bodies.iter().map(BodyMatrices::new).collect();
        let n = model.n_dof() + model.n_constraints();
        // A reduced body's frame update goes through its FE nodes (`cms::nodal`): the exact map of the
        // rotation rates (`update_frame`) is per node and not linear in the state, so it has no
        // constant operator in the reduced coordinates.
        let node_s3: Vec<Vec<f64>> = model.bodies.iter().map(|b| (0..b.mesh.nodes()).map(|j| b.mesh.node_s3(j)).collect()).collect();
        let nodal: Vec<_> = model.bodies.iter().zip(&node_s3).map(|(b, node_s3)| b.basis.as_ref().map(|basis| crate::cms::nodal::NodalRoute::new(basis, node_s3))).collect();
        // FE nodal columns padded to four rows (`dense`).
        let nf = model.bodies.iter().map(|b| (6 * b.mesh.nodes()).div_ceil(4) * 4).max().unwrap_or(0);
        let nr = nodal.iter().flatten().map(|r| r.work_len(4)).max().unwrap_or(0);
        let (fe_work, fe_out, red_work) = (vec![0.0; 4 * nf], vec![0.0; 4 * nf], vec![0.0; nr]);
        let damped = model.bodies.iter().map(|b| b.c0.max_abs() > 0.0).collect();
        let hub_columns = if settings.hub_inertia > 0.0 { root_rotation_columns(&model) } else { Vec::new() };
        let station_cols = stations.iter().map(|st| StationColumns::new(&st.observer)).collect();
        let mut station_blocks = Vec::new();
        let mut block_of = vec![None; stations.len()];
        for (k, b) in model.bodies.iter().enumerate().filter(|(_, b)| b.basis.is_some()) {
            let on: Vec<usize> = (0..stations.len()).filter(|&i| stations[i].body == k).collect();
            if on.is_empty() {
                continue;
            }
            for (place, &i) in on.iter().enumerate() {
                block_of[i] = Some((station_blocks.len(), place));
            }
            let observers: Vec<&Observer> = on.iter().map(|&i| &stations[i].observer).collect();
            station_blocks.push(crate::station_block::StationBlock::new(k, on, &observers, b.n));
        }
        let block_work = std::cell::RefCell::new(vec![0.0; 2 * station_blocks.iter().map(|b| b.ld()).max().unwrap_or(0)]);
        let mut sys = System { model, settings, load_point, stations, station_blocks, block_of, block_work, hub_cache: std::cell::Cell::new(None), pulse, mats, kkt: None, kkt_aux: None, rhs: vec![0.0; n], dz: vec![0.0; n], spare: Vec::new(), factored: Factored::default(), factorizations: 0, ends: Ends::default(), end_loads: Vec::new(), phi_before: Vec::new(), gaps: Vec::new(), origin_v: Vec::new(), end_v: Vec::new(), formed_at: Vec::new(), nodal, node_s3, damped, fe_work, fe_out, red_work, cscale: 1.0, hub_columns, station_cols, newton_increments: Vec::new() };
        let order = sys.pattern_order();
        sys.kkt = Some(Box::new(SparseKkt::new(n, &order).expect("the model's K̂ pattern")));
        sys
    }

    /// The entries of K̂ in the order `residual` adds them: the body blocks (M, C, K on each body's
    /// pattern), then for each constraint row its B and Bᵀ entries, then the hub inertia's block.
    fn pattern_order(&self) -> Vec<(usize, usize)> {
        let nd = self.model.n_dof();
        let mut order = Vec::new();
        for (k, b) in self.model.bodies.iter().enumerate() {
            let off = self.model.offsets[k];
            for _ in 0..3 {
                b.mass.for_each(|i, j, _| order.push((off + i, off + j)));
            }
        }
        let frames: Vec<Frame> = (0..self.model.bodies.len()).map(|_| Frame::at_rest(Vector3::zeros(), nalgebra::Matrix3::identity())).collect();
        let z = vec![0.0; nd];
        for i in 0..self.model.n_constraints() {
            let e = self.model.eval_row(i, &frames, &z, &HubPose::fixed(0.0, 0.0));
            for (end, _) in e.grads.iter() {
                let Some(end) = end else { continue };
                let o = self.model.observer(*end);
                let off = self.model.offsets[end.body];
                for row in o.rows.iter() {
                    for &(j, _) in row {
                        order.push((nd + i, off + j));
                        order.push((off + j, nd + i));
                    }
                }
            }
        }
        let off = self.model.offsets[0];
        for (i, _) in &self.hub_columns {
            for (j, _) in &self.hub_columns {
                order.push((off + i, off + j));
            }
        }
        for (st, cols) in self.stations.iter().zip(&self.station_cols) {
            let off = self.model.offsets[st.body];
            for (i, _) in &cols.all {
                for (j, _) in &cols.rot {
                    order.push((off + i, off + j));
                }
            }
        }
        order
    }

    /// The station loads of `inputs` into the state, as `State::station_loads` holds them.
    pub fn set_station_loads(&self, s: &mut State, inputs: &StepInputs) {
        s.station_loads.clear();
        s.station_loads.extend((0..self.stations.len()).map(|i| {
            let (f, m) = (inputs.f_station[i], inputs.m_station[i]);
            [f[0], f[1], f[2], m[0], m[1], m[2]]
        }));
    }

    /// Station i's rotation vector φ at a state and its loads (f, m) in frame components.
    fn station_frame_loads(&self, i: usize, s: &State) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let st = &self.stations[i];
        let phi = st.observer.rotation(self.model.body_slice(st.body, &s.z));
        let l = &s.station_loads[i];
        let (f, m) = crate::station::frame_loads(&s.frames[st.body].r, &phi, &Vector3::new(l[0], l[1], l[2]), &Vector3::new(l[3], l[4], l[5]), self.settings.station_loads_follow);
        (phi, f, m)
    }

    /// Station i's fixed-frame position x̄_c + R x, velocity v_c + R (ω × x + u̇), orientation
    /// R exp(φ̃) and angular velocity R (ω + J(φ) φ̇) at a state (`Frame::point_kinematics` and
    /// `point_rotation` without the accelerations): the motion the outputs report and the loads' power
    /// is taken on.
    pub fn station_kinematics(&self, i: usize, s: &State) -> StationMotion {
        let mut out = None;
        self.for_each_station_kinematics(s, |j| j == i, |_, kin| out = Some(kin));
        out.expect("station i")
    }

    /// `station_kinematics` of the stations i with `want(i)`, handed to `take(i, motion)` in order. A
    /// reduced body's stations are read through its block (u, φ, u̇ and φ̇ of all of them in one
    /// product, taken when its first wanted station comes; a block's stations are consecutive, so each
    /// block is read once), the others through their observers: the same arithmetic whoever asks, so
    /// that the outputs equal, bit for bit, the motion the step's power took.
    pub fn for_each_station_kinematics(&self, s: &State, want: impl Fn(usize) -> bool, mut take: impl FnMut(usize, StationMotion)) {
        let mut work = self.block_work.borrow_mut();
        let vals = &mut work[..];
        let mut read = None;
        for (i, st) in self.stations.iter().enumerate().filter(|(i, _)| want(*i)) {
            let (y, yd) = (self.model.body_slice(st.body, &s.z), self.model.body_slice(st.body, &s.zd));
            let kin = match self.block_of[i] {
                Some((b, k)) => {
                    let blk = &self.station_blocks[b];
                    if read != Some(b) {
                        blk.values2(y, yd, vals);
                        read = Some(b);
                    }
                    let (ld, at) = (blk.ld(), |r: usize| Vector3::new(vals[r], vals[r + 1], vals[r + 2]));
                    self.station_kinematics_from(i, s, [at(6 * k), at(6 * k + 3), at(ld + 6 * k), at(ld + 6 * k + 3)])
                }
                None => {
                    let o = &st.observer;
                    self.station_kinematics_from(i, s, [o.displacement(y), o.rotation(y), o.displacement(yd), o.rotation(yd)])
                }
            };
            take(i, kin);
        }
    }

    /// `station_kinematics` from the station's u, φ, u̇ and φ̇ as its observer reads them.
    fn station_kinematics_from(&self, i: usize, s: &State, [u, phi, ud, phid]: [Vector3<f64>; 4]) -> StationMotion {
        let st = &self.stations[i];
        let f = &s.frames[st.body];
        let x = Vector3::new(0.0, 0.0, st.s3) + u;
        let v = f.vc + f.r * (f.omega.cross(&x) + ud);
        let w = f.r * (f.omega + crate::rotvec::left_jacobian_mul(&phi, &phid));
        (f.xc + f.r * x, v, f.r * crate::frame::rodrigues(&phi), w)
    }

    /// K̂'s load-stiffness blocks of the stations, ak (−Oᵀ ∂[f; Jᵀ m]/∂φ O_φ), in `pattern_order`'s
    /// order; the blocks of stations without a load that depends on φ are skipped.
    fn add_station_stiffness(&self, s: &State, ak: f64, kkt: &mut SparseKkt) {
        for (i, cols) in self.station_cols.iter().enumerate() {
            let n = cols.all.len() * cols.rot.len();
            let l = &s.station_loads[i];
            let live = ak != 0.0 && (l[3..].iter().any(|v| *v != 0.0) || (self.settings.station_loads_follow && l[..3].iter().any(|v| *v != 0.0)));
            if !live {
                kkt.skip(n);
                continue;
            }
            let (phi, f, m) = self.station_frame_loads(i, s);
            let g = crate::station::load_stiffness(&phi, &f, &m, self.settings.station_loads_follow);
            for (_, oi) in &cols.all {
                // p = −ak (∂Q/∂φ)ᵀ O_i: the row's entries are p · O_φ,j.
                let p = Vector3::from_fn(|c, _| -ak * (0..6).map(|r| g[c][r] * oi[r]).sum::<f64>());
                for (_, oj) in &cols.rot {
                    kkt.add(p.dot(oj));
                }
            }
        }
    }

    /// The rigid hub on the hinge (`Settings::hub_inertia`). It turns with the root node about x̄1,
    /// so its moment on the root is −J (ē1 · α_root) ē1, α_root = R (α + ω × φ̇ + φ̈) the root triad's
    /// angular acceleration (`Frame::point_rotation`); about the other axes the bearing carries it.
    /// In frame components, with n = Rᵀ ē1, that is the generalized force −J n nᵀ (α + ω × φ̇ + φ̈) on
    /// the root's φ: a mass J n nᵀ, a gyroscopic term J n (n × ω)ᵀ on φ̇ and the frame's load
    /// −J n nᵀ α, the d/dt of ∂/∂φ̇ of ½ J (ē1 · R(ω + φ̇))². With `kkt`, adds
    /// a_m J g gᵀ + a_c J g qᵀ (g = Oᵀ n, q = Oᵀ (n × ω), O the root's rotation rows).
    fn add_hub_inertia(&self, s: &State, am: f64, ac: f64, r: &mut [f64], kkt: Option<&mut SparseKkt>) {
        let j_hub = self.settings.hub_inertia;
        if self.hub_columns.is_empty() {
            return;
        }
        let f = &s.frames[0];
        let o = &self.model.bodies[0].node_a;
        let n = f.r.transpose() * Vector3::x();
        let (zd, zdd) = (self.model.body_slice(0, &s.zd), self.model.body_slice(0, &s.zdd));
        let acc = n.dot(&(f.alpha + f.omega.cross(&o.rotation(zd)) + o.rotation(zdd)));
        let off = self.model.offsets[0];
        for (j, c) in &self.hub_columns {
            r[off + j] -= j_hub * acc * n.dot(c);
        }
        if let Some(kkt) = kkt {
            let nw = n.cross(&f.omega);
            for (_, ci) in &self.hub_columns {
                let gi = j_hub * n.dot(ci);
                for (_, cj) in &self.hub_columns {
                    kkt.add(gi * (am * n.dot(cj) + ac * nw.dot(cj)));
                }
            }
        }
    }

    fn form_matrices(&mut self, frames: &[Frame]) {
        for (k, b) in self.model.bodies.iter().enumerate() {
            self.mats[k].form(b, &frames[k], self.settings.geometric_stiffness);
        }
        self.formed_at.clear();
        self.formed_at.extend_from_slice(frames);
    }

    /// External generalized forces at the state's time (Eq. 55 load, F_ext, station loads, root
    /// torque), added into f.
    fn add_external(&self, s: &State, inputs: &StepInputs, f: &mut [f64]) {
        let (t, frames) = (s.t, &s.frames[..]);
        let lp = &self.load_point;
        let fr = &frames[lp.body];
        let (local, fixed) = match &self.pulse {
            Some(p) => p.at(t),
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let fl = local + fr.r.transpose() * (fixed + inputs.f_ext);
        let off = self.model.offsets[lp.body];
        let n = self.model.bodies[lp.body].n;
        lp.observer.add_transpose(&[fl[0], fl[1], fl[2], 0.0, 0.0, 0.0], &mut f[off..off + n]);
        let unloaded = |i: usize| s.station_loads[i].iter().all(|v| *v == 0.0);
        for (i, st) in self.stations.iter().enumerate() {
            if self.block_of[i].is_some() || unloaded(i) {
                continue;
            }
            let (phi, fl, ml) = self.station_frame_loads(i, s);
            let off = self.model.offsets[st.body];
            let n = self.model.bodies[st.body].n;
            st.observer.add_transpose(&crate::station::point_force(&phi, &fl, &ml), &mut f[off..off + n]);
        }
        let mut work = self.block_work.borrow_mut();
        for blk in self.station_blocks.iter().filter(|b| !b.stations.iter().all(|&i| unloaded(i))) {
            // Every station's φ in one product, their forces [f; Jᵀ m] stacked, and Oᵀ of them in one.
            let (off, n) = (self.model.offsets[blk.body], self.model.bodies[blk.body].n);
            let (vals, g) = work.split_at_mut(blk.ld());
            blk.values(&s.z[off..off + n], vals);
            for (k, &i) in blk.stations.iter().enumerate() {
                let l = &s.station_loads[i];
                if unloaded(i) {
                    g[6 * k..6 * k + 6].fill(0.0);
                    continue;
                }
                let phi = Vector3::new(vals[6 * k + 3], vals[6 * k + 4], vals[6 * k + 5]);
                let (fl, ml) = crate::station::frame_loads(&s.frames[blk.body].r, &phi, &Vector3::new(l[0], l[1], l[2]), &Vector3::new(l[3], l[4], l[5]), self.settings.station_loads_follow);
                g[6 * k..6 * k + 6].copy_from_slice(&crate::station::point_force(&phi, &fl, &ml));
            }
            // The padding rows past the block's 6 k stay as the last block left them: zero them.
            g[6 * blk.stations.len()..blk.ld()].fill(0.0);
            blk.add_transpose(g, &mut f[off..off + n]);
        }
        if inputs.root_torque != 0.0 {
            let m = frames[0].r.transpose() * (crate::frame::rodrigues(&inputs.hub_theta_end) * Vector3::new(inputs.root_torque, 0.0, 0.0));
            let n0 = self.model.bodies[0].n;
            self.model.bodies[0].node_a.add_transpose(&[0.0, 0.0, 0.0, m[0], m[1], m[2]], &mut f[..n0]);
        }
    }

    /// Fixed-frame position of the load point and the total point force there (scene load + F_ext).
    pub fn load_point_force(&self, s: &State) -> (Vector3<f64>, Vector3<f64>) {
        let lp = &self.load_point;
        let fr = &s.frames[lp.body];
        let (local, fixed) = match &self.pulse {
            Some(p) => p.at(s.t),
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        (self.point_position(lp.body, &lp.observer, lp.s3, s), fr.r * local + fixed + s.f_ext)
    }

    /// Fixed-frame position x̄_c + R (s + u) of a body point read through an observer (`point_kinematics`'
    /// p, without the rates it does not need).
    pub fn point_position(&self, body: usize, o: &Observer, s3: f64, s: &State) -> Vector3<f64> {
        let f = &s.frames[body];
        f.xc + f.r * (Vector3::new(0.0, 0.0, s3) + o.displacement(self.model.body_slice(body, &s.z)))
    }

    /// `State::hub_pose`, formed again only when the prescribed values differ bit for bit from the
    /// last ones: they hold through a step's Newton iterations and frame updates, which read the pose
    /// in every residual and joint closure (with precone, pitch and a turned hub three Rodrigues
    /// rotations a time: 3 % of the turbine blade's instructions).
    pub fn hub_pose(&self, s: &State) -> HubPose {
        let key = [s.psi, s.pitch, s.precone, s.hub_x[0], s.hub_x[1], s.hub_x[2], s.hub_theta[0], s.hub_theta[1], s.hub_theta[2]].map(f64::to_bits);
        match self.hub_cache.get() {
            Some((k, pose)) if k == key => pose,
            _ => {
                let pose = s.hub_pose();
                self.hub_cache.set(Some((key, pose)));
                pose
            }
        }
    }

    /// Power of the external loads and of structural damping at a state; keeps the loaded stations'
    /// motion it takes in the state (`State::station_motion`).
    fn powers(&self, s: &mut State, inputs: &StepInputs) -> (f64, f64) {
        let lp = &self.load_point;
        let fr = &s.frames[lp.body];
        let (local, fixed) = match &self.pulse {
            Some(p) => p.at(s.t),
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let force = fr.r * local + fixed + inputs.f_ext;
        let mut p_ext = force.dot(&self.point_velocity(lp.body, &lp.observer, lp.s3, s));
        let mut motion = std::mem::take(&mut s.station_motion);
        motion.clear();
        motion.resize(s.station_loads.len(), None);
        let loaded = |i: usize| s.station_loads[i].iter().any(|v| *v != 0.0);
        self.for_each_station_kinematics(s, loaded, |i, kin| {
            let l = &s.station_loads[i];
            let (f, m) = (Vector3::new(l[0], l[1], l[2]), Vector3::new(l[3], l[4], l[5]));
            motion[i] = Some(kin);
            let (_, v, q, w) = kin;
            // Blade-frame loads turn with the station: R exp(φ̃) F_b.
            let (f, m) = if self.settings.station_loads_follow { (q * f, q * m) } else { (f, m) };
            p_ext += f.dot(&v) + m.dot(&w);
        });
        s.station_motion = motion;
        if inputs.root_torque != 0.0 {
            let b = &self.model.bodies[0];
            let ma = self.motion(0, &b.node_a, 0.0, s);
            let (_, w, _) = s.frames[0].point_rotation(&ma);
            p_ext += inputs.root_torque * (self.hub_pose(s).r * Vector3::x()).dot(&w);
        }
        let mut p_damp = 0.0;
        for (k, b) in self.model.bodies.iter().enumerate().filter(|(k, _)| self.damped[*k]) {
            let yd = self.model.body_slice(k, &s.zd);
            p_damp += b.c0.quad(yd, yd);
        }
        (p_ext, p_damp)
    }

    /// Fixed-frame velocity of a body point read through an observer (`point_kinematics`' v,
    /// without the rotations and accelerations it does not need).
    fn point_velocity(&self, body: usize, o: &Observer, s3: f64, s: &State) -> Vector3<f64> {
        let f = &s.frames[body];
        let x = Vector3::new(0.0, 0.0, s3) + o.displacement(self.model.body_slice(body, &s.z));
        f.vc + f.r * (f.omega.cross(&x) + o.displacement(self.model.body_slice(body, &s.zd)))
    }

    /// Relative motion of a body point read through an observer.
    pub fn motion(&self, body: usize, o: &Observer, s3: f64, s: &State) -> NodeMotion {
        let y = self.model.body_slice(body, &s.z);
        let yd = self.model.body_slice(body, &s.zd);
        let ydd = self.model.body_slice(body, &s.zdd);
        NodeMotion {
            x: Vector3::new(0.0, 0.0, s3) + o.displacement(y),
            xd: o.displacement(yd),
            xdd: o.displacement(ydd),
            phi: o.rotation(y),
            phid: o.rotation(yd),
            phidd: o.rotation(ydd),
        }
        .with_angular_rates()
    }

    /// Residual of the equations of motion (Eq. 13) and constraints; returns max |Φ| (rotation rows
    /// scaled by the blade length). With `assemble`, also fills K̂ = a_m M + a_c C + a_k K with the
    /// constraint gradients B in its border (Eq. 39).
    fn residual(&mut self, s: &State, inputs: &StepInputs, coef: (f64, f64, f64), assemble: bool) -> f64 {
        let nd = self.model.n_dof();
        let mut r = std::mem::take(&mut self.rhs);
        let mut kkt = self.kkt.take().expect("K̂ storage");
        r.iter_mut().for_each(|v| *v = 0.0);
        let (am, ac, ak) = coef;
        if assemble {
            kkt.begin();
            // The constraint border is scaled to the size of K̂'s diagonal, Δλ = cs μ, so that the
            // saddle-point matrix stays balanced for any Δt (unscaled, 1/(βΔt²) M dwarfs B for small
            // steps and the multipliers lose digits).
            let mut diag = 0.0;
            for (k, b) in self.model.bodies.iter().enumerate() {
                for i in 0..b.n {
                    diag += (am * b.mass.get(i, i) + ac * self.mats[k].c_diag(i) + ak * self.mats[k].k_diag(i)).abs();
                }
            }
            self.cscale = diag / nd as f64;
        }
        let g = self.settings.gravity;
        for (k, b) in self.model.bodies.iter().enumerate() {
            let off = self.model.offsets[k];
            let f = &s.frames[k];
            let rk = &mut r[off..off + b.n];
            b.add_inertial_load(&f.ac_local(), &f.omega, &f.alpha, &(f.r.transpose() * g), rk);
            let (y, yd, ydd) = (self.model.body_slice(k, &s.z), self.model.body_slice(k, &s.zd), self.model.body_slice(k, &s.zdd));
            self.mats[k].sub_products(b, (y, yd, ydd), rk);
            if assemble {
                b.mass.for_each(|_, _, v| kkt.add(am * v));
                self.mats[k].for_each_c(|_, _, v| kkt.add(ac * v));
                self.mats[k].for_each_k(|_, _, v| kkt.add(ak * v));
            }
        }
        self.add_external(s, inputs, &mut r[..nd]);
        let cs = self.cscale;
        let mut worst: f64 = 0.0;
        let hub = self.hub_pose(s);
        let mut ends = std::mem::take(&mut self.ends);
        self.model.fill_ends(&s.z, &s.frames, &mut ends);
        let mut end_loads = std::mem::take(&mut self.end_loads);
        end_loads.clear();
        end_loads.resize(2 * self.model.bodies.len(), [0.0; 6]);
        for i in 0..self.model.n_constraints() {
            let e = self.model.eval_row_at(i, &s.frames, &ends, &hub);
            let scale = if self.model.rows[i].is_position() { 1.0 } else { self.settings.length };
            worst = worst.max(e.value.abs() * scale);
            r[nd + i] = -cs * e.value;
            let lam = s.lam[i];
            for ((end, grad), force) in e.grads.iter().zip(&e.forces) {
                let Some(end) = end else { continue };
                // Bᵀλ is gathered per node and mapped through its observer once, below.
                let g = &mut end_loads[2 * end.body + end.at_b as usize];
                for (gc, c) in g.iter_mut().zip(force) {
                    *gc -= lam * c;
                }
                if assemble {
                    // K̂'s border: the row ∂Φ/∂z, then the column of Bᵀλ (`pattern_order`).
                    let o = self.model.observer(*end);
                    for ((c, f), row) in grad.iter().zip(force).zip(o.rows.iter()) {
                        for &(_, v) in row {
                            kkt.add(cs * c * v);
                            kkt.add(cs * f * v);
                        }
                    }
                }
            }
        }
        for (idx, g) in end_loads.iter().enumerate() {
            let end = End { body: idx / 2, at_b: idx % 2 == 1 };
            let off = self.model.offsets[end.body];
            let n = self.model.bodies[end.body].n;
            self.model.observer(end).add_transpose(g, &mut r[off..off + n]);
        }
        self.add_hub_inertia(s, am, ac, &mut r, assemble.then_some(&mut kkt));
        if assemble {
            self.add_station_stiffness(s, ak, &mut kkt);
        }
        debug_assert!(!assemble || kkt.complete());
        self.rhs = r;
        self.kkt = Some(kkt);
        self.ends = ends;
        self.end_loads = end_loads;
        worst
    }

    /// Records Φ at a state, for `close_joints` with `relative`.
    fn record_constraints(&mut self, s: &State) {
        let hub = self.hub_pose(s);
        self.model.fill_ends(&s.z, &s.frames, &mut self.ends);
        self.phi_before.resize(self.model.n_constraints(), 0.0);
        for i in 0..self.model.n_constraints() {
            self.phi_before[i] = self.model.row_value_at(i, &s.frames, &self.ends, &hub);
        }
    }

    /// max |Φ| over the constraint rows at a state (rotation rows scaled by the blade length), m;
    /// records Φ as `record_constraints` does (the converged state is the one a frame update starts
    /// from).
    fn constraint_violation(&mut self, s: &State) -> f64 {
        self.record_constraints(s);
        (0..self.model.n_constraints()).fold(0.0, |worst: f64, i| {
            let scale = if self.model.rows[i].is_position() { 1.0 } else { self.settings.length };
            worst.max(self.phi_before[i].abs() * scale)
        })
    }

    /// Consistent initial accelerations and multipliers: [M Bᵀ; B 0] [ÿ; λ] = [f − C ẏ − K y; 0].
    ///
    /// With frame updates, the frames are first aligned with the given state as an update would align
    /// them (Eqs. 41-51; a_c and α held, the accelerations follow), so that the first step starts from
    /// the frames' definition instead of making a large update. The first-order re-expression leaves
    /// the joints open by O(Δθ u) (6e-6 m for the clamped blade in its first mode at 0.1 m); that is
    /// closed by the least-strain-energy correction, [K + ε M, Bᵀ; B, 0] Δz = [0; −Φ], which puts the
    /// stiff structure in its quasi-static shape. (Closed in the mass metric instead, the correction is
    /// a local kick that sets the axial and torsional modes, ~1e3 rad/s, ringing undamped at α = 0;
    /// their dephasing made tip x̄1(2 s) wander by ±3e-7 m between Δt = 2.5e-3 and 3e-5 s.)
    pub fn initialize(&mut self, s: &mut State, inputs: &StepInputs) -> Result<(), SolverError> {
        let nd = self.model.n_dof();
        s.station_motion.clear();
        self.set_station_loads(s, inputs);
        self.factored.invalidate();
        s.zdd.iter_mut().for_each(|v| *v = 0.0);
        s.lam.iter_mut().for_each(|v| *v = 0.0);
        s.lam_out.clear();
        if self.settings.steady_start {
            self.steady_state(s, inputs)?;
        }
        // An undeformed blade at rest is aligned with its frames by construction; the update would
        // only add round-off to z (and an initial pitch or hub pose needs z exactly zero).
        let deformed = s.z.iter().chain(s.zd.iter()).any(|v| *v != 0.0);
        if self.settings.update_frames && deformed {
            self.align_frames(s, FrameRates::Held);
            self.form_matrices(&s.frames);
            // ε M only fixes rigid motions K leaves free (a hinge); 1e-4 s⁻² is far below any mode.
            let coef = (1e-4, 0.0, 1.0);
            let tol = 1e-3 * self.settings.newton_tol * self.settings.length;
            if self.residual(s, inputs, coef, true) > tol {
                self.factorize()?;
                for _ in 0..5 {
                    if self.close_joints(s, tol, false)? <= tol {
                        break;
                    }
                }
            }
        }
        self.form_matrices(&s.frames);
        self.residual(s, inputs, (1.0, 0.0, 0.0), true);
        for i in nd..self.rhs.len() {
            self.rhs[i] = 0.0;
        }
        self.factorize()?;
        let x = self.solve()?;
        s.zdd.copy_from_slice(&x[..nd]);
        s.lam.copy_from_slice(&x[nd..]);
        // Generalized-α starts from a_0 = q̈_0 (Arnold & Brüls 2007, Sec. 4).
        s.acc.clear();
        if self.settings.newmark.has_pseudo_acceleration() {
            s.acc.extend_from_slice(&s.zdd);
        }
        self.give_back(x);
        let (pe, pd) = self.powers(s, inputs);
        s.power_ext = pe;
        s.power_damp = pd;
        Ok(())
    }

    /// Updates every frame, inner to outer, from the state's nodes with `rates` (an initial state's
    /// alignment, outside a step).
    fn align_frames(&mut self, s: &mut State, rates: FrameRates) {
        for k in 0..self.model.bodies.len() {
            let spin = self.root_spin(s);
            self.update_frame(k, s, rates, &spin);
        }
    }

    /// The blade's steady state in its frames at the initial instant: z such that ż = z̈ = 0 holds
    /// the equations of motion (Eq. 15) under the frames' rigid motion (the spin's centrifugal load
    /// and softening, Kg) and the initial loads (gravity as it points at t = 0), by Newton's method
    /// on the static residual with the frames following the deflection.
    ///
    /// Started undeformed at speed, a blade is jolted by its centrifugal load: issue 18's blade at
    /// 12 rad/s stretches by 0.30 m at its axial frequency (157 rad/s) and rings edgewise by 0.43 m,
    /// neither damped at α = 0 (on 2 x 10 substructures that ringing doubled within 2 s and Newton
    /// failed at 11.1 s; generalized-α at ρ∞ = 0.852 doubled it too).
    fn steady_state(&mut self, s: &mut State, inputs: &StepInputs) -> Result<(), SolverError> {
        let nd = self.model.n_dof();
        s.zd.iter_mut().for_each(|v| *v = 0.0);
        let tol = self.settings.newton_tol * self.settings.length;
        let mut change = f64::INFINITY;
        for _ in 0..STEADY_ITERATIONS {
            self.form_matrices(&s.frames);
            self.residual(s, inputs, (0.0, 0.0, 1.0), true);
            self.factorize()?;
            let x = self.solve()?;
            for (z, d) in s.z.iter_mut().zip(&x[..nd]) {
                *z += d;
            }
            for (l, d) in s.lam.iter_mut().zip(&x[nd..]) {
                *l += d;
            }
            change = dot(&x[..nd], &x[..nd]).sqrt();
            self.give_back(x);
            if self.settings.update_frames {
                self.align_frames(s, FrameRates::Steady);
            }
            if change <= tol {
                return Ok(());
            }
        }
        Err(SolverError::Step { time: s.t, reason: format!("the steady start (steady_start) did not converge in {STEADY_ITERATIONS} Newton iterations (last change {change:.3e} against {tol:.3e}): the initial loads deflect the blade beyond what its substructures hold; use more substructures, or start undeformed") })
    }

    /// One position-only Newton correction of the constraints with the last factorization of
    /// [K̂ Bᵀ; B 0] (assembled with `coef`): Δz from [0; −Φ], added to z alone (ż, z̈ and λ kept),
    /// when the constraint residual exceeds `tol`. Returns the residual before the correction.
    ///
    /// Only the constraint rows are evaluated: the right-hand side is [0; −cs Φ] with the border scale
    /// of the factorization.
    ///
    /// With `relative`, only the change of Φ since `record_constraints` is closed: a frame update made
    /// before Newton has converged (the first one of a step) must close the gap its re-expression
    /// opened, not the constraint error Newton has yet to remove through Newmark's relations (shifting
    /// z alone by that would put z out of step with ż and z̈: the full Section 5 model at Δt = 2.5 ms
    /// diverged at 17 s that way).
    fn close_joints(&mut self, s: &mut State, tol: f64, relative: bool) -> Result<f64, SolverError> {
        let nd = self.model.n_dof();
        let hub = self.hub_pose(s);
        self.model.fill_ends(&s.z, &s.frames, &mut self.ends);
        let mut phi: f64 = 0.0;
        self.rhs[..nd].iter_mut().for_each(|v| *v = 0.0);
        for i in 0..self.model.n_constraints() {
            let value = self.model.row_value_at(i, &s.frames, &self.ends, &hub);
            let scale = if self.model.rows[i].is_position() { 1.0 } else { self.settings.length };
            let v = if relative { value - self.phi_before[i] } else { value };
            phi = phi.max(v.abs() * scale);
            self.rhs[nd + i] = -self.cscale * v;
        }
        if phi <= tol {
            return Ok(phi);
        }
        let dz = self.solve_with(true)?;
        for (z, d) in s.z.iter_mut().zip(&dz[..nd]) {
            *z += d;
        }
        self.give_back(dz);
        Ok(phi)
    }

    /// Factorizes K̂ as last assembled.
    fn factorize(&mut self) -> Result<(), SolverError> {
        self.factorizations += 1;
        self.kkt.as_mut().expect("K̂ storage").factorize().map_err(|e| SolverError::step(0.0, e))
    }

    /// Solves K̂ Δz = r with the last factorization; returns Δz with the multiplier part unscaled, in
    /// the work vector that `give_back` returns.
    fn solve(&mut self) -> Result<Vec<f64>, SolverError> {
        self.solve_with(false)
    }

    /// `solve`; with `constraints_only`, for a right-hand side that is zero in the equations of motion.
    fn solve_with(&mut self, constraints_only: bool) -> Result<Vec<f64>, SolverError> {
        let nd = self.model.n_dof();
        let mut x = std::mem::take(&mut self.dz);
        x.resize(self.rhs.len(), 0.0);
        x.copy_from_slice(&self.rhs);
        let kkt = self.kkt.as_mut().expect("K̂ storage");
        if constraints_only { kkt.solve_tail(&mut x, nd) } else { kkt.solve(&mut x) }
        for v in x[nd..].iter_mut() {
            *v *= self.cscale;
        }
        if x.iter().any(|v| !v.is_finite()) {
            self.dz = x;
            return Err(SolverError::step(0.0, "singular iteration matrix"));
        }
        Ok(x)
    }

    /// A copy of `s` in recycled storage when there is some.
    pub fn copy_of(&mut self, s: &State) -> State {
        match self.spare.pop() {
            Some(mut c) => {
                c.assign_from(s);
                c
            }
            None => s.clone(),
        }
    }

    /// Keeps a state that is no longer needed for `copy_of` (at most a few).
    pub fn recycle(&mut self, s: State) {
        if self.spare.len() < 4 {
            self.spare.push(s);
        }
    }

    /// Returns the work vector lent out by `solve`.
    fn give_back(&mut self, dz: Vec<f64>) {
        self.dz = dz;
    }

    /// The angular velocity of the blade root's triad, fixed components: the rigid rotation (hub,
    /// azimuth, pitch) whose twist the frames take (`Frame::updated`).
    fn root_spin(&self, s: &State) -> Vector3<f64> {
        let m = self.motion(0, &self.model.bodies[0].node_a, 0.0, s);
        s.frames[0].point_rotation(&m).1
    }

    /// The root node's angular velocity over the step from s0 to s, fixed components: the turn
    /// log(R*₀ᵀ R*) of its triad R* = R exp(φ̃_A) over Δt, the step mean (the frames' twist rate,
    /// `Frame::updated`).
    ///
    /// The root node is held to the hub, and the index-3 trapezoidal rule (α = 0) leaves its
    /// angular velocity an alternating error that nothing damps. Read at the step's end, as
    /// `root_spin` does, it fed the frames' twist rate, and on issue 18's blade at a constant
    /// 12 rad/s (one substructure, Δt = 5e-3 s) the alternation grew from below 1e-6 rad/s at 40 s
    /// to 4 rad/s at 54 s, when Newton failed. The step mean of an alternation is its mean.
    fn root_spin_mean(&self, s0: &State, s: &State) -> Vector3<f64> {
        let node = &self.model.bodies[0].node_a;
        let triad = |x: &State| x.frames[0].r * crate::frame::rodrigues(&node.rotation(self.model.body_slice(0, &x.z)));
        let r0 = triad(s0);
        r0 * spurrier(&(r0.transpose() * triad(s))) / (s.t - s0.t)
    }

    /// Frame gap of body k: max(|u_A|, |u_B⊥|), and |φ̄3| L_k with the paper's frame rates, m.
    fn gap(&self, k: usize, z: &[f64]) -> f64 {
        let b = &self.model.bodies[k];
        let y = self.model.body_slice(k, z);
        // The seven rows it needs (not all twelve of both nodes: node B of the outer body is the tip,
        // whose rows are full for a reduced body).
        let perp = b.node_b.value(0, y).hypot(b.node_b.value(1, y));
        // The frames follow the nodes' mean twist only with the paper's rates (`Frame::updated`).
        let twist = if self.settings.paper_frame_rates { 0.5 * (b.node_a.value(5, y) + b.node_b.value(5, y)).abs() * b.length } else { 0.0 };
        b.node_a.displacement(y).norm().max(perp).max(twist)
    }

    /// The velocities the frames are updated from at this step (`origin_v`, `end_v`): each
    /// constrained boundary node's, with its relative velocity taken as the step mean, (u − u₀)/Δt
    /// in its body's predicted frame, rather than its value at the step's end. Node A of an outer
    /// body is read from the inner body's node B it is joined to, in the inner frame, which turns
    /// with the rotor, so that the mean lags only the elastic motion.
    ///
    /// The index-3 Newmark step leaves an alternating error in constrained velocities that
    /// positions do not carry. Copied into v_c (Eq. 42) and ω (Eqs. 49-50), it moved the frames'
    /// predictions, and with a body turning 0.48 rad a step under them (12 rad/s at Δt = 0.04 s)
    /// the loop grew an edgewise whirl until Newton failed (issue 18, docs/method.md). The frames
    /// are a free choice; they only have to follow the nodes smoothly. The outermost node B, the
    /// free tip, is read as it is.
    fn frame_velocities(&mut self, s0: &State, s: &State) {
        let dt = s.t - s0.t;
        let model = &self.model;
        let mean = |k: usize, node: &crate::substructure::Observer, s3: f64| {
            let (u, u0) = (node.displacement(model.body_slice(k, &s.z)), node.displacement(model.body_slice(k, &s0.z)));
            let z = Vector3::zeros();
            s.frames[k].point_kinematics(&NodeMotion { x: Vector3::new(0.0, 0.0, s3) + u, xd: (u - u0) / dt, xdd: z, phi: z, phid: z, phidd: z }).1
        };
        let nb = model.bodies.len();
        let (mut a, mut b) = (std::mem::take(&mut self.origin_v), std::mem::take(&mut self.end_v));
        b.clear();
        b.extend((0..nb - 1).map(|k| mean(k, &model.bodies[k].node_b, model.bodies[k].length)));
        a.clear();
        a.push(mean(0, &model.bodies[0].node_a, 0.0));
        a.extend_from_slice(&b);
        (self.origin_v, self.end_v) = (a, b);
    }

    /// Updates the frame of body k from its boundary nodes (Eqs. 41-54) and re-expresses the body's
    /// state in the new frame.
    ///
    /// Velocities and accelerations are mapped exactly: the translational ones are linear in the
    /// state; the rotational ones are the rates of the nodes' rotation vectors, mapped through the
    /// angular velocities they stand for (`rotvec`; treated as angular velocities themselves, the map
    /// changed a node's absolute angular velocity by about ½ |φ| times the change of the frame's, and
    /// with the frame's twist rate following its nodes (Eq. 51) that fed back until the step failed
    /// once a substructure bent by 0.1 rad, issue 18). Displacements
    /// and rotations are shifted by the rigid motion between the frames taken to first order,
    /// u' = u − u_A − Δθ × s, φ' = φ − Δθ (Δθ the rotation vector of Rᵀ R'), which the elastic
    /// stiffness does not see. The exact map would turn the chord lengthening of a linear bending
    /// shape, |u_B⊥|²/2L, into axial strain at every update: with EA/L of order 1e9 N/m that is an
    /// energy injection and an axial ringing of the multipliers that grows as Δt shrinks.
    ///
    /// The shift moves the joined nodes by O(Δθ u), which `step` closes by a position-only correction.
    ///
    /// With `FrameRates::StepDifferences` the new origin's velocity is `origin_v`'s estimate.
    fn update_frame(&mut self, k: usize, s: &mut State, rates: FrameRates, spin: &Vector3<f64>) {
        let b = &self.model.bodies[k];
        let old = s.frames[k];
        let (off, n) = (self.model.offsets[k], b.n);
        let nodes = b.mesh.nodes();
        let nf = 6 * nodes;
        // Generalized-α's pseudo-acceleration goes along as a fourth column.
        let cols = if s.acc.is_empty() { 3 } else { 4 };
        // FE nodal values of (z, ż, z̈[, a]), one column each: y = A w for a reduced body (columns
        // `route.a.ld()` apart in `fe_work`), the body's own coordinates for an FE body.
        let route = self.nodal[k].as_ref();
        // The re-expressed columns, `ldo` apart (A's padded column length for a reduced body).
        let ldo = route.map_or(nf, |r| r.a.ld());
        let (fe_work, fe_out) = (&mut self.fe_work[..], &mut self.fe_out[..cols * ldo]);
        // The displacements' map is a rigid shift, which P takes back exactly when P A = I
        // (`NodalRoute::shift`): then only ż', z̈' (and a') go through the nodes.
        let nodal_z = route.is_none_or(|r| !r.shifts_exactly());
        let acc: &[f64] = if cols == 4 { &s.acc[off..off + n] } else { &[] };
        let y: [&[f64]; 4] = match route {
            Some(route) => {
                let ld = route.a.ld();
                if cols == 4 {
                    route.a.mul_cols([&s.z[off..off + n], &s.zd[off..off + n], &s.zdd[off..off + n], acc], fe_work);
                } else {
                    route.a.mul_cols([&s.z[off..off + n], &s.zd[off..off + n], &s.zdd[off..off + n]], fe_work);
                }
                let (c0, rest) = fe_work.split_at(ld);
                let (c1, rest) = rest.split_at(ld);
                let (c2, c3) = rest.split_at(ld);
                [&c0[..nf], &c1[..nf], &c2[..nf], if cols == 4 { &c3[..nf] } else { &[] }]
            }
            None => [&s.z[off..off + n], &s.zd[off..off + n], &s.zdd[off..off + n], acc],
        };
        let v3 = |c: &[f64], i: usize| Vector3::new(c[i], c[i + 1], c[i + 2]);
        let node = |j: usize, s3: f64| {
            let i = 6 * j;
            NodeMotion { x: Vector3::new(0.0, 0.0, s3) + v3(y[0], i), xd: v3(y[1], i), xdd: v3(y[2], i), phi: v3(y[0], i + 3), phid: v3(y[1], i + 3), phidd: v3(y[2], i + 3) }
        };
        let (mut na, mut nb) = (node(0, 0.0), node(nodes - 1, b.length));
        if let FrameRates::StepDifferences { .. } = rates {
            // The relative velocities that give the nodes the estimated absolute ones.
            let relative = |m: &mut NodeMotion, v: Option<&Vector3<f64>>| {
                if let Some(v) = v {
                    m.xd = old.r.transpose() * (v - old.vc) - old.omega.cross(&m.x);
                }
            };
            relative(&mut na, self.origin_v.get(k));
            relative(&mut nb, self.end_v.get(k));
        }
        let new = old.updated(&na.with_angular_rates(), &nb.with_angular_rates(), rates, spin);
        let dtheta = spurrier(&(old.r.transpose() * new.r));
        let shift = na.x;
        let map = old.rates_map(&new);
        {
            let (o0, rest) = fe_out.split_at_mut(ldo);
            let (o1, rest) = rest.split_at_mut(ldo);
            let (o2, o3) = rest.split_at_mut(ldo);
            // `RatesMap::apply` at every node, x = s + u with s = s3 e3; and u' = u − shift − Δθ × s,
            // φ' = φ − Δθ.
            let node_s3 = &self.node_s3[k];
            map.apply_nodes(node_s3, [y[0], y[1], y[2]], [o1, o2]);
            // `apply_nodes` maps the rotation rates as if they were angular velocities; the state's
            // are the rates of rotation vectors (`rotvec`): (φ̇, φ̈) → (Ω, Ω̇) in the old frame, the
            // same affine map (Ω' = cp + Q Ω, Ω̇' = cpp + bx Ω + Q Ω̇: the linear result plus the
            // map of the difference), and back at φ' = φ − Δθ in the new one.
            for j in 0..nodes {
                let i = 6 * j + 3;
                let (phi, phid, phidd) = (v3(y[0], i), v3(y[1], i), v3(y[2], i));
                let (om, omd) = crate::rotvec::angular_rates(&phi, &phid, &phidd);
                let (dv, da) = (om - phid, omd - phidd);
                let om2 = v3(o1, i) + map.q * dv;
                let omd2 = v3(o2, i) + map.bx * dv + map.q * da;
                let (pd, pdd) = crate::rotvec::rotation_vector_rates(&(phi - dtheta), &om2, &omd2);
                o1[i..i + 3].copy_from_slice(pd.as_slice());
                o2[i..i + 3].copy_from_slice(pdd.as_slice());
            }
            // The pseudo-acceleration by the same affine map as z̈, a' = z̈' + L (a − z̈) with L the
            // map's linear part on accelerations (Q for the translations, J(φ')⁻¹ Q J(φ) for the
            // rotations), which keeps the relation (1 − α_m) a + α_m a_n = (1 − α_f) q̈ + α_f q̈_n of the
            // step (its weights sum to one on either side).
            if cols == 4 {
                for j in 0..nodes {
                    let i = 6 * j;
                    let dt_ = v3(y[3], i) - v3(y[2], i);
                    let t = v3(o2, i) + map.q * dt_;
                    o3[i..i + 3].copy_from_slice(t.as_slice());
                    let phi = v3(y[0], i + 3);
                    let dr = crate::rotvec::left_jacobian_mul(&phi, &(v3(y[3], i + 3) - v3(y[2], i + 3)));
                    let r = v3(o2, i + 3) + crate::rotvec::left_jacobian_solve(&(phi - dtheta), &(map.q * dr));
                    o3[i + 3..i + 6].copy_from_slice(r.as_slice());
                }
            }
            if nodal_z {
                let put = |o: &mut [f64], i: usize, v: Vector3<f64>| o[i..i + 3].copy_from_slice(v.as_slice());
                for (j, s3) in node_s3.iter().enumerate() {
                    let (i, u) = (6 * j, v3(y[0], 6 * j));
                    put(o0, i, Vector3::new(u[0] - shift[0] - dtheta[1] * s3, u[1] - shift[1] + dtheta[0] * s3, u[2] - shift[2]));
                    put(o0, i + 3, v3(y[0], i + 3) - dtheta);
                }
            }
        }
        // Back to the body's coordinates; for a reduced body the M-orthogonal projection that keeps the
        // joined nodes exact (exact for a complete basis).
        let State { z, zd, zdd, acc, .. } = s;
        let (z, zd, zdd) = (&mut z[off..off + n], &mut zd[off..off + n], &mut zdd[off..off + n]);
        let acc = if cols == 4 { &mut acc[off..off + n] } else { &mut acc[..0] };
        let (o0, rest) = fe_out.split_at(ldo);
        let (o1, rest) = rest.split_at(ldo);
        let (o2, o3) = rest.split_at(ldo);
        match route {
            Some(route) => {
                let w = &mut self.red_work[..];
                match (nodal_z, cols == 4) {
                    (true, false) => route.project([o0, o1, o2], [z, zd, zdd], w),
                    (true, true) => route.project([o0, o1, o2, o3], [z, zd, zdd, acc], w),
                    (false, false) => {
                        route.shift(&shift, &dtheta, z);
                        route.project([o1, o2], [zd, zdd], w);
                    }
                    (false, true) => {
                        route.shift(&shift, &dtheta, z);
                        route.project([o1, o2, o3], [zd, zdd, acc], w);
                    }
                }
            }
            None => {
                for (x, o) in [z, zd, zdd, acc].into_iter().zip([o0, o1, o2, o3]) {
                    x.copy_from_slice(&o[..x.len()]);
                }
            }
        }
        s.frames[k] = new;
    }

    /// Advances the state by one step of length dt to t_end (Section 4). On error the input state is
    /// untouched (the step works on a copy).
    ///
    /// The step starts from the K̂ factorization the step start's state names (`State::k_source`)
    /// when it holds for this dt (`Settings::reuse_factorization`), rebuilt if this instance holds
    /// another; a step that fails from it is retried from a fresh one, so that reuse never turns a
    /// step that converges into one that does not.
    pub fn step(&mut self, s0: &State, t_end: f64, inputs: &StepInputs) -> Result<State, SolverError> {
        // Steps of one length differ in t_end − t by round-off, which K̂ does not see.
        let dt = t_end - s0.t;
        let source = s0.k_source.as_deref().filter(|k| self.settings.reuse_factorization && (k.dt - dt).abs() <= 1e-9 * dt);
        let reuse = match source {
            Some(k) if self.factored.get() == Some(k) => true,
            Some(k) => self.rebuild_factors(k, inputs).is_ok(),
            None => false,
        };
        match self.attempt(s0, t_end, inputs, !reuse) {
            Err(_) if reuse => self.attempt(s0, t_end, inputs, true),
            r => r,
        }
    }

    /// The iteration matrix of a step of length `dt` at state `s` (Eq. 39) as the step assembles it,
    /// its constraint border scaled by `cscale` (returned too): the border rows and columns divided by
    /// it give the unscaled [K̂ Bᵀ; B 0]. For reports (its condition number); the factorization kept by
    /// the step is left untouched, since the next step refactors from its own source.
    pub fn iteration_matrix(&mut self, s: &State, dt: f64) -> (faer::Mat<f64>, f64) {
        let (a0, a1) = self.settings.newmark.coefficients(dt);
        self.form_matrices(&s.frames);
        self.residual(s, &StepInputs::default(), (a0, a1, 1.0), true);
        self.factored.invalidate();
        (self.kkt.as_ref().expect("K̂ storage").assembled(), self.cscale)
    }

    /// Assembles and factorizes K̂ at its source, as the step that recorded it did.
    fn rebuild_factors(&mut self, k: &KSource, inputs: &StepInputs) -> Result<(), SolverError> {
        self.factored.invalidate();
        let (a0, a1) = self.settings.newmark.coefficients(k.dt);
        self.form_matrices(&k.state.frames);
        self.residual(&k.state, inputs, (a0, a1, 1.0), true);
        self.factorize()?;
        self.factored.set(k);
        Ok(())
    }

    /// One try of `step`, from a fresh factorization of K̂ or the kept one.
    fn attempt(&mut self, s0: &State, t_end: f64, inputs: &StepInputs, fresh: bool) -> Result<State, SolverError> {
        let dt = t_end - s0.t;
        let nm = self.settings.newmark;
        let (a0, a1) = nm.coefficients(dt);
        let mut s = self.copy_of(s0);
        s.t = t_end;
        s.lam_out.clear();
        s.station_motion.clear();
        self.set_station_loads(&mut s, inputs);
        self.newton_increments.clear();
        for f in s.frames.iter_mut() {
            f.predict(dt);
        }
        {
            let State { z, zd, zdd, acc, .. } = &mut s;
            nm.predict(dt, z, zd, zdd, acc);
        }
        s.psi = s0.psi + 0.5 * (s0.psi_rate + inputs.hub_rate_end) * dt;
        s.psi_rate = inputs.hub_rate_end;
        s.pitch = inputs.pitch_end;
        s.hub_x = inputs.hub_x_end;
        s.hub_theta = inputs.hub_theta_end;
        let nd = self.model.n_dof();
        let tol = self.settings.newton_tol;
        let len = self.settings.length;
        let mut iterations = 0;
        let mut updates = 0;
        let mut last_dz = f64::INFINITY;
        let mut prev_dz;
        let mut step_prev_dz = f64::INFINITY;
        let mut refactor = fresh;
        let mut updated_once = false;
        let every_step = self.settings.update_frames && self.settings.frame_update_tol == 0.0;
        let fail = |t: f64, msg: String| SolverError::step(t, msg);
        loop {
            // Newton iteration with the frames held (Eqs. 39-40). The one correction made before the
            // first frame update only places the updated frames, which the equations are then
            // solved in: it uses the step start's C and K (formed already when the last step ended
            // there), unless it assembles K̂, whose source (`State::k_source`) is the predicted state.
            if every_step && !updated_once && !refactor {
                if self.formed_at != s0.frames {
                    self.form_matrices(&s0.frames);
                }
            } else {
                self.form_matrices(&s.frames);
            }
            let mut have_increment = false;
            prev_dz = f64::INFINITY;
            let residual = loop {
                // Modified Newton: K̂ is factorized at the first iteration of a step and again only
                // when the iteration contracts slowly; the residual always uses the current matrices.
                let phi = self.residual(&s, inputs, (a0, a1, 1.0), refactor);
                if refactor {
                    self.factored.invalidate();
                    s.record_k_source(dt);
                    self.factorize().map_err(|e| fail(t_end, e.to_string()))?;
                    self.factored.set(s.k_source.as_deref().expect("recorded"));
                    refactor = false;
                }
                if !phi.is_finite() || self.rhs.iter().any(|v| !v.is_finite()) {
                    return Err(fail(t_end, "the state became non-finite (the step diverged)".into()));
                }
                if iterations >= self.settings.max_iterations {
                    return Err(fail(t_end, format!("Newton did not converge in {} iterations (last relative increment {last_dz:.3e}, constraint residual {phi:.3e} m)", self.settings.max_iterations)));
                }
                let dz = self.solve().map_err(|e| fail(t_end, e.to_string()))?;
                {
                    let State { z, zd, zdd, acc, .. } = &mut s;
                    nm.correct(dt, &dz[..nd], z, zd, zdd, acc);
                }
                for (l, d) in s.lam.iter_mut().zip(&dz[nd..]) {
                    *l += d;
                }
                // Increments relative to the state; increments below what a round-off constraint
                // residual (ε times the blade length; for the multipliers through K̂'s stiffness)
                // produces count as converged. (A constraint residual at round-off, ~4e-15 m, kept
                // asking for the same |Δz| ≈ 5e-14 at every refactorization at newton_tol = 1e-12.)
                let zn = dot(&s.z, &s.z).sqrt().max(1e-3 * len);
                let ln = dot(&s.lam, &s.lam).sqrt().max(self.settings.force_scale);
                let dzz = (dot(&dz[..nd], &dz[..nd]).sqrt() - 1e2 * f64::EPSILON * len).max(0.0);
                let dl = (dot(&dz[nd..], &dz[nd..]).sqrt() - 1e3 * f64::EPSILON * self.cscale * len).max(0.0);
                last_dz = (dzz / zn).max(dl / ln);
                if have_increment && last_dz > REFACTOR_CONTRACTION * prev_dz {
                    refactor = true;
                }
                // Contraction of this increment against the step's previous one (across a frame
                // update too, where the ratio also holds the update's change of the equations and so
                // overestimates the contraction).
                // The step's first increment has no contraction to go by (θ would read 0 and accept
                // any first increment): it is judged by its own size.
                let theta = if step_prev_dz.is_finite() { last_dz / step_prev_dz } else { 1.0 };
                self.newton_increments.push(last_dz);
                step_prev_dz = last_dz;
                self.give_back(dz);
                prev_dz = last_dz;
                iterations += 1;
                // With updates every step, the frames are first updated after one correction, as in the
                // paper's Fig. 3 (c-f): converging in the predicted frames would be wasted, since the
                // updated frames change the equations; convergence is then checked in the updated ones.
                if every_step && !updated_once {
                    break f64::NAN;
                }
                // Converged when the increment is small and the corrected state meets the constraints;
                // only the constraints need evaluating for that (the residual of the equations of
                // motion enters through the increment).
                // The error left after an increment Δz of an iteration contracting by θ is about
                // θ/(1 − θ) |Δz| (Hairer & Wanner, Solving ODEs II, Sec. IV.8, the stopping rule of
                // simplified Newton in RADAU5); |Δz| ≤ tol alone over-solves by 1/θ.
                let remaining = if theta < 0.5 { theta / (1.0 - theta) * last_dz } else { last_dz };
                if remaining <= tol {
                    let phi = self.constraint_violation(&s);
                    if !phi.is_finite() {
                        return Err(fail(t_end, "the state became non-finite (the step diverged)".into()));
                    }
                    if phi <= tol * len {
                        break phi;
                    }
                }
                have_increment = true;
            };
            s.residual = residual;
            // Frame updates (Section 4): every step by default, else when a gap exceeds the tolerance.
            // The first round of an update every step updates whatever the gaps, and the round after
            // it measures them again (and reports those).
            let mut gaps = std::mem::take(&mut self.gaps);
            gaps.clear();
            let measure = !(self.settings.update_frames && self.settings.frame_update_tol == 0.0 && !updated_once);
            gaps.extend((0..self.model.bodies.len()).map(|k| if measure { self.gap(k, &s.z) } else { 0.0 }));
            s.gap = gaps.iter().copied().fold(0.0, f64::max);
            self.gaps = gaps;
            if !self.settings.update_frames {
                break;
            }
            // A converged iteration has just recorded Φ at this state (`constraint_violation`).
            if residual.is_nan() {
                self.record_constraints(&s);
            }
            let mut any = false;
            if !updated_once && !self.settings.paper_frame_rates {
                self.frame_velocities(s0, &s);
            }
            let spin = self.root_spin_mean(s0, &s);
            for k in 0..self.model.bodies.len() {
                let (gap, lk) = (self.gaps[k], self.model.bodies[k].length);
                let need = if self.settings.frame_update_tol == 0.0 {
                    !updated_once || gap > self.settings.frame_gap_tol * lk
                } else {
                    gap > self.settings.frame_update_tol
                };
                if need {
                    // The rates' correction is spread over the time since the frame's last update
                    // (one step when frames are updated every step): divided by one Δt after many
                    // steps of prediction, with `frame_update_tol` > 0, it set α to the whole
                    // accumulated velocity error per step (the free vibration gained 190 % energy
                    // in 2 s at Δt = 2.5e-4 s with 1 mm).
                    let since = t_end - s0.frame_times[k];
                    let rates = if self.settings.paper_frame_rates { FrameRates::NodeAccelerations } else { FrameRates::StepDifferences { dt: since } };
                    self.update_frame(k, &mut s, rates, &spin);
                    s.frame_times[k] = t_end;
                    any = true;
                    updates += 1;
                }
            }
            updated_once = true;
            if !any {
                break;
            }
            // The first-order re-expression opened the joints by O(Δθ u). That is a change of
            // description, not motion: closed by Newton's correction through Newmark's relations it
            // became a velocity γ/(βΔt) Δz, which grows as Δt shrinks (the clamped blade's free
            // vibration gained 0.2 % energy in 2 s at Δt = 1.25e-4 s). The same re-expression of the
            // step's start would carry the same error, so it is closed in z alone, as if the predictor
            // were shifted, with the current factorization.
            self.close_joints(&mut s, 0.0, true).map_err(|e| fail(t_end, e.to_string()))?;
            if updates > 10 * self.model.bodies.len() {
                return Err(fail(t_end, format!("frame updates did not converge (gap {:.3e} m)", s.gap)));
            }
        }
        s.iterations = iterations;
        s.updates = updates;
        s.f_ext = inputs.f_ext;
        s.root_torque = inputs.root_torque;
        let (pe, pd) = self.powers(&mut s, inputs);
        s.work_ext += 0.5 * (s0.power_ext + pe) * dt;
        s.work_damp += 0.5 * (s0.power_damp + pd) * dt;
        s.power_ext = pe;
        s.power_damp = pd;
        Ok(s)
    }
}
