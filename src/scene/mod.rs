//! A configured simulation: blade, root joint, loads and outputs (Section 5 as the default).

pub mod config;
pub mod outputs;
mod speed_range;
mod step_turn;
mod undamped;

pub use config::{BladeSource, Inputs, Integrator, Reduction, RootJoint, SceneConfig, SceneLoad, StationLoadFrame, MAX_PRECONE, MAX_STATIONS};
pub use outputs::{Diagnostics, FrameOutput, Outputs, StationOutput};

use crate::assembly::{End, Model, Partner, Row};
use crate::beam::BladeTable;
use crate::dynamics::{HubRates, PointLoad, Settings, State, StepInputs, System};
use crate::error::SolverError;
use crate::frame::{Frame, rodrigues, spurrier};
use crate::newmark::Newmark;
use crate::substructure::Substructure;
use nalgebra::Vector3;

/// Retries of a failed substep, each halving it.
const MAX_HALVINGS: u32 = 4;

/// Scenes built so far in this process (`Scene::build`).
static BUILDS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// What of a scene changes as it runs: its state, what its speed watch has learnt of the accurate
/// range and whether the step-turn warning was logged. With the scene it was taken of (or a copy),
/// it is a complete FMU state: the model, its matrices and bases do not change once built, and the
/// caches (C and K, K̂'s factorization) are keyed by the state they belong to (`State::k_source`).
/// A master that rolls its FMUs back every step (a hub iteration) copies this instead of the whole
/// scene, which took 0.5 ms a copy for the NREL 5-MW blade with 19 stations (this, a few µs).
#[derive(Debug, Clone)]
pub struct Snapshot {
    build: u64,
    state: State,
    speed: Option<speed_range::Learnt>,
    turn_warned: bool,
    undamped_warned: bool,
}

impl Snapshot {
    /// The dynamic state as numbers (`Scene::state_vector` of the scene it was taken of).
    pub fn state_vector(&self) -> Vec<f64> {
        self.state.to_vec()
    }
}

/// A simulation scene. Cloning it is a complete FMU state; so is a `Snapshot` together with the
/// scene it was taken of.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Which construction this scene (or the scene it is a copy of) came from (`Snapshot`).
    build: u64,
    cfg: SceneConfig,
    sys: System,
    state: State,
    table: BladeTable,
    messages: Vec<String>,
    /// Where the reduced model's constant modes hold (`speed_range`); none for a full FE model.
    speed: Option<speed_range::SpeedWatch>,
    /// Whether the warning that the rotor turns too far a step (`step_turn`) was logged.
    turn_warned: bool,
    /// Whether the warning that the rotor turns without numerical damping (`undamped`) was logged.
    undamped_warned: bool,
    /// Work storage of `outputs` for the boundary nodes (`Model::fill_ends`), so that reading the
    /// outputs allocates nothing (`Model::ends` allocated three vectors a call).
    ends: std::cell::RefCell<crate::assembly::Ends>,
}

/// Reads the blade table a configuration names; `blade_length` (m, 0 = from the files) places the
/// stations of OpenFAST blade files given without a BeamDyn primary file.
pub fn load_blade(src: &BladeSource, blade_length: f64) -> Result<BladeTable, SolverError> {
    let length = (blade_length > 0.0).then_some(blade_length);
    match src {
        BladeSource::Paper => Ok(BladeTable::paper()),
        BladeSource::File(p) => crate::beam::openfast::read_files(std::slice::from_ref(p), length),
        BladeSource::Files(p) => crate::beam::openfast::read_files(p, length),
        BladeSource::Text { name, text } => crate::beam::openfast::parse_texts(&[(name.as_str(), text.as_str())], length),
        BladeSource::Uniform(u) => BladeTable::uniform(u),
    }
}

