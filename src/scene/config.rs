//! The configuration of a simulation scene. `SceneConfig::default()` is the paper's Section 5 example.

use crate::error::SolverError;
pub use crate::loads::SceneLoad;

/// How the blade root is held (Section 5 uses the hinge).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootJoint {
    /// Five constraints: root position fixed, rotation free about the fixed x̄1 axis (Section 5).
    Hinge = 1,
    /// Six constraints: position and rotation fixed.
    Clamped = 2,
    /// Hinge plus a rheonomic rotation about x̄1 at a prescribed rotor speed (`Inputs::rotor_speed_in`).
    PrescribedSpeed = 3,
}

impl RootJoint {
    pub fn from_code(code: i64) -> Result<Self, SolverError> {
        match code {
            1 => Ok(RootJoint::Hinge),
            2 => Ok(RootJoint::Clamped),
            3 => Ok(RootJoint::PrescribedSpeed),
            _ => Err(SolverError::param("root_joint", format!("{code} is not one of 1 (hinge), 2 (clamped), 3 (prescribed rotor speed)"))),
        }
    }
}

/// The components `F_station` and `M_station` are given in (`station_load_frame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationLoadFrame {
    /// Fixed-frame components (dead loads; what AeroDyn's load mesh gives).
    Fixed = 0,
    /// Components along the station's deformed blade frame (the root frame turned by the elastic
    /// rotation at the station): follower loads, as a blade-element code gives them.
    Blade = 1,
}

impl StationLoadFrame {
    pub fn from_code(code: i64) -> Result<Self, SolverError> {
        match code {
            0 => Ok(StationLoadFrame::Fixed),
            1 => Ok(StationLoadFrame::Blade),
            _ => Err(SolverError::param("station_load_frame", format!("{code} is not one of 0 (fixed-frame components), 1 (the station's blade frame)"))),
        }
    }
}

/// Largest |`precone`|, rad (20°; the NREL 5-MW rotor has 2.5°).
pub const MAX_PRECONE: f64 = 0.35;

/// The model of each substructure (Section 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reduction {
    /// The full FE model.
    Full = 0,
    /// Craig-Bampton: constraint modes plus fixed-fixed interface modes.
    FixedFixed = 1,
    /// Constraint modes plus fixed-free interface modes.
    FixedFree = 2,
}

impl Reduction {
    pub fn from_code(code: i64) -> Result<Self, SolverError> {
        match code {
            0 => Ok(Reduction::Full),
            1 => Ok(Reduction::FixedFixed),
            2 => Ok(Reduction::FixedFree),
            _ => Err(SolverError::param("reduction", format!("{code} is not one of 0 (full FE), 1 (fixed-fixed), 2 (fixed-free)"))),
        }
    }
}

/// The time integrator (`newmark`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// The paper's Newmark with numerical damping `alpha` (Eqs. 39-40).
    Newmark = 0,
    /// Generalized-α (Chung & Hulbert 1993) in Arnold & Brüls' (2007) form for constrained systems,
    /// with spectral radius `rho_inf` at infinite frequency.
    GeneralizedAlpha = 1,
}

impl Integrator {
    pub fn from_code(code: i64) -> Result<Self, SolverError> {
        match code {
            0 => Ok(Integrator::Newmark),
            1 => Ok(Integrator::GeneralizedAlpha),
            _ => Err(SolverError::param("integrator", format!("{code} is not one of 0 (the paper's Newmark with alpha), 1 (generalized-alpha with rho_inf)"))),
        }
    }
}

/// Where the blade's section table comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum BladeSource {
    /// The built-in default blade of Section 5 (`resources/paper_blade.csv`).
    Paper,
    /// A blade file on disk: the project's CSV, or an OpenFAST ElastoDyn blade, BeamDyn blade or
    /// BeamDyn primary file (detected by content, see `beam::openfast`).
    File(std::path::PathBuf),
    /// Several OpenFAST files that together describe one blade (e.g. an ElastoDyn blade file and a
    /// BeamDyn primary file), see `beam::openfast`.
    Files(Vec<std::path::PathBuf>),
    /// A table given as text, with a name used in error messages.
    Text { name: String, text: String },
    /// A uniform test blade.
    Uniform(crate::beam::table::UniformBlade),
}

