//! One FMU instance: the calling-sequence rules of each function, marshalling of values through the
//! variable table, and the mapping of solver errors. The ABI functions in `abi.rs` are thin wrappers.

use std::ffi::{CString, c_char, c_int};
use std::path::PathBuf;

use crate::scene::Scene;

use super::logging::Logger;
use super::resources::{resource_dir, scene_config};
use super::state::{self, Core, MachineState, Saved};
use super::types::{FMI2_CO_SIMULATION, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED};
use super::variables::{Binding, Causality, VarType, Variable, by_vr, guid};

const INSTANCE_MAGIC: u64 = 0x666c_6578_626c_6164; // "flexblad"

/// Tolerance when comparing FMU times (fmpy's communication points carry rounding).
fn time_tol(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

pub struct Instance {
    magic: u64,
    pub log: Logger,
    resources: Option<PathBuf>,
    guid: String,
    pub core: Core,
    /// The strings returned by the last fmi2GetString (valid until the next call).
    strings: Vec<CString>,
}

/// Checks fmi2Instantiate's arguments: the GUID of the model description against the binary's, and
/// the interface type.
pub fn check_instantiate(given_guid: &str, fmu_type: c_int) -> Result<String, String> {
    let guid = guid();
    if given_guid != guid {
        return Err(format!(
            "GUID mismatch: the importer passed {given_guid}, this binary was built for {guid} \
             (modelDescription.xml and binary do not belong together)"
        ));
    }
    if fmu_type != FMI2_CO_SIMULATION {
        return Err(format!("fmuType {fmu_type}: flexblade is a co-simulation FMU only (fmi2CoSimulation = 1)"));
    }
    Ok(guid)
}

fn lookup(vr: u32, ty: VarType) -> Result<&'static Variable, String> {
    match by_vr(vr) {
        Some(v) if v.var_type() == ty => Ok(v),
        Some(v) => Err(format!("value reference {vr} is the {:?} variable '{}', not a {ty:?}", v.var_type(), v.name)),
        None => Err(format!("unknown value reference {vr} (no {ty:?} variable has it)")),
    }
}

impl Instance {
    /// A new instance in state `instantiated`; `check_instantiate` has passed.
    pub fn new(log: Logger, guid: String, resource_location: Option<&str>) -> Instance {
        let resources = resource_location.and_then(resource_dir);
        if resources.is_none() {
            log.info(&format!(
                "fmuResourceLocation {resource_location:?} is not a file: URI; relative blade files are looked up in the current directory only"
            ));
        }
        Instance { magic: INSTANCE_MAGIC, log, resources, guid, core: Core::new(), strings: Vec::new() }
    }