impl Scene {
    /// Builds the model and its initial state; every parameter is checked first.
    pub fn new(cfg: &SceneConfig) -> Result<Scene, SolverError> {
        cfg.validate()?;
        let table = load_blade(&cfg.blade, cfg.blade_length)?;
        let length = table.length();
        if !(0.0..=length).contains(&cfg.load_radius) {
            return Err(SolverError::param("load_radius", format!("{} m is off the blade [0, {length}] m", cfg.load_radius)));
        }
        let station_radii = cfg.station_radii()?;
        if let Some((i, r)) = station_radii.iter().enumerate().find(|(_, r)| **r > length) {
            return Err(SolverError::param("load_stations", format!("station {} at {r} m is off the blade [0, {length}] m", i + 1)));
        }
        let (nb, ne) = (cfg.substructures, cfg.elements);
        let ls = length / nb as f64;
        let le = ls / ne as f64;
        let damping = 2.0 * cfg.damping_ratio / cfg.damping_omega;
        let hub = cfg.hub_radius;
        // Build outer to inner, so that each substructure knows the centrifugal pull of the blade outboard.
        let mut bodies = Vec::with_capacity(nb);
        let mut q_out = 0.0;
        for k in (0..nb).rev() {
            let r0 = k as f64 * ls;
            bodies.push(Substructure::fe(&table, r0, ne, le, q_out, hub, damping));
            q_out = Substructure::q3_at_root(&table, r0, ne, le, q_out, hub);
        }
        bodies.reverse();
        // Reduction (Section 3): constant modes from the Eq. 56 stiffness at modes_omega.
        let reductions = cfg.reductions()?;
        let selections = cfg.mode_selections()?;
        let omega_modes = cfg.modes_speed();
        let fe_bodies = reductions.iter().any(|r| *r != Reduction::Full).then(|| bodies.clone());
        let mut messages = Vec::new();
        // A load point: the substructure holding the radius (the inner one at an interface) and the
        // position in it.
        let locate = |r: f64| {
            let kb = ((r / ls).ceil() as usize).clamp(1, nb) - 1;
            (kb, r - kb as f64 * ls)
        };
        let (kb, s3) = locate(cfg.load_radius);
        let n_reduced = reductions.iter().filter(|r| **r != Reduction::Full).count().max(1);
        // modes = "auto" weighs the outermost substructure's tip error by its share of the whole
        // blade's static tip x̄1 (`cms::auto_count`): the clamped blade's tip influence, from the FE
        // substructures before any is reduced.
        let any_auto = (0..nb).any(|k| reductions[k] != Reduction::Full && matches!(selections[k], crate::cms::ModeSelection::Auto(_)));
        let influence = if any_auto {
            Some(crate::cms::tip_influence(&bodies, omega_modes, cfg.geometric_stiffness).map_err(|e| SolverError::param("modes", format!("auto: {e}")))?)
        } else {
            None
        };
        for k in 0..nb {
            let interface = match reductions[k] {
                Reduction::Full => continue,
                Reduction::FixedFixed => crate::cms::Interface::FixedFixed,
                Reduction::FixedFree => crate::cms::Interface::FixedFree,
            };
            let mut modes = selections[k];
            if let crate::cms::ModeSelection::Auto(a) = &mut modes {
                a.load_s3 = (k == kb).then_some(s3);
                a.joined_both_ends = interface == crate::cms::Interface::FixedFixed && k + 1 < nb;
                // Fixed-free with substructures outboard: its outboard node carries them to the tip.
                a.tip_lever = (interface == crate::cms::Interface::FixedFree && k + 1 < nb).then(|| (nb - k - 1) as f64 * ls);
                a.target = cfg.tolerance / n_reduced as f64;
            }
            let spec = crate::cms::ReductionSpec { interface, modes, omega_n: omega_modes, geometric_stiffness: cfg.geometric_stiffness, skip_torsion: cfg.skip_torsion_modes };
            let basis = crate::cms::basis_in_blade(&bodies[k], &spec, k + 1 == nb, influence.as_ref().map(|g| g[k].as_slice())).map_err(|e| SolverError::param("modes", format!("substructure {}: {e}", k + 1)))?;
            messages.push(format!(
                "substructure {}: {:?}, {} boundary DOF + {} of {} fixed-interface modes at {omega_modes} rad/s: {:?} rad/s",
                k + 1,
                interface,
                basis.boundary.len(),
                basis.kept.len(),
                basis.interior,
                basis.kept.iter().map(|w| (w * 1000.0).round() / 1000.0).collect::<Vec<_>>()
            ));
            if !basis.joined_deficient.is_empty() {
                // `cms::joined_conditions`: e.g. fixed-free with skip_torsion_modes (no kept mode
                // twists node B) or with fewer than six modes.
                const DOF: [&str; 6] = ["u1", "u2", "u3", "phi1", "phi2", "phi3"];
                let names: Vec<&str> = basis.joined_deficient.iter().map(|&i| DOF[i % 6]).collect();
                let torsion = cfg.skip_torsion_modes && names.contains(&"phi3");
                messages.push(format!(
                    "{}substructure {}: its {} kept mode(s) cannot move the outboard node relative to the inboard one in {} direction(s) (mostly {}){}; a frame update reproduces that node in the other {} and the joint closure takes up the rest",
                    if torsion { "warning: " } else { "" },
                    k + 1,
                    basis.kept.len(),
                    names.len(),
                    names.join(", "),
                    if torsion { ": skip_torsion_modes leaves no mode that twists it, so this fixed-free substructure is rigid in torsion (modes = auto does not estimate that error; a fixed-fixed one keeps the linear twist of its constraint modes)" } else { "" },
                    6 - names.len()
                ));
            }
            if let Some(r) = &basis.auto {
                let target = cfg.tolerance / n_reduced as f64;
                messages.push(format!(
                    "substructure {}: modes = auto, tolerance {:e}: {} modes, truncation estimate {:.2e} {} {:.2e} = tolerance / {n_reduced} reduced substructure(s) (largest for the {} pattern, {} error{}{}); load band {:.3} rad/s, {} mode(s) below the cutoff {} x {:.3} rad/s",
                    k + 1,
                    cfg.tolerance,
                    basis.kept.len(),
                    r.estimate,
                    if r.estimate <= target { "<=" } else { ">" },
                    target,
                    r.worst,
                    match r.output {
                        "tip x1" => "tip x1",
                        _ => "root F1 (inertia of the missing deflection)",
                    },
                    r.share.map_or(String::new(), |s| format!(", its own deflection {:.1} % of the blade's static tip x1", 100.0 * s)),
                    r.estimate_one_fewer.map_or(String::new(), |e| format!("; {e:.2e} with one mode fewer")),
                    r.omega_load,
                    r.below_cutoff,
                    crate::cms::AUTO_CUTOFF,
                    r.omega_load
                ));
                if r.estimate > target {
                    // Only possible when candidates are left out (skip_torsion_modes): with every
                    // interior mode the basis is complete and the estimate 0.
                    messages.push(format!(
                        "warning: substructure {}: modes = auto cannot meet tolerance {:e}: with all {} candidate modes the truncation estimate is {:.2e} > {target:.2e} ({} pattern, {} error; skip_torsion_modes leaves {} torsional mode(s) out); the model runs with those {} modes",
                        k + 1,
                        cfg.tolerance,
                        basis.kept.len(),
                        r.estimate,
                        r.worst,
                        if r.output == "tip x1" { "tip x1" } else { "root F1" },
                        basis.interior - basis.kept.len(),
                        basis.kept.len()
                    ));
                } else if basis.kept.len() == basis.interior {
                    messages.push(format!(
                        "substructure {}: modes = auto keeps all {} interior modes: the substructure is its FE model in other (dense) coordinates, and reduction 'full' for it (reduction_per_substructure) gives the same model at less cost",
                        k + 1,
                        basis.interior
                    ));
                }
            }
            bodies[k] = crate::cms::reduce(&bodies[k], basis);
        }

        let root = End { body: 0, at_b: false };
        let spinning = cfg.root_joint != RootJoint::Hinge;
        let mut rows: Vec<Row> = (0..3).map(|k| Row::RootOnHub { a: root, k, arm: hub, spinning }).collect();
        let (e1, e2, e3) = (Vector3::x(), Vector3::y(), Vector3::z());
        rows.push(Row::Orientation { a: root, na: e2, b: Partner::Hub(e1) });
        rows.push(Row::Orientation { a: root, na: e3, b: Partner::Hub(e1) });
        if cfg.root_joint != RootJoint::Hinge {
            rows.push(Row::Orientation { a: root, na: e2, b: Partner::SpinningHub });
        }
        for k in 0..nb - 1 {
            let (a, b) = (End { body: k, at_b: true }, End { body: k + 1, at_b: false });
            rows.extend((0..3).map(|c| Row::Position { a, b: Some(b), k: c }));
            rows.push(Row::Orientation { a, na: e2, b: Partner::Body(b, e3) });
            rows.push(Row::Orientation { a, na: e3, b: Partner::Body(b, e1) });
            rows.push(Row::Orientation { a, na: e1, b: Partner::Body(b, e2) });
        }
        let model = Model::new(bodies, rows);

        let point_load = |r: f64| {
            let (body, s3) = locate(r);
            PointLoad { body, observer: model.bodies[body].point_observer(s3), s3 }
        };
        let load_point = point_load(cfg.load_radius);
        let stations: Vec<PointLoad> = station_radii.iter().map(|r| point_load(*r)).collect();
        let l = &cfg.load;
        let pulse = cfg.scene_load.then_some(*l);
        let mass: f64 = model.bodies.iter().map(|b| b.mass_total).sum();
        let newmark = match cfg.integrator {
            Integrator::Newmark => Newmark::new(cfg.alpha),
            Integrator::GeneralizedAlpha => Newmark::generalized_alpha(cfg.rho_inf),
        };
        let settings = Settings {
            newmark,
            newton_tol: cfg.newton_tol,
            max_iterations: cfg.max_iterations,
            update_frames: cfg.update_frames,
            frame_update_tol: cfg.frame_update_tol,
            frame_gap_tol: cfg.frame_gap_tol,
            paper_frame_rates: cfg.paper_frame_rates,
            geometric_stiffness: cfg.geometric_stiffness,
            gravity: Vector3::from(cfg.gravity),
            length,
            force_scale: mass * 1e-3,
            hub_inertia: cfg.hub_inertia,
            // The trapezoidal rule's multiplier mode is undamped: a K̂ kept from an earlier step left
            // Newton remainders that excited it to 1e8 N at Δt = 3.125e-4 s on the Section 5 speed-up
            // and into the motion (`tests/solver/root_loads.rs`); refactorized every step, 3e2 N.
            reuse_factorization: cfg.reuse_factorization && !newmark.is_trapezoidal(),
            station_loads_follow: cfg.station_load_frame == StationLoadFrame::Blade,
            steady_start: cfg.steady_start,
        };

        // Initial frames: rigidly rotated by azimuth0 about x̄1 and coned by the precone about the
        // turned x2, spinning at rotor_speed0 about x̄1.
        let r = rodrigues(&Vector3::new(cfg.azimuth0, 0.0, 0.0)) * rodrigues(&Vector3::new(0.0, cfg.precone, 0.0));
        let w = Vector3::new(cfg.rotor_speed0, 0.0, 0.0);
        let frames: Vec<Frame> = model
            .bodies
            .iter()
            .map(|b| {
                let xc = r * Vector3::new(0.0, 0.0, hub + b.root_radius);
                // ω is in moving components: Ω ē1 seen from the coned frame.
                Frame { xc, vc: w.cross(&xc), ac: w.cross(&w.cross(&xc)), r, omega: r.transpose() * w, alpha: Vector3::zeros() }
            })
            .collect();
        let (n, nc) = (model.n_dof(), model.n_constraints());
        let mut state = State {
            t: 0.0,
            frame_times: vec![0.0; frames.len()],
            frames,
            z: vec![0.0; n],
            zd: vec![0.0; n],
            zdd: vec![0.0; n],
            acc: Vec::new(),
            lam: vec![0.0; nc],
            lam_out: Vec::new(),
            psi: cfg.azimuth0,
            psi_rate: if cfg.root_joint == RootJoint::PrescribedSpeed { cfg.rotor_speed0 } else { 0.0 },
            work_ext: 0.0,
            work_damp: 0.0,
            power_ext: 0.0,
            power_damp: 0.0,
            azimuth: cfg.azimuth0,
            iterations: 0,
            updates: 0,
            residual: 0.0,
            gap: 0.0,
            f_ext: Vector3::zeros(),
            root_torque: 0.0,
            k_source: None,
            pitch: 0.0,
            precone: cfg.precone,
            station_loads: vec![[0.0; 6]; station_radii.len()],
            hub_x: Vector3::zeros(),
            hub_theta: Vector3::zeros(),
            station_motion: Vec::new(),
        };
        let speed = fe_bodies.as_ref().and_then(|fe| crate::cms::speed::SpeedCheck::new(fe, &model, speed_range::MODES, reductions.contains(&Reduction::FixedFree))).map(|check| speed_range::SpeedWatch::new(check, state.frames.clone(), state.hub_pose(), omega_modes, cfg.modes.trim().eq_ignore_ascii_case("auto")));
        let mut sys = System::new(model, settings, load_point, stations, pulse);
        sys.initialize(&mut state, &StepInputs::default())?;
        messages.insert(0, format!("flexblade: {nb} substructure(s) x {ne} element(s), {n} DOF, {nc} constraints, blade {length} m, {:.1} kg, hub radius {hub} m, hub inertia {} kg m2", mass, cfg.hub_inertia));
        for (k, note) in table.notes.iter().enumerate() {
            messages.insert(1 + k, format!("blade: {note}"));
        }
        let build = BUILDS.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        let mut scene = Scene { build, cfg: cfg.clone(), sys, state, table, messages, speed: None, turn_warned: false, undamped_warned: false, ends: Default::default() };
        if let Some(mut w) = speed {
            if let Some(m) = w.at_own_speed(&scene) {
                scene.messages.push(m);
            }
            scene.speed = Some(w);
        }
        Ok(scene)
    }