/// A configured simulation. Every field is documented with its default.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneConfig {
    /// The blade table. (default: the paper blade)
    pub blade: BladeSource,
    /// Root joint. (default: hinge)
    pub root_joint: RootJoint,
    /// Number of substructures along the blade, ≥ 1. (default: 2)
    pub substructures: usize,
    /// Elements per substructure, ≥ 1. (default: 10)
    pub elements: usize,
    /// Newmark numerical damping α in [0, 0.5] (Eq. 39); with `integrator` Newmark. (default: 0.08)
    pub alpha: f64,
    /// With updates every step, the frames are iterated until each gap is below this times its
    /// substructure length; not an FMU parameter (convergence studies tighten it). (default: 1e-6)
    pub frame_gap_tol: f64,
    /// Time integrator. (default: Newmark, the paper's)
    pub integrator: Integrator,
    /// Generalized-α's spectral radius at infinite frequency, in [0, 1]: 1 is the trapezoidal rule
    /// (Newmark at α = 0), (1 − α)/(1 + α) damps the highest frequencies as Newmark at α does
    /// (0.852 for α = 0.08); with `integrator` generalized-α. (default: 0.852)
    pub rho_inf: f64,
    /// Largest internal time step, s, > 0. (default: 0.02)
    pub dt: f64,
    /// Relative Newton tolerance on residual and increment, > 0. (default: 1e-8)
    pub newton_tol: f64,
    /// Newton iteration cap per step (frame updates included), ≥ 1. (default: 30)
    pub max_iterations: usize,
    /// Stiffness-proportional damping ratio at `damping_omega`, in [0, 1). (default: 0)
    pub damping_ratio: f64,
    /// Reference circular frequency of the damping ratio, rad/s, > 0. (default: 5.15)
    pub damping_omega: f64,
    /// Gravity, fixed-frame components, m/s². (default: 0)
    pub gravity: [f64; 3],
    /// Apply the Section 5 load of Eq. 55. (default: true)
    pub scene_load: bool,
    /// The Eq. 55 constants.
    pub load: SceneLoad,
    /// Radius of the scene load and of `F_ext`, m from the root along the blade. (default: 29.12)
    pub load_radius: f64,
    /// Radii of the load stations of `Inputs::f_station`, m from the root along the blade: at most
    /// `MAX_STATIONS` numbers, comma or space separated, strictly increasing, each on the blade (checked
    /// when the scene is built). Empty: no stations. (default: empty)
    pub load_stations: String,
    /// What `F_station` and `M_station` components are along. (default: fixed frame)
    pub station_load_frame: StationLoadFrame,
    /// Precone β, rad, |β| ≤ `MAX_PRECONE`: the root frame is R_hub · R_x1(ψ) · R_x2(β) · R_x3(pitch),
    /// so that β > 0 tilts the blade towards +x̄1 (downwind); `hub_radius` is measured along the
    /// coned blade axis. (default: 0)
    pub precone: f64,
    /// Update the moving frames (Eqs. 41-54). (default: true)
    pub update_frames: bool,
    /// Update a frame only when |u_A| or |u_B| exceeds this, m; 0 updates every step. (default: 0)
    pub frame_update_tol: f64,
    /// Include the centrifugal geometric stiffness Kg of Eq. 9. (default: true)
    pub geometric_stiffness: bool,
    /// Initial rotor speed about x̄1, rad/s. (default: 0)
    pub rotor_speed0: f64,
    /// Start from the blade's steady state at `rotor_speed0` and the initial loads (deflected, at rest
    /// in its frames) instead of undeformed; root joints 2 and 3 only (a hinge has no steady state
    /// under a torque). (default: false)
    pub steady_start: bool,
    /// Model of every substructure. (default: Craig-Bampton fixed-fixed, the paper's 33-DOF model,
    /// the cheapest that follows the full FE model of Section 5 within 0.1 %; `full_fe()` for 132 DOF)
    pub reduction: Reduction,
    /// Take the updated frames' origin acceleration and angular acceleration from the boundary nodes'
    /// accelerations, as the paper's Eqs. 43 and 52-54 do, instead of from the change of the frame's
    /// velocities over the step (`frame::FrameRates`). For stability studies. (default: false)
    pub paper_frame_rates: bool,
    /// Overrides `reduction` per substructure, inner to outer, e.g. "ff,full,fr". (default: empty)
    pub reduction_per_substructure: String,
    /// Fixed-interface modes per reduced substructure: N integers (inner to outer), one integer for
    /// all, "all", or "auto" (the fewest whose truncation estimate meets `tolerance`, see
    /// `cms::auto_count`); empty means the paper's choice ("3,12" fixed-fixed, "9,12" fixed-free with two
    /// substructures), else 12 each. (default: empty)
    pub modes: String,
    /// Keep the modes below this circular frequency instead (Eq. 26), rad/s; 0 = off. (default: 0)
    pub mode_cutoff: f64,
    /// Rotor speed at which the modes are computed (Eq. 56), rad/s; None means Omega_n with the
    /// scene load and |rotor_speed0| without (`modes_speed`; the FMU parameter `modes_omega` maps a
    /// negative value to None). (default: None)
    pub modes_omega: Option<f64>,
    /// Relative accuracy asked of `modes = "auto"`, in (0, 1): the RMS error of tip x̄1 and root F1
    /// against the full FE model with the same mesh, Δt and α. Unused otherwise. (default: 1e-2)
    pub tolerance: f64,
    /// Leave torsion-dominated modes out of the mode set. (default: false)
    pub skip_torsion_modes: bool,
    /// Initial rotor azimuth about x̄1, rad. (default: 0)
    pub azimuth0: f64,
    /// Distance of the blade root from the rotation axis, m, ≥ 0: the root sits at R(ψ)·(0, 0,
    /// hub_radius) on a rigid, massless hub whose centre is the hinge at the origin. It enters the
    /// frame origins (hence the centrifugal inertia terms) and Kg; `load_radius` stays measured
    /// from the blade root. (default: 0)
    pub hub_radius: f64,
    /// Blade length for OpenFAST blade files given without a BeamDyn primary file, m; 0 = from the
    /// files. (default: 0)
    pub blade_length: f64,
    /// Inertia J_hub of a rigid hub about x̄1, kg m², ≥ 0: on the hinge it turns with the blade root
    /// (its kinetic energy ½ J_hub (ē1 · ω_root)² acts on the root node's rotation). Only with the
    /// hinge root joint: a clamped or driven hub's motion is prescribed, so its inertia would do
    /// nothing. (default: 0)
    pub hub_inertia: f64,
    /// Keep the Newton iteration matrix's factorization across steps and refactorize only when
    /// Newton contracts slowly (`dynamics::REFACTOR_CONTRACTION`); false refactorizes at every step.
    /// The solution is the same within the Newton tolerance. Not an FMU parameter; the trapezoidal
    /// rule (α = 0, ρ∞ = 1) refactorizes every step whatever this says, since its undamped multiplier
    /// mode amplifies what a reused K̂ leaves (`tests/solver/root_loads.rs`). (default: true)
    pub reuse_factorization: bool,
}

