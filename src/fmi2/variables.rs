//! The single table of FMU variables. The ABI (Get*/Set*), the serialized FMU state, the GUID, the
//! generated `modelDescription.xml`, the documentation page and the README table all come from `VARIABLES`.
//!
//! A parameter is bound to a field of [`Params`]: adding one is one line in the table (its start value is
//! read from `SceneConfig::default()`, so the XML and the binary cannot disagree).

use crate::scene::{Diagnostics, FrameOutput, Inputs, Integrator, Outputs, Reduction, RootJoint, Scene, SceneConfig, StationLoadFrame, MAX_PRECONE};

/// Every parameter value of an instance, as set through the FMI. All but `blade_file` live in the
/// solver's own configuration (the blade path is resolved against the resources directory when the
/// scene is built).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    pub cfg: SceneConfig,
    /// Blade table file; empty = built-in paper blade.
    pub blade_file: String,
}

impl Default for Params {
    fn default() -> Self {
        Params { cfg: SceneConfig::default(), blade_file: String::new() }
    }
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

/// The `initial` attribute (inputs have none).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// Where a variable's value lives.
#[derive(Clone, Copy)]
pub enum Binding {
    Real { get: fn(&Params) -> f64, set: fn(&mut Params, f64) },
    Integer { get: fn(&Params) -> i64, set: fn(&mut Params, i64) },
    Boolean { get: fn(&Params) -> bool, set: fn(&mut Params, bool) },
    String { get: fn(&Params) -> &str, set: fn(&mut Params, &str) },
    /// A Real input, held over the communication step.
    Input { get: fn(&Inputs) -> f64, set: fn(&mut Inputs, f64) },
    /// A Real output of the scene.
    Output(fn(&Outputs) -> f64),
    /// A Real output from the scene's mass integrals (`Scene::diagnostics`), computed only when read.
    Diagnostic(fn(&Diagnostics) -> f64),
    /// An Integer output of the scene (discrete).
    OutputInteger(fn(&Outputs) -> i64),
    /// An Integer calculatedParameter of the built scene.
    Calculated(fn(&Scene) -> i64),
}

/// A closed, open or half-open interval; `None` = unbounded on that side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The lower bound itself is excluded (`> min`).
    pub min_open: bool,
    /// The upper bound itself is excluded (`< max`).
    pub max_open: bool,
}

impl Range {
    pub const ANY: Range = Range { min: None, max: None, min_open: false, max_open: false };
    /// `[a, b]`
    pub const fn closed(a: f64, b: f64) -> Range {
        Range { min: Some(a), max: Some(b), min_open: false, max_open: false }
    }
    /// `[a, b)`
    pub const fn half_open(a: f64, b: f64) -> Range {
        Range { min: Some(a), max: Some(b), min_open: false, max_open: true }
    }
    /// `(a, b)`
    pub const fn open(a: f64, b: f64) -> Range {
        Range { min: Some(a), max: Some(b), min_open: true, max_open: true }
    }
    /// `> a`
    pub const fn above(a: f64) -> Range {
        Range { min: Some(a), max: None, min_open: true, max_open: false }
    }
    /// `≥ a`
    pub const fn at_least(a: f64) -> Range {
        Range { min: Some(a), max: None, min_open: false, max_open: false }
    }

    pub fn contains(&self, v: f64) -> bool {
        let lo = match self.min {
            Some(m) if self.min_open => v > m,
            Some(m) => v >= m,
            None => true,
        };
        let hi = match self.max {
            Some(m) if self.max_open => v < m,
            Some(m) => v <= m,
            None => true,
        };
        lo && hi && !v.is_nan()
    }

    /// Human-readable form, e.g. `[0, 0.5]`, `> 0`, `≥ 1`, `[0, 1)`.
    pub fn describe(&self) -> String {
        let f = |v: f64| format!("{v}");
        match (self.min, self.max) {
            (None, None) => String::new(),
            (Some(a), None) => format!("{} {}", if self.min_open { ">" } else { "≥" }, f(a)),
            (None, Some(b)) => format!("{} {}", if self.max_open { "<" } else { "≤" }, f(b)),
            (Some(a), Some(b)) => format!(
                "{}{}, {}{}",
                if self.min_open { "(" } else { "[" },
                f(a),
                f(b),
                if self.max_open { ")" } else { "]" }
            ),
        }
    }
}

/// One FMU variable. Its value reference is its position in [`VARIABLES`] (checked by a test).
#[derive(Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    /// SI unit (declared in [`UNITS`]); `None` for dimensionless or non-Real variables.
    pub unit: Option<&'static str>,
    /// Allowed values of a parameter, enforced at Set* and written as min/max.
    pub range: Range,
    pub description: &'static str,
    pub binding: Binding,
}