    pub fn config(&self) -> &SceneConfig {
        &self.cfg
    }
    pub fn blade(&self) -> &BladeTable {
        &self.table
    }
    /// The iteration matrix [K̂ cs Bᵀ; cs B 0] a step of length `dt` from the current state assembles,
    /// and its border scale cs (`System::iteration_matrix`; for reports).
    pub fn iteration_matrix(&mut self, dt: f64) -> (faer::Mat<f64>, f64) {
        let s = self.state.clone();
        self.sys.iteration_matrix(&s, dt)
    }

    pub fn system(&self) -> &System {
        &self.sys
    }
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Linear static tip displacement (fixed frame, m) under a fixed-frame force `f` (N) at the load
    /// point, from the assembled model as it stands: Zᵀ Ke Z q = Zᵀ f, y = Z q, Z the null space of the
    /// constraint gradient. The independent reference of the input tests; needs the full FE model
    /// (FE coordinates) with the frames aligned with the fixed frame (a blade at rest, azimuth 0).
    pub fn linear_static_tip(&self, f: [f64; 3]) -> Result<Vector3<f64>, SolverError> {
        use faer::linalg::solvers::Solve;
        let model = &self.sys.model;
        let st = &self.state;
        if model.bodies.iter().any(|b| b.basis.is_some()) {
            return Err(SolverError::param("reduction", "the linear static tip needs the full FE model"));
        }
        if st.frames.iter().any(|fr| (fr.r - nalgebra::Matrix3::identity()).norm() > 1e-12) {
            return Err(SolverError::param("azimuth0", "the linear static tip needs the frames aligned with the fixed frame"));
        }
        let n = model.n_dof();
        let z = crate::analysis::null_space(&crate::analysis::constraint_jacobian(model, &st.frames, &st.z, &st.hub_pose()));
        let mut k = faer::Mat::<f64>::zeros(n, n);
        for (i, b) in model.bodies.iter().enumerate() {
            let off = model.offsets[i];
            b.ke.for_each(|r, c, v| k[(off + r, off + c)] += v);
        }
        // Consistent nodal load of the point force.
        let lp = &self.sys.load_point;
        let mut g = vec![0.0; model.bodies[lp.body].n];
        lp.observer.add_transpose(&[f[0], f[1], f[2], 0.0, 0.0, 0.0], &mut g);
        let mut fv = faer::Mat::<f64>::zeros(n, 1);
        for (j, v) in g.iter().enumerate() {
            fv[(model.offsets[lp.body] + j, 0)] = *v;
        }
        let q = (z.transpose() * &k * &z).partial_piv_lu().solve(&(z.transpose() * &fv));
        let y = &z * &q;
        let last = model.bodies.len() - 1;
        let tip = model.offsets[last] + model.bodies[last].n - 6;
        Ok(Vector3::new(y[(tip, 0)], y[(tip + 1, 0)], y[(tip + 2, 0)]))
    }
    pub fn time(&self) -> f64 {
        self.state.t
    }
    /// Number of generalized coordinates integrated, without the multipliers.
    pub fn n_dof(&self) -> usize {
        self.sys.model.n_dof()
    }