impl Default for SceneConfig {
    fn default() -> Self {
        SceneConfig {
            blade: BladeSource::Paper,
            root_joint: RootJoint::Hinge,
            substructures: 2,
            elements: 10,
            alpha: 0.08,
            frame_gap_tol: 1e-6,
            integrator: Integrator::Newmark,
            rho_inf: 0.852,
            dt: 0.02,
            newton_tol: 1e-8,
            max_iterations: 30,
            damping_ratio: 0.0,
            damping_omega: 5.15,
            gravity: [0.0; 3],
            scene_load: true,
            load: SceneLoad::default(),
            load_radius: 29.12,
            load_stations: String::new(),
            station_load_frame: StationLoadFrame::Fixed,
            precone: 0.0,
            update_frames: true,
            frame_update_tol: 0.0,
            geometric_stiffness: true,
            rotor_speed0: 0.0,
            steady_start: false,
            azimuth0: 0.0,
            reduction: Reduction::FixedFixed,
            paper_frame_rates: false,
            reduction_per_substructure: String::new(),
            modes: String::new(),
            mode_cutoff: 0.0,
            modes_omega: None,
            tolerance: 1e-2,
            skip_torsion_modes: false,
            hub_radius: 0.0,
            blade_length: 0.0,
            hub_inertia: 0.0,
            reuse_factorization: true,
        }
    }
}