    pub fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    /// Marks the instance as freed (a later call with the same pointer is then refused, as far as the
    /// memory still holds it).
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    // ---- life cycle ----

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop >= start) || !stop.is_finite() {
                return Err(format!("stopTime = {stop} must be finite and >= startTime = {start}"));
            }
        }
        if let Some(tol) = tolerance {
            self.log.info(&format!("fmi2SetupExperiment tolerance {tol} is not used: the Newton tolerance is the parameter newton_tol (the parameter tolerance is the accuracy of modes = auto)"));
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), String> {
        self.core.state = MachineState::InitializationMode;
        Ok(())
    }

    /// Builds the scene from the (now final) parameters.
    pub fn exit_initialization_mode(&mut self) -> Result<(), String> {
        if self.core.scene.is_none() {
            self.build_scene()?;
        }
        // Inputs set during initialization hold from t = 0: make the initial accelerations agree.
        let inputs = self.core.inputs;
        if let Some(scene) = self.core.scene.as_mut() {
            scene.set_initial_inputs(&inputs).map_err(|e| e.to_string())?;
        }
        self.core.clear_outputs();
        self.core.state = MachineState::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) {
        self.core.state = MachineState::Terminated;
    }

    /// Back to `instantiated` with every value at its start value.
    pub fn reset(&mut self) {
        self.core = Core::new();
        self.strings.clear();
    }

    fn build_scene(&mut self) -> Result<(), String> {
        let cfg = scene_config(&self.core.params, self.resources.as_deref()).map_err(|e| e.to_string())?;
        let mut scene = Scene::new(&cfg).map_err(|e| e.to_string())?;
        self.log_messages(&mut scene);
        if self.log.enabled(super::logging::Category::Solver) {
            self.log.info(&format!("scene built: {} generalized coordinates", scene.n_dof()));
        }
        self.core.scene = Some(scene);
        self.core.clear_outputs();
        Ok(())
    }

    fn log_messages(&self, scene: &mut Scene) {
        for m in scene.take_messages() {
            self.log_message(&m);
        }
    }

    /// A scene message: "warning: ..." as a warning (logStatusWarning), anything else as solver information.
    fn log_message(&self, m: &str) {
        match m.strip_prefix("warning: ") {
            Some(w) => self.log.log(super::types::Status::Warning, super::logging::Category::Warning, w),
            None => self.log.info(m),
        }
    }

    /// The scene, built on demand in initializationMode (the parameters set so far are used, and a later
    /// Set of a parameter discards it again).
    fn ensure_scene(&mut self, what: &str) -> Result<&mut Scene, String> {
        if self.core.scene.is_none() {
            if self.core.state != MachineState::InitializationMode {
                return Err(format!("'{what}' is not available: the scene was not built (initialization did not complete)"));
            }
            self.build_scene()?;
        }
        Ok(self.core.scene.as_mut().expect("built above"))
    }

    fn ensure_outputs(&mut self, what: &str) -> Result<(), String> {
        if self.core.outputs.is_none() {
            let o = self.ensure_scene(what)?.loads_and_motion();
            self.core.outputs = Some(o);
        }
        Ok(())
    }

    fn ensure_diagnostics(&mut self, what: &str) -> Result<(), String> {
        if self.core.diagnostics.is_none() {
            let d = self.ensure_scene(what)?.diagnostics();
            self.core.diagnostics = Some(d);
        }
        Ok(())
    }

    // ---- stepping ----

    pub fn do_step(&mut self, point: f64, h: f64) -> Result<(), String> {
        let t = self.core.time();
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communicationStepSize = {h} must be > 0 and finite"));
        }
        if !point.is_finite() || (point - t).abs() > time_tol(t) {
            return Err(format!("currentCommunicationPoint = {point} is not the current time t = {t}"));
        }
        if let Some(stop) = self.core.stop_time {
            if t + h > stop + time_tol(stop) {
                return Err(format!("a step of {h} s from t = {t} passes the stopTime {stop} of fmi2SetupExperiment"));
            }
        }
        let inputs = self.core.inputs;
        let scene = self.core.scene.as_mut().ok_or("internal: no scene in stepComplete")?;
        let result = scene.advance(h, &inputs);
        let messages = scene.take_messages();
        for m in messages {
            self.log_message(&m);
        }
        match result {
            Ok(()) => {
                self.core.clear_outputs();
                Ok(())
            }
            Err(e) => {
                self.core.state = MachineState::StepFailed;
                Err(format!("step from t = {t} by h = {h} failed, state kept as before the step: {e}"))
            }
        }
    }

    pub fn last_successful_time(&self, kind: c_int) -> Result<f64, String> {
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(self.core.time())
        } else {
            Err(format!("status kind {kind} is not a Real status (fmi2LastSuccessfulTime = 2 is)"))
        }
    }

    pub fn terminated_status(&self, kind: c_int) -> Result<bool, String> {
        if kind == FMI2_TERMINATED {
            Ok(false)
        } else {
            Err(format!("status kind {kind} is not a Boolean status (fmi2Terminated = 3 is)"))
        }
    }

    // ---- Get* ----

    /// Looks every value reference up first (no partial results), builds what the values need, then
    /// fills `out` with `read`.
    fn read<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        ty: VarType,
        read: impl Fn(&Variable, &Core) -> T,
    ) -> Result<(), String> {
        // The first variable that needs each of: the scene, its outputs, its diagnostics.
        let (mut scene, mut outputs, mut diagnostics) = (None, None, None);
        for &vr in vrs {
            let v = lookup(vr, ty)?;
            let need = match v.binding {
                Binding::Output(_) | Binding::OutputInteger(_) => &mut outputs,
                Binding::Diagnostic(_) => &mut diagnostics,
                Binding::Calculated(_) => &mut scene,
                _ => continue,
            };
            need.get_or_insert(v.name);
        }
        if let Some(name) = scene {
            self.ensure_scene(name)?;
        }
        if let Some(name) = outputs {
            self.ensure_outputs(name)?;
        }
        if let Some(name) = diagnostics {
            self.ensure_diagnostics(name)?;
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = read(lookup(vr, ty)?, &self.core);
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.read(vrs, out, VarType::Real, |v, c| match v.binding {
            Binding::Real { get, .. } => get(&c.params),
            Binding::Input { get, .. } => get(&c.inputs),
            Binding::Output(get) => get(c.outputs.as_ref().expect("ensured")),
            Binding::Diagnostic(get) => get(c.diagnostics.as_ref().expect("ensured")),
            _ => unreachable!("not a Real binding"),
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [c_int]) -> Result<(), String> {
        let clamp = |x: i64| x.clamp(c_int::MIN as i64, c_int::MAX as i64) as c_int;
        self.read(vrs, out, VarType::Integer, |v, c| match v.binding {
            Binding::Integer { get, .. } => clamp(get(&c.params)),
            Binding::OutputInteger(get) => clamp(get(c.outputs.as_ref().expect("ensured"))),
            Binding::Calculated(get) => clamp(get(c.scene.as_ref().expect("ensured"))),
            _ => unreachable!("not an Integer binding"),
        })
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [c_int]) -> Result<(), String> {
        self.read(vrs, out, VarType::Boolean, |v, c| match v.binding {
            Binding::Boolean { get, .. } => get(&c.params) as c_int,
            _ => unreachable!("not a Boolean binding"),
        })
    }

    /// The returned pointers stay valid until the next fmi2GetString or FreeInstance.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Result<(), String> {
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match lookup(vr, VarType::String)?.binding {
                Binding::String { get, .. } => strings.push(CString::new(get(&self.core.params)).unwrap_or_default()),
                _ => unreachable!("not a String binding"),
            }
        }
        self.strings = strings;
        for (slot, s) in out.iter_mut().zip(&self.strings) {
            *slot = s.as_ptr();
        }
        Ok(())
    }

    // ---- Set* ----

    /// Whether `v` may be set in the current state (the state itself was checked by the guard).
    fn settable(&self, v: &Variable) -> Result<(), String> {
        let state = self.core.state;
        match v.causality() {
            Causality::Input => Ok(()),
            Causality::Parameter if state != MachineState::StepComplete => Ok(()),
            Causality::Parameter => Err(format!(
                "'{}' is a fixed parameter and cannot be set after initialization (state {})",
                v.name,
                state.name()
            )),
            Causality::CalculatedParameter => Err(format!("'{}' is a calculated parameter and cannot be set", v.name)),
            Causality::Output => Err(format!("'{}' is an output and cannot be set", v.name)),
        }
    }

    /// Checks every (vr, value) pair first, then applies them all (all or nothing).
    fn write<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        ty: VarType,
        check: impl Fn(&Variable, T) -> Result<(), String>,
        apply: impl Fn(&Variable, &mut Core, T),
    ) -> Result<(), String> {
        let mut params_changed = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = lookup(vr, ty)?;
            self.settable(v)?;
            check(v, x)?;
            params_changed |= v.is_parameter();
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            apply(lookup(vr, ty)?, &mut self.core, x);
        }
        if params_changed {
            // A scene built early in initializationMode no longer matches the parameters.
            self.core.scene = None;
            self.core.clear_outputs();
        }
        Ok(())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.write(vrs, values, VarType::Real, |v, x| v.check_range(x), |v, c, x| match v.binding {
            Binding::Real { set, .. } => set(&mut c.params, x),
            Binding::Input { set, .. } => set(&mut c.inputs, x),
            _ => unreachable!("settable Real"),
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[c_int]) -> Result<(), String> {
        self.write(vrs, values, VarType::Integer, |v, x| v.check_range(x as f64), |v, c, x| match v.binding {
            Binding::Integer { set, .. } => set(&mut c.params, x as i64),
            _ => unreachable!("settable Integer"),
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[c_int]) -> Result<(), String> {
        self.write(vrs, values, VarType::Boolean, |_, _| Ok(()), |v, c, x| match v.binding {
            Binding::Boolean { set, .. } => set(&mut c.params, x != 0),
            _ => unreachable!("settable Boolean"),
        })
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), String> {
        self.write(vrs, values, VarType::String, |_, _| Ok(()), |v, c, x| match v.binding {
            Binding::String { set, .. } => set(&mut c.params, x),
            _ => unreachable!("settable String"),
        })
    }

    // ---- FMU state ----

    /// fmi2SetFMUstate. A snapshot goes back into the instance's own scene when it was taken of it
    /// (the usual rollback); otherwise (after fmi2Reset, or a state of a scene since rebuilt) the
    /// scene is rebuilt from the state's parameters first. On error the instance is unchanged.
    pub fn set_state(&mut self, saved: &Saved) -> Result<(), String> {
        let scene = match &saved.snapshot {
            None => saved.core.scene.clone(),
            Some(snap) => match self.core.scene.take() {
                Some(mut scene) if scene.holds(snap) => {
                    let restored = scene.restore(snap).map_err(|e| e.to_string());
                    if let Err(e) = restored {
                        self.core.scene = Some(scene);
                        return Err(e);
                    }
                    Some(scene)
                }
                own => {
                    self.core.scene = own;
                    let cfg = scene_config(&saved.core.params, self.resources.as_deref()).map_err(|e| e.to_string())?;
                    let mut scene = Scene::new(&cfg).map_err(|e| e.to_string())?;
                    scene.restore(snap).map_err(|e| e.to_string())?;
                    self.log_messages(&mut scene);
                    Some(scene)
                }
            },
        };
        self.core = saved.core.without_scene();
        self.core.scene = scene;
        self.strings.clear();
        Ok(())
    }

    pub fn serialize(&self, saved: &Saved) -> Vec<u8> {
        state::serialize(saved, &self.guid)
    }

    /// Rebuilds a state: the scene from the stored parameters, then its state vector.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Core, String> {
        let state::Decoded { mut core, scene_state } = state::deserialize(bytes, &self.guid)?;
        if let Some(v) = scene_state {
            let cfg = scene_config(&core.params, self.resources.as_deref()).map_err(|e| e.to_string())?;
            let mut scene = Scene::new(&cfg).map_err(|e| e.to_string())?;
            scene.set_state_vector(&v).map_err(|e| e.to_string())?;
            self.log_messages(&mut scene);
            core.scene = Some(scene);
        }
        Ok(core)
    }
}