    /// Fixed-base circular frequencies and mode shapes with the Eq. 56 stiffness at rotor speed Ω,
    /// in the scene's frames with the coordinates taken as zero (use a clamped root joint).
    pub fn fixed_base_modes(&self, omega: f64) -> Result<(Vec<f64>, faer::Mat<f64>), SolverError> {
        crate::analysis::fixed_base_modes(&self.sys.model, &self.state.frames, &self.state.hub_pose(), omega, self.cfg.geometric_stiffness)
            .map_err(|e| SolverError::param("modal analysis", e))
    }

    /// Every input finite; no force or moment at a station index beyond `load_stations` (it would act
    /// nowhere).
    fn check_inputs(&self, inputs: &Inputs) -> Result<(), SolverError> {
        /// Σ g(x) over the values in four lanes (a NaN or infinity anywhere, through x · 0, makes the
        /// sum NaN; through |x|, the sum is zero only if every value is).
        fn lanes(v: &[f64], g: impl Fn(f64) -> f64) -> f64 {
            let mut acc = [0.0; 4];
            let chunks = v.chunks_exact(4);
            let tail: f64 = chunks.remainder().iter().map(|x| g(*x)).sum();
            for c in chunks {
                for k in 0..4 {
                    acc[k] += g(c[k]);
                }
            }
            (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
        }
        // The values alone, their names looked up only for the one that fails (building the twelve
        // named pairs cost 1 k instructions a step).
        const NAMES: [&str; 12] = ["F_ext.x1", "F_ext.x2", "F_ext.x3", "root_torque", "rotor_speed_in", "pitch", "hub.x1", "hub.x2", "hub.x3", "hub.theta1", "hub.theta2", "hub.theta3"];
        let (f, x, th) = (inputs.f_ext, inputs.hub_x, inputs.hub_theta);
        let values = [f[0], f[1], f[2], inputs.root_torque, inputs.rotor_speed_in, inputs.pitch, x[0], x[1], x[2], th[0], th[1], th[2]];
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(SolverError::param(NAMES[k], format!("input {} is not finite", values[k])));
        }
        if self.cfg.hub_inertia > 0.0 {
            if let Some(k) = (9..12).find(|&k| values[k] != 0.0) {
                return Err(SolverError::param(NAMES[k], format!("input {} rad turns the hub, which the hub_inertia model does not cover (its axis is the fixed x1); use hub_inertia = 0 with a rotated hub", values[k])));
            }
        }
        let used = self.sys.stations.len();
        // The 192 station values in one branch-free pass (the loop below, a test and a branch a value,
        // was 2.4 k instructions a step: 3 % of the default model's step); it runs only to name the
        // value that fails.
        let flat = |l: &[[f64; 3]; crate::scene::config::MAX_STATIONS]| -> (f64, f64) {
            let v = l.as_flattened();
            (lanes(v, |x| x * 0.0), lanes(&v[3 * used..], f64::abs))
        };
        let ((fin_f, tail_f), (fin_m, tail_m)) = (flat(&inputs.f_station), flat(&inputs.m_station));
        if fin_f == 0.0 && fin_m == 0.0 && tail_f == 0.0 && tail_m == 0.0 {
            return Ok(());
        }
        for (what, unit, loads) in [("F_station", "N", &inputs.f_station), ("M_station", "N m", &inputs.m_station)] {
            for (i, f) in loads.iter().enumerate() {
                for (c, v) in f.iter().enumerate() {
                    let name = || format!("{what}[{}].x{}", i + 1, c + 1);
                    if !v.is_finite() {
                        return Err(SolverError::param(&name(), format!("input {v} is not finite")));
                    }
                    if i >= used && *v != 0.0 {
                        return Err(SolverError::param(&name(), format!("input {v} {unit} at station {} but load_stations gives {used} station(s)", i + 1)));
                    }
                }
            }
        }
        Ok(())
    }