fn finite(name: &str, v: f64) -> Result<(), SolverError> {
    if v.is_finite() { Ok(()) } else { Err(SolverError::param(name, format!("{v} is not a finite number"))) }
}

impl SceneConfig {
    /// Checks every parameter against its range (the blade's own checks happen when it is read).
    pub fn validate(&self) -> Result<(), SolverError> {
        if self.substructures < 1 {
            return Err(SolverError::param("substructures", "must be at least 1"));
        }
        if self.elements < 1 {
            return Err(SolverError::param("elements", "must be at least 1 per substructure"));
        }
        if self.steady_start && self.root_joint == RootJoint::Hinge {
            return Err(SolverError::param("steady_start", "needs root_joint 2 (clamped) or 3 (prescribed rotor speed): a hinge has no steady state under a torque; start undeformed, or prescribe the speed".to_string()));
        }
        if !(self.frame_gap_tol > 0.0 && self.frame_gap_tol < 1.0) {
            return Err(SolverError::param("frame_gap_tol", format!("{} is outside (0, 1)", self.frame_gap_tol)));
        }
        finite("rho_inf", self.rho_inf)?;
        if !(0.0..=1.0).contains(&self.rho_inf) {
            return Err(SolverError::param("rho_inf", format!("{} is outside [0, 1]", self.rho_inf)));
        }
        finite("alpha", self.alpha)?;
        if !(0.0..=0.5).contains(&self.alpha) {
            return Err(SolverError::param("alpha", format!("{} is outside [0, 0.5]", self.alpha)));
        }
        finite("dt", self.dt)?;
        if self.dt <= 0.0 {
            return Err(SolverError::param("dt", format!("{} must be > 0 s", self.dt)));
        }
        finite("newton_tol", self.newton_tol)?;
        if self.newton_tol <= 0.0 {
            return Err(SolverError::param("newton_tol", format!("{} must be > 0", self.newton_tol)));
        }
        if self.max_iterations < 1 {
            return Err(SolverError::param("max_iterations", "must be at least 1"));
        }
        finite("damping_ratio", self.damping_ratio)?;
        if !(0.0..1.0).contains(&self.damping_ratio) {
            return Err(SolverError::param("damping_ratio", format!("{} is outside [0, 1)", self.damping_ratio)));
        }
        finite("damping_omega", self.damping_omega)?;
        if self.damping_omega <= 0.0 {
            return Err(SolverError::param("damping_omega", format!("{} must be > 0 rad/s", self.damping_omega)));
        }
        for (i, g) in self.gravity.iter().enumerate() {
            finite(&format!("gravity.x{}", i + 1), *g)?;
        }
        let l = &self.load;
        finite("P0", l.p0)?;
        finite("P1", l.p1)?;
        finite("p", l.p)?;
        finite("t1", l.t1)?;
        finite("t2", l.t2)?;
        finite("Omega_n", l.omega_n)?;
        if !(0.0..=1.0).contains(&l.p) {
            return Err(SolverError::param("p", format!("{} is outside [0, 1]", l.p)));
        }
        if l.t1 <= 0.0 {
            return Err(SolverError::param("t1", format!("{} must be > 0 s", l.t1)));
        }
        if l.t2 <= l.t1 {
            return Err(SolverError::param("t2", format!("{} must be > t1 = {}", l.t2, l.t1)));
        }
        finite("load_radius", self.load_radius)?;
        self.station_radii()?;
        finite("precone", self.precone)?;
        if self.precone.abs() > MAX_PRECONE {
            return Err(SolverError::param("precone", format!("{} rad is outside [-{MAX_PRECONE}, {MAX_PRECONE}] rad", self.precone)));
        }
        finite("frame_update_tol", self.frame_update_tol)?;
        if self.frame_update_tol < 0.0 {
            return Err(SolverError::param("frame_update_tol", format!("{} must be >= 0 m", self.frame_update_tol)));
        }
        finite("mode_cutoff", self.mode_cutoff)?;
        if self.mode_cutoff < 0.0 {
            return Err(SolverError::param("mode_cutoff", format!("{} must be >= 0 rad/s (0 = off)", self.mode_cutoff)));
        }
        if self.mode_cutoff > 0.0 && !self.modes.trim().is_empty() {
            return Err(SolverError::param("mode_cutoff", "set either modes or mode_cutoff, not both"));
        }
        if let Some(w) = self.modes_omega {
            finite("modes_omega", w)?;
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(SolverError::param("tolerance", format!("{} is outside (0, 1) (a relative RMS error)", self.tolerance)));
        }
        self.reductions()?;
        self.mode_selections()?;
        finite("rotor_speed0", self.rotor_speed0)?;
        finite("azimuth0", self.azimuth0)?;
        finite("hub_radius", self.hub_radius)?;
        if self.hub_radius < 0.0 {
            return Err(SolverError::param("hub_radius", format!("{} must be >= 0 m", self.hub_radius)));
        }
        finite("hub_inertia", self.hub_inertia)?;
        if self.hub_inertia < 0.0 {
            return Err(SolverError::param("hub_inertia", format!("{} must be >= 0 kg m2", self.hub_inertia)));
        }
        if self.hub_inertia > 0.0 && self.root_joint != RootJoint::Hinge {
            return Err(SolverError::param(
                "hub_inertia",
                format!("{} kg m2 needs the hinge (root_joint = 1): with root_joint = {} the hub's motion is prescribed and its inertia would act on nothing", self.hub_inertia, self.root_joint as i64),
            ));
        }
        finite("blade_length", self.blade_length)?;
        if self.blade_length < 0.0 {
            return Err(SolverError::param("blade_length", format!("{} must be >= 0 m (0 = from the files)", self.blade_length)));
        }
        Ok(())
    }
}