/// A typed value, e.g. a start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The text written into the XML (and hashed into the GUID).
    pub fn to_xml(&self) -> String {
        match self {
            Value::Real(v) => format_real(*v),
            Value::Integer(v) => v.to_string(),
            Value::Boolean(v) => v.to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// Shortest text that reads back as the same f64 (valid xs:double).
pub fn format_real(v: f64) -> String {
    format!("{v:?}")
}

impl Variable {
    pub fn var_type(&self) -> VarType {
        match self.binding {
            Binding::Real { .. } | Binding::Input { .. } | Binding::Output(_) | Binding::Diagnostic(_) => VarType::Real,
            Binding::Integer { .. } | Binding::OutputInteger(_) | Binding::Calculated(_) => VarType::Integer,
            Binding::Boolean { .. } => VarType::Boolean,
            Binding::String { .. } => VarType::String,
        }
    }
    pub fn causality(&self) -> Causality {
        match self.binding {
            Binding::Real { .. } | Binding::Integer { .. } | Binding::Boolean { .. } | Binding::String { .. } => {
                Causality::Parameter
            }
            Binding::Calculated(_) => Causality::CalculatedParameter,
            Binding::Input { .. } => Causality::Input,
            Binding::Output(_) | Binding::Diagnostic(_) | Binding::OutputInteger(_) => Causality::Output,
        }
    }
    pub fn variability(&self) -> Variability {
        match self.causality() {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            _ if self.var_type() == VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }
    pub fn initial(&self) -> Option<Initial> {
        match self.causality() {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Input => None,
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
        }
    }
    pub fn is_parameter(&self) -> bool {
        self.causality() == Causality::Parameter
    }
    /// The start value (parameters from `SceneConfig::default()`, inputs from `Inputs::default()`).
    pub fn start(&self) -> Option<Value> {
        self.param_value(&Params::default()).or_else(|| match self.binding {
            Binding::Input { get, .. } => Some(Value::Real(get(&Inputs::default()))),
            _ => None,
        })
    }
    /// The value of a parameter in `p` (None for other causalities).
    pub fn param_value(&self, p: &Params) -> Option<Value> {
        match self.binding {
            Binding::Real { get, .. } => Some(Value::Real(get(p))),
            Binding::Integer { get, .. } => Some(Value::Integer(get(p))),
            Binding::Boolean { get, .. } => Some(Value::Boolean(get(p))),
            Binding::String { get, .. } => Some(Value::String(get(p).to_string())),
            _ => None,
        }
    }
    /// Checks a numeric value against the variable's range; the message names the variable.
    pub fn check_range(&self, v: f64) -> Result<(), String> {
        if v.is_nan() || v.is_infinite() {
            return Err(format!("'{}': {v} is not a finite number", self.name));
        }
        if self.range.contains(v) {
            Ok(())
        } else {
            let shown = if self.var_type() == VarType::Real { format_real(v) } else { format!("{}", v as i64) };
            Err(format!("'{}': {shown} is out of range (allowed: {})", self.name, self.range.describe()))
        }
    }
}

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize).filter(|v| v.vr == vr)
}

/// The variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// Units used by the table, with their SI base-unit exponents (kg, m, s, rad).
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "m", kg: 0, m: 1, s: 0, rad: 0 },
    UnitDef { name: "m/s", kg: 0, m: 1, s: -1, rad: 0 },
    UnitDef { name: "s", kg: 0, m: 0, s: 1, rad: 0 },
    UnitDef { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0 },
    UnitDef { name: "N", kg: 1, m: 1, s: -2, rad: 0 },
    UnitDef { name: "N.m", kg: 1, m: 2, s: -2, rad: 0 },
    UnitDef { name: "J", kg: 1, m: 2, s: -2, rad: 0 },
    UnitDef { name: "N.m.s", kg: 1, m: 2, s: -1, rad: 0 },
    UnitDef { name: "rad", kg: 0, m: 0, s: 0, rad: 1 },
    UnitDef { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1 },
    UnitDef { name: "rad/s2", kg: 0, m: 0, s: -2, rad: 1 },
    UnitDef { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0 },
];

/// Frame `k` of the outputs; with fewer frames the last one is repeated (`frame2` = `frame1` for one
/// substructure), and zeros when there is none.
fn frame(o: &Outputs, k: usize) -> FrameOutput {
    o.frames.get(k).or(o.frames.last()).copied().unwrap_or_default()
}

macro_rules! real {
    ($($f:tt)+) => { Binding::Real { get: |p| p.$($f)+, set: |p, v| p.$($f)+ = v } };
}
macro_rules! int {
    ($($f:tt)+) => { Binding::Integer { get: |p| p.$($f)+ as i64, set: |p, v| p.$($f)+ = v as _ } };
}
macro_rules! boolean {
    ($($f:tt)+) => { Binding::Boolean { get: |p| p.$($f)+, set: |p, v| p.$($f)+ = v } };
}
macro_rules! string {
    ($($f:tt)+) => { Binding::String { get: |p| p.$($f)+.as_str(), set: |p, v| p.$($f)+ = v.to_string() } };
}
macro_rules! input {
    ($($f:tt)+) => { Binding::Input { get: |i| i.$($f)+, set: |i, v| i.$($f)+ = v } };
}
macro_rules! output {
    ($o:ident => $e:expr) => { Binding::Output(|$o| $e) };
}
macro_rules! diagnostic {
    ($d:ident => $e:expr) => { Binding::Diagnostic(|$d| $e) };
}