    /// Makes the initial accelerations and multipliers consistent with the inputs that hold from
    /// t = 0 (an importer sets them before ExitInitializationMode). Only valid before the first step.
    pub fn set_initial_inputs(&mut self, inputs: &Inputs) -> Result<(), SolverError> {
        if self.state.t != 0.0 {
            return Err(SolverError::param("initial inputs", "can only be set before the first step"));
        }
        self.check_inputs(inputs)?;
        // The blade starts at the initial pitch: its frames turned about their own x3 axis (the blade
        // axis, so that the frame origins stay), at rest relative to the hub.
        if inputs.pitch != self.state.pitch {
            if self.state.z.iter().chain(self.state.zd.iter()).any(|v| *v != 0.0) {
                return Err(SolverError::param("pitch", "an initial pitch needs the blade undeformed and at rest"));
            }
            let turn = rodrigues(&Vector3::new(0.0, 0.0, inputs.pitch - self.state.pitch));
            for f in self.state.frames.iter_mut() {
                f.r *= turn;
                // ω and α are moving-frame components.
                f.omega = turn.transpose() * f.omega;
                f.alpha = turn.transpose() * f.alpha;
            }
            self.state.pitch = inputs.pitch;
        }
        // ... and at the initial hub pose: moved rigidly with the hub (ω, α are moving components
        // and stay; v_c, a_c and a spin turn with it).
        let (x1, t1) = (Vector3::from(inputs.hub_x), Vector3::from(inputs.hub_theta));
        if x1 != self.state.hub_x || t1 != self.state.hub_theta {
            if self.state.z.iter().chain(self.state.zd.iter()).any(|v| *v != 0.0) {
                return Err(SolverError::param("hub.x, hub.theta", "an initial hub pose needs the blade undeformed and at rest"));
            }
            let (x0, r0) = (self.state.hub_x, rodrigues(&self.state.hub_theta));
            let turn = rodrigues(&t1) * r0.transpose();
            for f in self.state.frames.iter_mut() {
                f.xc = x1 + turn * (f.xc - x0);
                f.vc = turn * f.vc;
                f.ac = turn * f.ac;
                f.r = turn * f.r;
            }
            self.state.hub_x = x1;
            self.state.hub_theta = t1;
        }
        let si = StepInputs { f_ext: Vector3::from(inputs.f_ext), f_station: inputs.f_station, m_station: inputs.m_station, root_torque: inputs.root_torque, hub_rate_end: self.state.psi_rate, pitch_end: inputs.pitch, hub_x_end: x1, hub_theta_end: t1 };
        self.state.f_ext = si.f_ext;
        self.state.root_torque = si.root_torque;
        self.sys.initialize(&mut self.state, &si)
    }

    /// Starts the scene at rest in fixed-base mode `mode` (0 = the lowest) of the non-rotating
    /// constrained model, scaled so that the tip moves `tip_x1` along the outer frame's x1; returns the
    /// mode's circular frequency. Use a clamped root.
    pub fn start_in_fixed_base_mode(&mut self, mode: usize, tip_x1: f64) -> Result<f64, SolverError> {
        let (freqs, modes) = self.fixed_base_modes(0.0)?;
        if mode >= freqs.len() {
            return Err(SolverError::param("mode", format!("{mode} is beyond the {} modes", freqs.len())));
        }
        let m = &self.sys.model;
        let last = m.bodies.len() - 1;
        let n = m.n_dof();
        let column: Vec<f64> = (0..n).map(|i| modes[(i, mode)]).collect();
        let tip = m.bodies[last].node_b.value(0, m.body_slice(last, &column));
        if tip.abs() < 1e-12 {
            return Err(SolverError::param("mode", format!("mode {mode} does not move the tip along x1")));
        }
        let z: Vec<f64> = column.iter().map(|v| v * tip_x1 / tip).collect();
        self.set_initial_coordinates(&z, &vec![0.0; n])?;
        Ok(freqs[mode])
    }

    /// Replaces the body coordinates (for prescribing initial conditions in tests and examples);
    /// accelerations and multipliers are made consistent again.
    pub fn set_initial_coordinates(&mut self, z: &[f64], zd: &[f64]) -> Result<(), SolverError> {
        if z.len() != self.n_dof() || zd.len() != self.n_dof() {
            return Err(SolverError::param("initial coordinates", format!("need {} values", self.n_dof())));
        }
        self.state.z.copy_from_slice(z);
        self.state.zd.copy_from_slice(zd);
        self.sys.initialize(&mut self.state, &StepInputs::default())
    }