impl SceneConfig {
    /// The Section 5 scene with the full FE model (132 DOF).
    pub fn full_fe() -> Self {
        SceneConfig { reduction: Reduction::Full, ..SceneConfig::default() }
    }

    /// The rotor speed the reduced models' modes are built at (Eq. 56), rad/s: `modes_omega`, or by
    /// default Omega_n with the scene load (the Section 5 scene's speed) and |`rotor_speed0`| without.
    pub fn modes_speed(&self) -> f64 {
        self.modes_omega.unwrap_or(if self.scene_load { self.load.omega_n } else { self.rotor_speed0.abs() })
    }

    /// The radii of `load_stations`, checked for form (numbers, at most `MAX_STATIONS`, finite,
    /// >= 0, strictly increasing); that they lie on the blade is checked when the blade is read.
    pub fn station_radii(&self) -> Result<Vec<f64>, SolverError> {
        let err = |m: String| SolverError::param("load_stations", m);
        let radii: Vec<f64> = self
            .load_stations
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|t| !t.is_empty())
            .map(|t| t.parse::<f64>().map_err(|_| err(format!("'{t}' is not a number (radii in m, comma or space separated)"))))
            .collect::<Result<_, _>>()?;
        if radii.len() > MAX_STATIONS {
            return Err(err(format!("{} radii given; at most {MAX_STATIONS} stations", radii.len())));
        }
        for (i, r) in radii.iter().enumerate() {
            if !r.is_finite() || *r < 0.0 {
                return Err(err(format!("station {} at {r} m is off the blade (radii are >= 0 m from the root)", i + 1)));
            }
            if i > 0 && *r <= radii[i - 1] {
                return Err(err(format!("station {} at {r} m does not lie beyond station {} at {} m (radii must be strictly increasing)", i + 1, i, radii[i - 1])));
            }
        }
        Ok(radii)
    }

    /// The model of each substructure, inner to outer.
    pub fn reductions(&self) -> Result<Vec<Reduction>, SolverError> {
        let spec = self.reduction_per_substructure.trim();
        if spec.is_empty() {
            return Ok(vec![self.reduction; self.substructures]);
        }
        let v: Vec<Reduction> = spec
            .split(',')
            .map(|t| match t.trim() {
                "full" | "fe" | "0" => Ok(Reduction::Full),
                "ff" | "1" => Ok(Reduction::FixedFixed),
                "fr" | "2" => Ok(Reduction::FixedFree),
                o => Err(SolverError::param("reduction_per_substructure", format!("'{o}' is not one of full, ff, fr"))),
            })
            .collect::<Result<_, _>>()?;
        if v.len() != self.substructures {
            return Err(SolverError::param("reduction_per_substructure", format!("{} entries for {} substructures", v.len(), self.substructures)));
        }
        Ok(v)
    }

    /// The load band ω_L of `modes = "auto"`, rad/s: the highest of the rotor speeds (Ω_n, the
    /// initial speed, a `modes_omega` the user set: the speed the scene is said to run at, e.g. one
    /// brought in through `rotor_speed_in`) and, with the scene load on, its frequencies (Ω_n of the
    /// harmonic part, 2π / t1 of the speed-up pulse).
    pub fn load_band(&self) -> f64 {
        let l = &self.load;
        let mut w = l.omega_n.abs().max(self.rotor_speed0.abs()).max(self.modes_omega.map_or(0.0, f64::abs));
        if self.scene_load {
            w = w.max(2.0 * std::f64::consts::PI / l.t1);
        }
        w
    }

    /// The mode selection of each substructure (ignored for full ones), inner to outer; for "auto"
    /// the target (tolerance over the number of reduced substructures) and the load position are
    /// filled in by `Scene::new`.
    pub fn mode_selections(&self) -> Result<Vec<crate::cms::ModeSelection>, SolverError> {
        use crate::cms::ModeSelection as M;
        let nb = self.substructures;
        if self.mode_cutoff > 0.0 {
            return Ok(vec![M::Cutoff(self.mode_cutoff); nb]);
        }
        let text = self.modes.trim();
        if text.is_empty() {
            let paper = match (self.reduction_per_substructure.trim().is_empty(), self.reduction, nb) {
                (true, Reduction::FixedFixed, 2) => Some([3, 12]),
                (true, Reduction::FixedFree, 2) => Some([9, 12]),
                _ => None,
            };
            return Ok(match paper {
                Some(p) => p.iter().map(|&c| M::Count(c)).collect(),
                None => vec![M::Count(12); nb],
            });
        }
        if text.eq_ignore_ascii_case("all") {
            return Ok(vec![M::All; nb]);
        }
        if text.eq_ignore_ascii_case("auto") {
            let a = crate::cms::AutoSpec { target: self.tolerance, omega_load: self.load_band(), load_s3: None, joined_both_ends: false, tip_lever: None };
            return Ok(vec![M::Auto(a); nb]);
        }
        let counts: Vec<usize> = text
            .split(',')
            .map(|t| t.trim().parse::<usize>().map_err(|_| SolverError::param("modes", format!("'{}' is not a non-negative integer (or use \"all\" or \"auto\")", t.trim()))))
            .collect::<Result<_, _>>()?;
        match counts.len() {
            1 => Ok(vec![M::Count(counts[0]); nb]),
            n if n == nb => Ok(counts.into_iter().map(M::Count).collect()),
            n => Err(SolverError::param("modes", format!("{n} counts for {nb} substructures (give one count, {nb} counts, or \"all\")"))),
        }
    }
}