const fn var(
    name: &'static str,
    vr: u32,
    unit: Option<&'static str>,
    range: Range,
    description: &'static str,
    binding: Binding,
) -> Variable {
    Variable { name, vr, unit, range, description, binding }
}

const M: Option<&str> = Some("m");
const S: Option<&str> = Some("s");
const N: Option<&str> = Some("N");
const NM: Option<&str> = Some("N.m");
const J: Option<&str> = Some("J");
const RAD: Option<&str> = Some("rad");
const RADS: Option<&str> = Some("rad/s");
const RADS2: Option<&str> = Some("rad/s2");
const MPS: Option<&str> = Some("m/s");
const NONE: Option<&str> = None;

/// The FMU variables before the coupling interface (`stations` has the rest), in value-reference order.
#[rustfmt::skip]
const BASE: &[Variable] = &[
    // ---- parameters (fixed) ----
    var("blade_file", 0, NONE, Range::ANY, "Blade file(s). Empty: the built-in paper blade of Section 5. 'nrel5mw': the NREL 5-MW blade as BeamDyn describes it (shipped in resources/nrel5mw). Otherwise a path, or several joined by ';' (OpenFAST files of one blade), each absolute or relative to the FMU's resources directory, then to the current directory. Formats, detected by content: the flexblade CSV, an ElastoDyn blade file, a BeamDyn blade or primary file", string!(blade_file)),
    var("root_joint", 1, NONE, Range::closed(1.0, 3.0), "Root joint: 1 hinge about the fixed x1 axis (Section 5), 2 clamped, 3 hinge with prescribed rotor speed (input rotor_speed_in)", Binding::Integer { get: |p| p.cfg.root_joint as i64, set: |p, v| if let Ok(j) = RootJoint::from_code(v) { p.cfg.root_joint = j } }),
    var("substructures", 2, NONE, Range::at_least(1.0), "Number of substructures along the blade, each with its own moving frame", int!(cfg.substructures)),
    var("elements", 3, NONE, Range::at_least(1.0), "Beam elements per substructure", int!(cfg.elements)),
    var("reduction", 4, NONE, Range::closed(0.0, 2.0), "Model of the substructures (Section 3): 0 full FE model, 1 Craig-Bampton (constraint modes + fixed-fixed interface modes; the outermost substructure, with a free end, has only its inboard boundary), 2 constraint modes + fixed-free interface modes", Binding::Integer { get: |p| p.cfg.reduction as i64, set: |p, v| if let Ok(r) = Reduction::from_code(v) { p.cfg.reduction = r } }),
    var("modes", 5, NONE, Range::ANY, "Fixed-interface normal modes kept per reduced substructure, inner to outer: N integers, one integer for all, or 'all'. Empty: the paper's choice ('3,12' for reduction 1, '9,12' for reduction 2 with 2 substructures, otherwise 12 each). Unused with reduction 0", string!(cfg.modes)),
    var("alpha", 6, NONE, Range::closed(0.0, 0.5), "Newmark numerical damping alpha (Eq. 39)", real!(cfg.alpha)),
    var("dt", 7, S, Range::above(0.0), "Largest internal time step; a communication step h is split into ceil(h/dt - 1e-9) equal substeps", real!(cfg.dt)),
    var("newton_tol", 8, NONE, Range::above(0.0), "Relative Newton tolerance: on the error left after an increment (estimated from the contraction) and on the constraint residual, times the blade length", real!(cfg.newton_tol)),
    var("max_iterations", 9, NONE, Range::at_least(1.0), "Newton iteration cap per step (frame updates included)", int!(cfg.max_iterations)),
    var("damping_ratio", 10, NONE, Range::half_open(0.0, 1.0), "Stiffness-proportional structural damping ratio at damping_omega", real!(cfg.damping_ratio)),
    var("damping_omega", 11, RADS, Range::above(0.0), "Reference circular frequency of damping_ratio", real!(cfg.damping_omega)),
    var("gravity.x1", 12, Some("m/s2"), Range::ANY, "Gravity, fixed-frame x1 component", real!(cfg.gravity[0])),
    var("gravity.x2", 13, Some("m/s2"), Range::ANY, "Gravity, fixed-frame x2 component", real!(cfg.gravity[1])),
    var("gravity.x3", 14, Some("m/s2"), Range::ANY, "Gravity, fixed-frame x3 component", real!(cfg.gravity[2])),
    var("scene_load", 15, NONE, Range::ANY, "Apply the Section 5 load of Eq. 55 at load_radius", boolean!(cfg.scene_load)),
    var("P0", 16, N, Range::ANY, "Eq. 55: edgewise speed-up force amplitude (negative, so that the rotor speeds up in +x1)", real!(cfg.load.p0)),
    var("P1", 17, N, Range::ANY, "Eq. 55: flapwise force along x1 after the ramp", real!(cfg.load.p1)),
    var("p", 18, NONE, Range::closed(0.0, 1.0), "Eq. 55: relative amplitude of the harmonic part of the flapwise force", real!(cfg.load.p)),
    var("t1", 19, S, Range::above(0.0), "Eq. 55: end of the edgewise speed-up", real!(cfg.load.t1)),
    var("t2", 20, S, Range::above(0.0), "Eq. 55: end of the flapwise ramp; must be > t1 (checked at initialization)", real!(cfg.load.t2)),
    var("Omega_n", 21, RADS, Range::ANY, "Eq. 55: nominal rotor speed, the frequency of the harmonic flapwise part", real!(cfg.load.omega_n)),
    var("load_radius", 22, M, Range::at_least(0.0), "Radius from the root along the blade where the scene load and F_ext act; must lie on the blade (checked at initialization)", real!(cfg.load_radius)),
    var("update_frames", 23, NONE, Range::ANY, "Update the moving frames of the substructures (Eqs. 41-54)", boolean!(cfg.update_frames)),
    var("frame_update_tol", 24, M, Range::at_least(0.0), "Update a frame only when its gap max(|u_A|, |u_B|) exceeds this; 0 updates every step", real!(cfg.frame_update_tol)),
    var("geometric_stiffness", 25, NONE, Range::ANY, "Include the centrifugal geometric stiffness Kg (Eq. 9)", boolean!(cfg.geometric_stiffness)),
    var("rotor_speed0", 26, RADS, Range::ANY, "Initial rotor speed about x1", real!(cfg.rotor_speed0)),
    var("azimuth0", 27, RAD, Range::ANY, "Initial rotor azimuth about x1", real!(cfg.azimuth0)),
    // ---- calculated parameter ----
    var("n_dof", 28, NONE, Range::ANY, "Number of generalized coordinates integrated, without the Lagrange multipliers (33 for the default fixed-fixed model of Section 5, 132 for its full FE model)", Binding::Calculated(|s| s.n_dof() as i64)),
    // ---- inputs ----
    var("F_ext.x1", 29, N, Range::ANY, "External point force at load_radius, fixed-frame x1 component, added to the scene load; held over the communication step", input!(f_ext[0])),
    var("F_ext.x2", 30, N, Range::ANY, "External point force at load_radius, fixed-frame x2 component", input!(f_ext[1])),
    var("F_ext.x3", 31, N, Range::ANY, "External point force at load_radius, fixed-frame x3 component", input!(f_ext[2])),
    var("root_torque", 32, NM, Range::ANY, "Torque on the blade root about +x1, the hub's x1 when hub.theta turns it (a generator torque is negative); held over the communication step", input!(root_torque)),
    var("rotor_speed_in", 33, RADS, Range::ANY, "Prescribed rotor speed (root_joint = 3 only), linearly interpolated over the communication step from its previous value", input!(rotor_speed_in)),
    // ---- outputs ----
    var("tip.x1", 34, M, Range::ANY, "Global tip position, fixed-frame x1", output!(o => o.tip[0])),
    var("tip.x2", 35, M, Range::ANY, "Global tip position, fixed-frame x2", output!(o => o.tip[1])),
    var("tip.x3", 36, M, Range::ANY, "Global tip position, fixed-frame x3", output!(o => o.tip[2])),
    var("tip.flap", 37, M, Range::ANY, "Tip deflection relative to the rigid blade along the root frame's x1 (flapwise)", output!(o => o.tip_flap)),
    var("tip.edge", 38, M, Range::ANY, "Tip deflection relative to the rigid blade along the root frame's x2 (edgewise)", output!(o => o.tip_edge)),
    var("root.F1", 39, N, Range::ANY, "Force the blade exerts on the hub, fixed-frame x1 (a Lagrange multiplier; about +P1 at t = 20 s in Section 5)", output!(o => o.root_force[0])),
    var("root.F2", 40, N, Range::ANY, "Force the blade exerts on the hub, fixed-frame x2", output!(o => o.root_force[1])),
    var("root.F3", 41, N, Range::ANY, "Force the blade exerts on the hub, fixed-frame x3", output!(o => o.root_force[2])),
    var("root.M1", 42, NM, Range::ANY, "Moment the blade exerts on the hub about the root point, fixed-frame x1", output!(o => o.root_moment[0])),
    var("root.M2", 43, NM, Range::ANY, "Moment the blade exerts on the hub about the root point, fixed-frame x2", output!(o => o.root_moment[1])),
    var("root.M3", 44, NM, Range::ANY, "Moment the blade exerts on the hub about the root point, fixed-frame x3", output!(o => o.root_moment[2])),
    var("root.M_flap", 45, NM, Range::ANY, "Root flapwise bending moment: the moment the blade exerts on the hub, about the root frame's x2 axis (towards the trailing edge; the pitched, coned blade's). OpenFAST's RootMyb", output!(o => o.root_m_flap)),
    var("root.M_edge", 46, NM, Range::ANY, "Root edgewise bending moment: minus the moment the blade exerts on the hub about the root frame's x1 axis (downwind at zero pitch; the pitched, coned blade's). OpenFAST's RootMxb with the opposite sign", output!(o => o.root_m_edge)),
    var("energy.kinetic", 47, J, Range::ANY, "Kinetic energy of the blade (and of the hub, hub_inertia)", diagnostic!(d => d.kinetic_energy)),
    var("energy.strain", 48, J, Range::ANY, "Elastic strain energy, summed over the substructures", diagnostic!(d => d.strain_energy)),
    var("work.external", 49, J, Range::ANY, "Work done by the external loads since t = 0", output!(o => o.external_work)),
    var("energy.damping", 50, J, Range::ANY, "Energy dissipated by structural damping since t = 0", output!(o => o.damping_work)),
    var("rotor.angular_momentum", 51, Some("N.m.s"), Range::ANY, "Angular momentum about the rotor axis through the hub centre (x1 unless hub.x, hub.theta move it), the hub's included (hub_inertia)", diagnostic!(d => d.angular_momentum)),
    var("rotor.speed", 52, RADS, Range::ANY, "Rotor speed: the root's angular velocity about x1 (the hub's x1 when hub.theta turns it)", output!(o => o.rotor_speed)),
    var("rotor.azimuth", 53, RAD, Range::ANY, "Rotor azimuth: hinge angle about x1 in the hub's axes, unwrapped", output!(o => o.rotor_azimuth)),
    var("frame1.theta1", 54, RAD, Range::ANY, "Rotation pseudovector of the innermost moving frame, component 1", output!(o => frame(o, 0).theta[0])),
    var("frame1.theta2", 55, RAD, Range::ANY, "Rotation pseudovector of the innermost moving frame, component 2", output!(o => frame(o, 0).theta[1])),
    var("frame1.theta3", 56, RAD, Range::ANY, "Rotation pseudovector of the innermost moving frame, component 3", output!(o => frame(o, 0).theta[2])),
    var("frame1.omega1", 57, RADS, Range::ANY, "Angular velocity of the innermost moving frame, moving-frame component 1", output!(o => frame(o, 0).omega[0])),
    var("frame1.omega2", 58, RADS, Range::ANY, "Angular velocity of the innermost moving frame, moving-frame component 2", output!(o => frame(o, 0).omega[1])),
    var("frame1.omega3", 59, RADS, Range::ANY, "Angular velocity of the innermost moving frame, moving-frame component 3", output!(o => frame(o, 0).omega[2])),
    var("frame1.alpha1", 60, RADS2, Range::ANY, "Angular acceleration of the innermost moving frame, moving-frame component 1", output!(o => frame(o, 0).alpha[0])),
    var("frame1.alpha2", 61, RADS2, Range::ANY, "Angular acceleration of the innermost moving frame, moving-frame component 2", output!(o => frame(o, 0).alpha[1])),
    var("frame1.alpha3", 62, RADS2, Range::ANY, "Angular acceleration of the innermost moving frame, moving-frame component 3", output!(o => frame(o, 0).alpha[2])),
    var("frame2.theta1", 63, RAD, Range::ANY, "Rotation pseudovector of the second moving frame, component 1 (frame1 with one substructure)", output!(o => frame(o, 1).theta[0])),
    var("frame2.theta2", 64, RAD, Range::ANY, "Rotation pseudovector of the second moving frame, component 2", output!(o => frame(o, 1).theta[1])),
    var("frame2.theta3", 65, RAD, Range::ANY, "Rotation pseudovector of the second moving frame, component 3", output!(o => frame(o, 1).theta[2])),
    var("frame2.omega1", 66, RADS, Range::ANY, "Angular velocity of the second moving frame, moving-frame component 1", output!(o => frame(o, 1).omega[0])),
    var("frame2.omega2", 67, RADS, Range::ANY, "Angular velocity of the second moving frame, moving-frame component 2", output!(o => frame(o, 1).omega[1])),
    var("frame2.omega3", 68, RADS, Range::ANY, "Angular velocity of the second moving frame, moving-frame component 3", output!(o => frame(o, 1).omega[2])),
    var("frame2.alpha1", 69, RADS2, Range::ANY, "Angular acceleration of the second moving frame, moving-frame component 1", output!(o => frame(o, 1).alpha[0])),
    var("frame2.alpha2", 70, RADS2, Range::ANY, "Angular acceleration of the second moving frame, moving-frame component 2", output!(o => frame(o, 1).alpha[1])),
    var("frame2.alpha3", 71, RADS2, Range::ANY, "Angular acceleration of the second moving frame, moving-frame component 3", output!(o => frame(o, 1).alpha[2])),
    var("constraint_residual", 72, M, Range::ANY, "Largest constraint residual after the last step (rotation constraints scaled by the blade length)", output!(o => o.constraint_residual)),
    var("frame_gap", 73, M, Range::ANY, "Largest frame gap max(|u_A|, |u_B|) after the last step", output!(o => o.frame_gap)),
    var("newton_iterations", 74, NONE, Range::ANY, "Newton iterations of the last communication step (all its substeps)", Binding::OutputInteger(|o| o.newton_iterations as i64)),
    var("frame_updates", 75, NONE, Range::ANY, "Frame updates of the last communication step (all its substeps)", Binding::OutputInteger(|o| o.frame_updates as i64)),
    // ---- parameters added with the reduction (appended, so that earlier value references stay) ----
    var("mode_cutoff", 76, RADS, Range::at_least(0.0), "Keep the fixed-interface modes below this circular frequency instead of a count (Eq. 26); 0 = off. Setting it together with modes is an error", real!(cfg.mode_cutoff)),
    var("reduction_per_substructure", 77, NONE, Range::ANY, "Model per substructure, inner to outer, e.g. 'ff,full,fr' (full, ff = fixed-fixed, fr = fixed-free); overrides reduction when set", string!(cfg.reduction_per_substructure)),
    var("skip_torsion_modes", 78, NONE, Range::ANY, "Leave torsion-dominated fixed-interface modes out of the mode set (the paper's mode set had no torsional inertia)", boolean!(cfg.skip_torsion_modes)),
    // A negative value is the sentinel for "= Omega_n" (0 rad/s is a real choice: the standstill modes).
    var("modes_omega", 79, RADS, Range::ANY, "Rotor speed at which the fixed-interface modes are computed (Eq. 56 stiffness); negative (the default -1) means Omega_n with scene_load and |rotor_speed0| without, 0 the standstill modes. A warning is logged when the rotor speed leaves the range where the modes keep the 4 lowest fixed-base frequencies within 1 % of the full FE model's (estimated as the scene runs). Unused with reduction 0", Binding::Real { get: |p| p.cfg.modes_omega.unwrap_or(-1.0), set: |p, v| p.cfg.modes_omega = if v < 0.0 { None } else { Some(v) } }),
    var("hub_radius", 80, M, Range::at_least(0.0), "Distance of the blade root from the rotation axis (a rigid, massless hub); enters the centrifugal terms and Kg. load_radius stays measured from the blade root", real!(cfg.hub_radius)),
    var("blade_length", 81, M, Range::at_least(0.0), "Blade length for OpenFAST blade files given without a BeamDyn primary file; 0 = from the files", real!(cfg.blade_length)),
    var("tolerance", 82, NONE, Range::open(0.0, 1.0), "Accuracy asked of modes = 'auto': relative RMS error of tip.x1 and root.F1 against the full FE model with the same mesh, dt and alpha; auto keeps, per substructure, the fewest fixed-interface modes whose truncation estimate stays under tolerance / (number of reduced substructures). Unused otherwise (not the fmi2SetupExperiment tolerance)", real!(cfg.tolerance)),
    // ---- the three-blade rotor (issue 6, section 3) ----
    var("blade.inertia_x1", 83, Some("kg.m2"), Range::ANY, "Rigid inertia of the blade about x1 in its current shape, hub radius included: the angular momentum of a rigid spin at 1 rad/s (a rotor master's interface Jacobian); no section rotary inertia across the blade (Bernoulli-Euler mass); plus hub_inertia", diagnostic!(d => d.inertia_x1)),
    // ---- loads from an aerodynamic code (issue 6): load stations ----
    var("load_stations", 84, NONE, Range::ANY, "Radii of the load stations, m from the blade root along the blade: at most 32 numbers, comma or space separated, strictly increasing, each on the blade. Station i takes the inputs F_station[i] and M_station[i] and reports its motion in station[i].*. Empty: no stations (a nonzero F_station or M_station input is then an error)", string!(cfg.load_stations)),
    var("F_station[1].x1", 85, N, Range::ANY, "Point force at load station 1 (radius 1 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[0][0])),
    var("F_station[1].x2", 86, N, Range::ANY, "Point force at load station 1, x2 component", input!(f_station[0][1])),
    var("F_station[1].x3", 87, N, Range::ANY, "Point force at load station 1, x3 component", input!(f_station[0][2])),
    var("F_station[2].x1", 88, N, Range::ANY, "Point force at load station 2 (radius 2 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[1][0])),
    var("F_station[2].x2", 89, N, Range::ANY, "Point force at load station 2, x2 component", input!(f_station[1][1])),
    var("F_station[2].x3", 90, N, Range::ANY, "Point force at load station 2, x3 component", input!(f_station[1][2])),
    var("F_station[3].x1", 91, N, Range::ANY, "Point force at load station 3 (radius 3 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[2][0])),
    var("F_station[3].x2", 92, N, Range::ANY, "Point force at load station 3, x2 component", input!(f_station[2][1])),
    var("F_station[3].x3", 93, N, Range::ANY, "Point force at load station 3, x3 component", input!(f_station[2][2])),
    var("F_station[4].x1", 94, N, Range::ANY, "Point force at load station 4 (radius 4 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[3][0])),
    var("F_station[4].x2", 95, N, Range::ANY, "Point force at load station 4, x2 component", input!(f_station[3][1])),
    var("F_station[4].x3", 96, N, Range::ANY, "Point force at load station 4, x3 component", input!(f_station[3][2])),
    var("F_station[5].x1", 97, N, Range::ANY, "Point force at load station 5 (radius 5 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[4][0])),
    var("F_station[5].x2", 98, N, Range::ANY, "Point force at load station 5, x2 component", input!(f_station[4][1])),
    var("F_station[5].x3", 99, N, Range::ANY, "Point force at load station 5, x3 component", input!(f_station[4][2])),
    var("F_station[6].x1", 100, N, Range::ANY, "Point force at load station 6 (radius 6 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[5][0])),
    var("F_station[6].x2", 101, N, Range::ANY, "Point force at load station 6, x2 component", input!(f_station[5][1])),
    var("F_station[6].x3", 102, N, Range::ANY, "Point force at load station 6, x3 component", input!(f_station[5][2])),
    var("F_station[7].x1", 103, N, Range::ANY, "Point force at load station 7 (radius 7 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[6][0])),
    var("F_station[7].x2", 104, N, Range::ANY, "Point force at load station 7, x2 component", input!(f_station[6][1])),
    var("F_station[7].x3", 105, N, Range::ANY, "Point force at load station 7, x3 component", input!(f_station[6][2])),
    var("F_station[8].x1", 106, N, Range::ANY, "Point force at load station 8 (radius 8 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[7][0])),
    var("F_station[8].x2", 107, N, Range::ANY, "Point force at load station 8, x2 component", input!(f_station[7][1])),
    var("F_station[8].x3", 108, N, Range::ANY, "Point force at load station 8, x3 component", input!(f_station[7][2])),
    var("F_station[9].x1", 109, N, Range::ANY, "Point force at load station 9 (radius 9 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[8][0])),
    var("F_station[9].x2", 110, N, Range::ANY, "Point force at load station 9, x2 component", input!(f_station[8][1])),
    var("F_station[9].x3", 111, N, Range::ANY, "Point force at load station 9, x3 component", input!(f_station[8][2])),
    var("F_station[10].x1", 112, N, Range::ANY, "Point force at load station 10 (radius 10 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[9][0])),
    var("F_station[10].x2", 113, N, Range::ANY, "Point force at load station 10, x2 component", input!(f_station[9][1])),
    var("F_station[10].x3", 114, N, Range::ANY, "Point force at load station 10, x3 component", input!(f_station[9][2])),
    var("F_station[11].x1", 115, N, Range::ANY, "Point force at load station 11 (radius 11 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[10][0])),
    var("F_station[11].x2", 116, N, Range::ANY, "Point force at load station 11, x2 component", input!(f_station[10][1])),
    var("F_station[11].x3", 117, N, Range::ANY, "Point force at load station 11, x3 component", input!(f_station[10][2])),
    var("F_station[12].x1", 118, N, Range::ANY, "Point force at load station 12 (radius 12 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[11][0])),
    var("F_station[12].x2", 119, N, Range::ANY, "Point force at load station 12, x2 component", input!(f_station[11][1])),
    var("F_station[12].x3", 120, N, Range::ANY, "Point force at load station 12, x3 component", input!(f_station[11][2])),
    var("F_station[13].x1", 121, N, Range::ANY, "Point force at load station 13 (radius 13 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[12][0])),
    var("F_station[13].x2", 122, N, Range::ANY, "Point force at load station 13, x2 component", input!(f_station[12][1])),
    var("F_station[13].x3", 123, N, Range::ANY, "Point force at load station 13, x3 component", input!(f_station[12][2])),
    var("F_station[14].x1", 124, N, Range::ANY, "Point force at load station 14 (radius 14 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[13][0])),
    var("F_station[14].x2", 125, N, Range::ANY, "Point force at load station 14, x2 component", input!(f_station[13][1])),
    var("F_station[14].x3", 126, N, Range::ANY, "Point force at load station 14, x3 component", input!(f_station[13][2])),
    var("F_station[15].x1", 127, N, Range::ANY, "Point force at load station 15 (radius 15 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[14][0])),
    var("F_station[15].x2", 128, N, Range::ANY, "Point force at load station 15, x2 component", input!(f_station[14][1])),
    var("F_station[15].x3", 129, N, Range::ANY, "Point force at load station 15, x3 component", input!(f_station[14][2])),
    var("F_station[16].x1", 130, N, Range::ANY, "Point force at load station 16 (radius 16 of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error", input!(f_station[15][0])),
    var("F_station[16].x2", 131, N, Range::ANY, "Point force at load station 16, x2 component", input!(f_station[15][1])),
    var("F_station[16].x3", 132, N, Range::ANY, "Point force at load station 16, x3 component", input!(f_station[15][2])),
    var("pitch", 133, RAD, Range::ANY, "Pitch of the blade about its own axis (the root x3) at the root joint: the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch). Linearly interpolated over the communication step from its previous value; the value set before the first step is the initial pitch", input!(pitch)),
    // ---- a hub inertia on the hinge (issue 6, section 3) ----
    var("hub_inertia", 134, Some("kg.m2"), Range::at_least(0.0), "Inertia of a rigid hub about x1 that turns with the blade root on the hinge (root_joint = 1 only; an error with the clamped or driven root, whose hub motion is prescribed); included in energy.kinetic, rotor.angular_momentum and blade.inertia_x1", real!(cfg.hub_inertia)),
    // ---- prescribed hub motion from a tower or nacelle model (issue 6, section 2) ----
    var("hub.x1", 135, M, Range::ANY, "Prescribed hub centre (the hinge point), fixed-frame x1 component: the root rows hold the blade to it. Linearly interpolated over the communication step from its previous value; the value set before the first step is the initial position (the blade starts there, undeformed)", input!(hub_x[0])),
    var("hub.x2", 136, M, Range::ANY, "Prescribed hub centre, fixed-frame x2 component", input!(hub_x[1])),
    var("hub.x3", 137, M, Range::ANY, "Prescribed hub centre, fixed-frame x3 component", input!(hub_x[2])),
    var("hub.theta1", 138, RAD, Range::ANY, "Prescribed hub rotation vector, fixed-frame component 1: R_hub = exp(theta~) turns the hub (its x1 is the rotor axis) before the azimuth and pitch, so the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch). Interpolated like hub.x1; rotor.speed, rotor.azimuth, rotor.angular_momentum, blade.inertia_x1 and root_torque refer to the turned axis. Not with hub_inertia > 0", input!(hub_theta[0])),
    var("hub.theta2", 139, RAD, Range::ANY, "Prescribed hub rotation vector, fixed-frame component 2", input!(hub_theta[1])),
    var("hub.theta3", 140, RAD, Range::ANY, "Prescribed hub rotation vector, fixed-frame component 3", input!(hub_theta[2])),
    // ---- generalized-alpha (issue 18) ----
    var("integrator", 141, NONE, Range::closed(0.0, 1.0), "Time integrator: 0 the paper's Newmark with numerical damping alpha (Eq. 39); 1 generalized-alpha (Chung & Hulbert 1993, in Arnold & Bruls' 2007 form for constrained systems) with rho_inf: second order, with the multipliers (root loads) converging at second order too for rho_inf < 1", Binding::Integer { get: |p| p.cfg.integrator as i64, set: |p, v| if let Ok(i) = Integrator::from_code(v) { p.cfg.integrator = i } }),
    var("rho_inf", 142, NONE, Range::closed(0.0, 1.0), "Spectral radius of generalized-alpha at infinite frequency (integrator = 1): 1 is the trapezoidal rule (Newmark with alpha = 0), 0 damps the highest frequencies out in one step; (1 - alpha)/(1 + alpha) damps them as Newmark with alpha does (0.852 for alpha = 0.08). Unused with integrator = 0", real!(cfg.rho_inf)),
];

mod stations;

/// The tables joined into one array (const: the table is data, not built at run time).
const fn join<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut out = [parts[0][0]; N];
    let (mut k, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "the joined tables' length");
    out
}

/// Value reference of the first variable added after the coupling interface's.
const LATER_FIRST: u32 = (BASE.len() + stations::PARAMS.len() + stations::FORCES.len() + stations::MOMENT_INPUTS.len() + stations::MOTION_OUTPUTS.len()) as u32;

/// Variables added since the coupling interface, in the order they were added.
const LATER: [Variable; 1] = [
    var("steady_start", LATER_FIRST, NONE, Range::ANY, "Start from the blade's steady state at rotor_speed0 and the initial inputs (deflected by the centrifugal load, gravity as it points at t = 0 and the initial loads, at rest in its frames) instead of undeformed, so that a run started at speed is not jolted by its own centrifugal load (issue 18's blade at 12 rad/s rang 0.30 m axially and 0.43 m edgewise from an undeformed start). Root joints 2 and 3 only: a hinge has no steady state under a torque", boolean!(cfg.steady_start)),
];

const PARTS: &[&[Variable]] = &[BASE, &stations::PARAMS, &stations::FORCES, &stations::MOMENT_INPUTS, &stations::MOTION_OUTPUTS, &LATER];
const COUNT: usize = LATER_FIRST as usize + LATER.len();
const ALL: [Variable; COUNT] = join::<COUNT>(PARTS);

/// Every FMU variable, in value-reference order (= ModelVariables order).
pub static VARIABLES: &[Variable] = &ALL;

/// Canonical text of the interface (names, value references, types, causality, variability, initial,
/// starts, units, ranges); its hash is the GUID.
pub fn interface_text() -> String {
    let mut s = format!("flexblade FMI 2.0 co-simulation\nmodelIdentifier={}\n", super::MODEL_IDENTIFIER);
    for v in VARIABLES {
        s.push_str(&format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{}|{}|{}|{}|{}|{}\n",
            v.name,
            v.vr,
            v.var_type(),
            v.causality(),
            v.variability(),
            v.initial(),
            v.start().map(|x| x.to_xml()).unwrap_or_default(),
            v.unit.unwrap_or(""),
            v.range.min.map(format_real).unwrap_or_default(),
            v.range.max.map(format_real).unwrap_or_default(),
            v.range.min_open,
            v.range.max_open,
        ));
    }
    s
}

/// FNV-1a, 128 bit.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes.iter().fold(OFFSET, |h, b| (h ^ *b as u128).wrapping_mul(PRIME))
}

/// The GUID: a hash of [`interface_text`], in the usual 8-4-4-4-12 form.
pub fn guid() -> String {
    let h = format!("{:032x}", fnv1a_128(interface_text().as_bytes()));
    format!("{{{}-{}-{}-{}-{}}}", &h[0..8], &h[8..12], &h[12..16], &h[16..20], &h[20..32])
}