    /// Advances by `h` > 0 in ceil(h/dt − 1e-9) equal substeps, landing exactly on time() + h.
    /// Forces and torque are held over the step; the prescribed rotor speed goes linearly from
    /// its previous value to `inputs.rotor_speed_in`. A failed substep is retried as halves (up to
    /// 16ths). On error the scene is left unchanged.
    pub fn advance(&mut self, h: f64, inputs: &Inputs) -> Result<(), SolverError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(SolverError::param("communication step", format!("{h} must be a finite number > 0")));
        }
        self.check_inputs(inputs)?;
        let dt = self.cfg.dt;
        let n = ((h / dt) - 1e-9).ceil().max(1.0) as usize;
        let t0 = self.state.t;
        // On the regular grid (t0 and h multiples of dt) the substep ends are computed as m·dt, so
        // that any communication step that is a multiple of dt gives bit-identical substeps.
        let m0 = (t0 / dt).round();
        let regular = (h - n as f64 * dt).abs() <= 1e-9 * h && (t0 - m0 * dt).abs() <= 1e-9 * dt.max(t0);
        let driven = self.cfg.root_joint == RootJoint::PrescribedSpeed;
        let rate0 = self.state.psi_rate;
        let rate1 = if driven { inputs.rotor_speed_in } else { 0.0 };
        let pitch0 = self.state.pitch;
        let (hx0, ht0) = (self.state.hub_x, self.state.hub_theta);
        let (hx1, ht1) = (Vector3::from(inputs.hub_x), Vector3::from(inputs.hub_theta));
        let _ = dt;
        // The first substep starts from the state itself (a step works on its own copy and leaves
        // its start untouched), the later ones from the substep before.
        let frac = |t: f64| if (t - t0 - h).abs() <= 1e-9 * h { 1.0 } else { (t - t0) / h };
        let si = |t: f64| StepInputs { f_ext: Vector3::from(inputs.f_ext), f_station: inputs.f_station, m_station: inputs.m_station, root_torque: inputs.root_torque, hub_rate_end: rate0 + (rate1 - rate0) * frac(t), pitch_end: pitch0 + (inputs.pitch - pitch0) * frac(t), hub_x_end: hx0 + (hx1 - hx0) * frac(t), hub_theta_end: ht0 + (ht1 - ht0) * frac(t) };
        let mut cur: Option<State> = None;
        let (mut iters, mut updates) = (0, 0);
        for k in 0..n {
            let t_end = if regular {
                (m0 + (k + 1) as f64) * dt
            } else if k + 1 == n {
                t0 + h
            } else {
                t0 + h * (k + 1) as f64 / n as f64
            };
            let next = match Self::substep(&mut self.sys, &mut self.messages, cur.as_ref().unwrap_or(&self.state), t_end, &si, 0) {
                Ok(n) => n,
                Err(SolverError::Step { time, reason }) => {
                    let speed = self.held_speed(cur.as_ref().unwrap_or(&self.state));
                    let mut reason = match self.speed_note(speed) {
                        Some(note) => format!("{reason}; {note}"),
                        None => reason,
                    };
                    for note in [step_turn::note(&self.cfg, speed), undamped::note(&self.cfg, speed)].into_iter().flatten() {
                        reason = format!("{reason}; {note}");
                    }
                    return Err(SolverError::Step { time, reason });
                }
                Err(e) => return Err(e),
            };
            iters += next.iterations;
            updates += next.updates;
            if let Some(old) = cur.replace(next) {
                self.sys.recycle(old);
            }
        }
        let mut s = cur.expect("at least one substep");
        s.iterations = iters;
        s.updates = updates;
        if self.sys.settings.newmark.is_trapezoidal() {
            // The root loads of the trapezoidal rule from the index-1 equations (`multipliers`); the
            // hub inputs move linearly over the communication step, ψ̇ linearly.
            let rates = HubRates { psi_acc: (rate1 - rate0) / h, pitch_rate: (inputs.pitch - pitch0) / h, x_rate: (hx1 - hx0) / h, theta_rate: (ht1 - ht0) / h };
            let t_end = s.t;
            s.lam_out = self.sys.consistent_multipliers(&s, &si(t_end), &rates)?;
        }
        self.update_azimuth(&mut s);
        let old = std::mem::replace(&mut self.state, s);
        self.sys.recycle(old);
        if self.speed.is_some() || !self.turn_warned || !self.undamped_warned {
            let speed = self.held_speed(&self.state);
            if self.speed.is_some() {
                self.check_speed(speed);
            }
            if !self.turn_warned && let Some(note) = step_turn::note(&self.cfg, speed) {
                self.turn_warned = true;
                self.messages.push(format!("warning: {note}"));
            }
            if !self.undamped_warned && let Some(note) = undamped::note(&self.cfg, speed) {
                self.undamped_warned = true;
                self.messages.push(format!("warning: {note}"));
            }
        }
        Ok(())
    }

    /// One substep, retried as two halves on failure.
    fn substep(sys: &mut System, messages: &mut Vec<String>, s: &State, t_end: f64, inputs: &dyn Fn(f64) -> StepInputs, depth: u32) -> Result<State, SolverError> {
        match sys.step(s, t_end, &inputs(t_end)) {
            Ok(n) => Ok(n),
            Err(e) if depth >= MAX_HALVINGS => Err(e),
            Err(e) => {
                let mid = 0.5 * (s.t + t_end);
                let first = Self::substep(sys, messages, s, mid, inputs, depth + 1);
                match first.and_then(|m| Self::substep(sys, messages, &m, t_end, inputs, depth + 1).map(|n| (m, n))) {
                    Ok((m, mut n)) => {
                        n.iterations += m.iterations;
                        n.updates += m.updates;
                        if depth == 0 {
                            messages.push(format!("step to t = {t_end:.6} s retried in smaller substeps after: {e}"));
                        }
                        Ok(n)
                    }
                    // The failure of the step as asked, not only of its last 16th, which alone (a stalled
                    // Newton on a sliver of the step) said little of what went wrong.
                    Err(e2) if depth == 0 => Err(match (e, e2) {
                        (SolverError::Step { time, reason }, SolverError::Step { time: t2, reason: r2 }) => SolverError::Step {
                            time,
                            reason: format!("{reason} (retried in halves down to 1/{} of the step; the smallest piece, to t = {t2:.6} s, failed too: {r2})", 1u32 << MAX_HALVINGS),
                        },
                        (_, e2) => e2,
                    }),
                    Err(e2) => Err(e2),
                }
            }
        }
    }

    /// The rotor speed of a state: the root triad's angular velocity about the hub's x1, rad/s.
    /// The rotor speed the notes judge, rad/s: the prescribed one with the root held to the hub
    /// (root joints 2 and 3), whose node's angular velocity carries the index-3 step's alternation
    /// (a failing step at α = 0 read 34 554 rad/s there against 12 prescribed); the hinge's otherwise.
    fn held_speed(&self, s: &State) -> f64 {
        match self.cfg.root_joint {
            RootJoint::Hinge => self.rotor_speed(s),
            RootJoint::Clamped | RootJoint::PrescribedSpeed => s.psi_rate,
        }
    }

    fn rotor_speed(&self, s: &State) -> f64 {
        let m = self.sys.motion(0, &self.sys.model.bodies[0].node_a, 0.0, s);
        (self.sys.hub_pose(s).r * Vector3::x()).dot(&s.frames[0].point_rotation(&m).1)
    }

    /// Root node triad R* = R exp(φ̃_A) of the innermost substructure.
    fn root_triad(&self, s: &State) -> nalgebra::Matrix3<f64> {
        let b = &self.sys.model.bodies[0];
        s.frames[0].r * rodrigues(&b.node_a.rotation(self.sys.model.body_slice(0, &s.z)))
    }

    fn update_azimuth(&self, s: &mut State) {
        // R_hubᵀ R* R_x3(−pitch) R_x2(−β) is R_x1(ψ) for a rigid root.
        let pose = self.sys.hub_pose(s);
        let q = pose.r.transpose() * self.root_triad(s) * pose.root_turn();
        let e2 = q.column(1);
        let a = e2[2].atan2(e2[1]);
        let prev = s.azimuth;
        let mut d = a - prev.rem_euclid(2.0 * std::f64::consts::PI);
        d = (d + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        s.azimuth = prev + d;
    }

    /// Every output: `loads_and_motion` with its `diagnostics`.
    pub fn outputs(&self) -> Outputs {
        let mut o = self.loads_and_motion();
        o.set_diagnostics(&self.diagnostics());
        o
    }

    /// The outputs without the mass integrals of `diagnostics` (kinetic_energy, strain_energy,
    /// angular_momentum and inertia_x1 are NaN, not computed): the loads, the motion and the
    /// solver's counts, at about a third of the cost of `outputs` (callgrind, Section 5, 33-DOF
    /// model: 3.9 k instructions against 12 k), for a caller that reads no energies.
    pub fn loads_and_motion(&self) -> Outputs {
        let s = &self.state;
        let m = &self.sys.model;
        let nb = m.bodies.len();
        let last = nb - 1;
        let lb = &m.bodies[last];
        let tip = self.sys.point_position(last, &lb.node_b, lb.length, s);
        let b0 = &m.bodies[0];
        let root_m = self.sys.motion(0, &b0.node_a, 0.0, s);
        let (root_p, _, _) = s.frames[0].point_kinematics(&root_m);
        let (q, wroot, _) = s.frames[0].point_rotation(&root_m);
        let length = self.table.length();
        let d = tip - (root_p + q.column(2) * length);
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let pose = self.sys.hub_pose(s);
        // The rotor axis: the hub's x1, through the hub centre.
        let axis = pose.r * Vector3::x();
        let mut ends = self.ends.borrow_mut();
        m.fill_ends(&s.z, &s.frames, &mut ends);
        let ends = &*ends;
        // The trapezoidal rule's root loads are its consistent multipliers (`State::lam_out`).
        let lam = if s.lam_out.is_empty() { &s.lam } else { &s.lam_out };
        for (i, row) in m.rows.iter().enumerate() {
            match row {
                Row::RootOnHub { .. } => {
                    force += m.hub_force(i, lam[i], &s.frames);
                    moment += m.hub_moment(i, lam[i], &s.frames, ends, &pose);
                }
                Row::Orientation { .. } => moment += m.hub_moment(i, lam[i], &s.frames, ends, &pose),
                _ => {}
            }
        }
        let (lp, lf) = self.sys.load_point_force(s);
        let frames = s.frames.iter().map(|f| FrameOutput { theta: spurrier(&f.r).into(), omega: f.omega.into(), alpha: f.alpha.into() }).collect();
        Outputs {
            time: s.t,
            tip: tip.into(),
            tip_flap: d.dot(&q.column(0)),
            tip_edge: d.dot(&q.column(1)),
            root_force: force.into(),
            root_moment: moment.into(),
            root_m_flap: moment.dot(&q.column(1)),
            root_m_edge: -moment.dot(&q.column(0)),
            kinetic_energy: f64::NAN,
            strain_energy: f64::NAN,
            external_work: s.work_ext,
            damping_work: s.work_damp,
            angular_momentum: f64::NAN,
            rotor_speed: axis.dot(&wroot),
            inertia_x1: f64::NAN,
            rotor_azimuth: s.azimuth,
            frames,
            constraint_residual: s.residual,
            newton_iterations: s.iterations,
            frame_updates: s.updates,
            frame_gap: s.gap,
            load_point: lp.into(),
            load_force: lf.into(),
            stations: self.station_outputs(),
        }
    }

    /// The root force from the step's own multipliers (`State::lam`), fixed frame, N: the output
    /// `root_force` before the trapezoidal rule's consistent multipliers replace them (a diagnostic).
    pub fn raw_root_force(&self) -> [f64; 3] {
        let s = &self.state;
        let m = &self.sys.model;
        let mut force = Vector3::zeros();
        for (i, row) in m.rows.iter().enumerate() {
            if let Row::RootOnHub { .. } = row {
                force += m.hub_force(i, s.lam[i], &s.frames);
            }
        }
        force.into()
    }

    /// The motion of every load station (`StationOutput`).
    pub fn station_outputs(&self) -> Vec<StationOutput> {
        // The step's power took the loaded stations' motion at this state already; the others are
        // read now, each reduced body's at once.
        let cached = |i: usize| self.state.station_motion.get(i).copied().flatten();
        let mut motion: Vec<_> = (0..self.sys.stations.len()).map(cached).collect();
        self.sys.for_each_station_kinematics(&self.state, |i| cached(i).is_none(), |i, kin| motion[i] = Some(kin));
        motion
            .into_iter()
            .map(|m| {
                let (x, v, q, w) = m.expect("every station read");
                StationOutput { x: x.into(), v: v.into(), dcm: std::array::from_fn(|k| q.column(k).into()), omega: w.into() }
            })
            .collect()
    }

    /// The outputs from the mass integrals (`Substructure::moments`): kinetic and strain energy,
    /// angular momentum about the rotor axis and the rigid inertia about it.
    pub fn diagnostics(&self) -> Diagnostics {
        let s = &self.state;
        let m = &self.sys.model;
        let pose = self.sys.hub_pose(s);
        // The rotor axis: the hub's x1, through the hub centre.
        let axis = pose.r * Vector3::x();
        let (mut ke, mut se, mut h1, mut inertia_x1) = (0.0, 0.0, 0.0, 0.0);
        for (k, b) in m.bodies.iter().enumerate() {
            let f = &s.frames[k];
            let (y, yd) = (m.body_slice(k, &s.z), m.body_slice(k, &s.zd));
            let vl = f.r.transpose() * f.vc;
            let mom = b.moments(y, yd);
            ke += b.kinetic_energy(&vl, &f.omega, &mom);
            se += 0.5 * b.ke.quad(y, y);
            let (p, h) = b.momenta(&vl, &f.omega, &mom);
            let arm = f.xc - pose.x;
            h1 += axis.dot(&(arm.cross(&(f.r * p)) + f.r * h));
            // A rigid spin at 1 rad/s about the rotor axis in the current shape: v_c = ē × (x̄_c − x̄_hub),
            // no elastic rates.
            let (p, h) = b.momenta(&(f.r.transpose() * axis.cross(&arm)), &(f.r.transpose() * axis), &mom.at_rest());
            inertia_x1 += axis.dot(&(arm.cross(&(f.r * p)) + f.r * h));
        }
        // The rigid hub of the hinge turns with the root triad (`System::add_hub_inertia`).
        let j_hub = self.cfg.hub_inertia;
        if j_hub > 0.0 {
            let root_m = self.sys.motion(0, &m.bodies[0].node_a, 0.0, s);
            let w1 = axis.dot(&s.frames[0].point_rotation(&root_m).1);
            ke += 0.5 * j_hub * w1 * w1;
            h1 += j_hub * w1;
            inertia_x1 += j_hub;
        }
        Diagnostics { kinetic_energy: ke, strain_energy: se, angular_momentum: h1, inertia_x1 }
    }

    /// The complete dynamic state as numbers (for FMU state serialization).
    pub fn state_vector(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// Restores a state produced by `state_vector` of a scene with the same configuration.
    pub fn set_state_vector(&mut self, v: &[f64]) -> Result<(), SolverError> {
        let m = &self.sys.model;
        let state = State::from_vec(v, m.bodies.len(), m.n_dof(), m.n_constraints()).map_err(SolverError::State)?;
        let want = if self.sys.settings.newmark.has_pseudo_acceleration() { m.n_dof() } else { 0 };
        if state.acc.len() != want {
            return Err(SolverError::State(format!("the state holds a pseudo-acceleration of length {}, this scene's integrator needs {want}", state.acc.len())));
        }
        self.state = state;
        Ok(())
    }

    /// What of the scene changes as it runs (`Snapshot`).
    pub fn snapshot(&self) -> Snapshot {
        Snapshot { build: self.build, state: self.state.clone(), speed: self.speed.as_ref().map(|w| w.learnt()), turn_warned: self.turn_warned, undamped_warned: self.undamped_warned }
    }

    /// Whether `s` was taken of this scene or of a copy of it, so that `restore` puts it back
    /// exactly; a snapshot of another scene needs one built with the same configuration.
    pub fn holds(&self, s: &Snapshot) -> bool {
        s.build == self.build
    }

    /// Puts the scene back where `snapshot` was taken, in this scene or in one built with the same
    /// configuration; a snapshot whose shape does not fit is refused and the scene left as it is.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), SolverError> {
        let m = &self.sys.model;
        let (n, nc, here) = (m.n_dof(), m.n_constraints(), &self.state);
        let fits = s.state.frames.len() == here.frames.len()
            && [&s.state.z, &s.state.zd, &s.state.zdd].iter().all(|v| v.len() == n)
            && s.state.lam.len() == nc
            && s.state.acc.len() == here.acc.len()
            && s.state.station_loads.len() == here.station_loads.len()
            && s.speed.is_some() == self.speed.is_some();
        if !fits {
            return Err(SolverError::State("the snapshot is of a scene of another configuration".into()));
        }
        self.state = s.state.clone();
        if let (Some(w), Some(l)) = (self.speed.as_mut(), s.speed) {
            w.set_learnt(l);
        }
        self.turn_warned = s.turn_warned;
        self.undamped_warned = s.undamped_warned;
        Ok(())
    }

    /// Takes the informational messages gathered since the last call (for the importer's logger).
    pub fn take_messages(&mut self) -> Vec<String> {
        std::mem::take(&mut self.messages)
    }
}