/// Most load stations (`load_stations`, `Inputs::f_station`); FMI variables are static, so the FMU
/// declares this many station inputs.
pub const MAX_STATIONS: usize = 32;

/// Inputs held over a communication step (rotor speed is interpolated, see `Scene::advance`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Fixed-frame point force at `load_radius`, N, added to the scene load.
    pub f_ext: [f64; 3],
    /// Point forces at the `load_stations` radii, N (index i = station i + 1), in the components
    /// `station_load_frame` names; a nonzero force at an index beyond the stations given is an error
    /// at the step.
    pub f_station: [[f64; 3]; MAX_STATIONS],
    /// Point moments at the `load_stations` radii, N m, in the components `station_load_frame` names
    /// (like `f_station`).
    pub m_station: [[f64; 3]; MAX_STATIONS],
    /// Torque on the blade root about +x̄1, N m (a generator torque is negative).
    pub root_torque: f64,
    /// Prescribed rotor speed, rad/s (root joint 3 only).
    pub rotor_speed_in: f64,
    /// Pitch of the blade about its own axis (the root's x3) at the root joint, rad, linearly
    /// interpolated over the communication step from its previous value.
    pub pitch: f64,
    /// Prescribed hub centre (the hinge point; from a tower or nacelle model), fixed components, m,
    /// linearly interpolated over the communication step like `pitch`.
    pub hub_x: [f64; 3],
    /// Prescribed hub rotation vector, fixed components, rad: R_hub = exp(θ̃) turns the hub (its x1
    /// axis, the rotor axis) before the azimuth and pitch; interpolated like `hub_x`.
    pub hub_theta: [f64; 3],
}
