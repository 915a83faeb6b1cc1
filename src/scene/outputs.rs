//! What a scene reports after each step. Computing outputs reads the state and never changes it.

/// Orientation and motion of one moving frame (the paper's Fig. 7).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrameOutput {
    /// Rotation pseudovector θ of the frame (Spurrier's algorithm, |θ| ≤ π), rad.
    pub theta: [f64; 3],
    /// Angular velocity, moving-frame components, rad/s.
    pub omega: [f64; 3],
    /// Angular acceleration, moving-frame components, rad/s².
    pub alpha: [f64; 3],
}

/// Motion of one load station (`load_stations`), fixed-frame components: what an aerodynamic code
/// needs for the inflow (OpenFAST's motion mesh). Position and velocity come from the same shape
/// functions that distribute the station's loads to the nodes, so the loads do work on exactly this
/// motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StationOutput {
    /// Position of the station on the deformed blade axis, m.
    pub x: [f64; 3],
    /// Its velocity, m/s.
    pub v: [f64; 3],
    /// Orientation of the station's blade frame (the root frame turned by the elastic rotation there;
    /// no structural pretwist) as a direction-cosine matrix: row k is the frame's axis k, dcm = Rᵀ.
    pub dcm: [[f64; 3]; 3],
    /// Angular velocity of the blade frame, rad/s.
    pub omega: [f64; 3],
}

/// Outputs of a scene at its current time.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    /// Simulation time, s.
    pub time: f64,
    /// Global tip position, fixed frame, m.
    pub tip: [f64; 3],
    /// Tip deflection relative to the rigid blade, along the root frame's x1 (flapwise), m.
    pub tip_flap: f64,
    /// Tip deflection relative to the rigid blade, along the root frame's x2 (edgewise), m.
    pub tip_edge: f64,
    /// Force the blade exerts on the hub, fixed frame, N (the root displacement multipliers).
    pub root_force: [f64; 3],
    /// Moment the blade exerts on the hub about the root point, fixed frame, N m.
    pub root_moment: [f64; 3],
    /// Root bending moment about the root frame's x2 axis (flapwise bending), N m.
    pub root_m_flap: f64,
    /// Root bending moment about the root frame's x1 axis (edgewise bending), N m.
    pub root_m_edge: f64,
    /// Kinetic energy, J.
    pub kinetic_energy: f64,
    /// Elastic strain energy ½ yᵀ Ke y summed over substructures, J.
    pub strain_energy: f64,
    /// Work done by external loads since t = 0, J.
    pub external_work: f64,
    /// Work dissipated by structural damping C0 since t = 0, J.
    pub damping_work: f64,
    /// Angular momentum about x̄1, N m s.
    pub angular_momentum: f64,
    /// Rotor speed: hinge rotation rate about x̄1, rad/s.
    pub rotor_speed: f64,
    /// Rigid inertia of the blade about x̄1 in its current shape (hub radius included), kg m²:
    /// the angular momentum about x̄1 of a rigid spin at 1 rad/s, from the mass invariants. Section
    /// rotary inertia about axes across the blade is not modelled (Bernoulli-Euler mass), so it is
    /// ∫ μ r² for a straight blade.
    pub inertia_x1: f64,
    /// Rotor azimuth: hinge angle about x̄1, unwrapped, rad.
    pub rotor_azimuth: f64,
    /// Every moving frame, inner to outer.
    pub frames: Vec<FrameOutput>,
    /// Largest constraint residual after the last step, m (rotation constraints scaled by the blade length).
    pub constraint_residual: f64,
    /// Newton iterations of the last step (all substeps of the last `advance`).
    pub newton_iterations: usize,
    /// Frame updates of the last step (all substeps of the last `advance`).
    pub frame_updates: usize,
    /// Largest frame gap max(|u_A|, |u_B|) after the last step, m.
    pub frame_gap: f64,
    /// Fixed-frame position of the load point (`load_radius`), m.
    pub load_point: [f64; 3],
    /// Total point force there (Eq. 55 load plus `F_ext`), fixed frame, N.
    pub load_force: [f64; 3],
    /// Every load station, inner to outer.
    pub stations: Vec<StationOutput>,
}

/// The outputs formed from the mass integrals of the state (`Scene::diagnostics`), which most of an
/// output's cost goes into; the ones `Scene::loads_and_motion` leaves NaN.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Diagnostics {
    /// Kinetic energy, J.
    pub kinetic_energy: f64,
    /// Elastic strain energy ½ yᵀ Ke y summed over substructures, J.
    pub strain_energy: f64,
    /// Angular momentum about the rotor axis, N m s.
    pub angular_momentum: f64,
    /// Rigid inertia about the rotor axis in the current shape, kg m² (`Outputs::inertia_x1`).
    pub inertia_x1: f64,
}

impl Outputs {
    /// Puts `d` into the fields it holds.
    pub fn set_diagnostics(&mut self, d: &Diagnostics) {
        self.kinetic_energy = d.kinetic_energy;
        self.strain_energy = d.strain_energy;
        self.angular_momentum = d.angular_momentum;
        self.inertia_x1 = d.inertia_x1;
    }
}
