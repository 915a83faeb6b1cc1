//! The FMI state machine and the FMU state: what an instance holds, and its serialized form.

use crate::scene::{Diagnostics, Inputs, Outputs, Scene, Snapshot};

use super::variables::{Binding, Params, VARIABLES, Value};

/// The states of the FMI 2.0 co-simulation state machine that this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    /// The last DoStep failed; the instance still holds the state from before that step.
    StepFailed = 3,
    Terminated = 4,
    /// An internal error (a caught panic); only Get*, FMU state functions, Reset and FreeInstance.
    Error = 5,
}

impl MachineState {
    pub const fn bit(self) -> u8 {
        1 << self as u8
    }
    fn from_code(c: u8) -> Option<MachineState> {
        use MachineState::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error].get(c as usize).copied()
    }
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initializationMode",
            MachineState::StepComplete => "stepComplete",
            MachineState::StepFailed => "stepFailed",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
        }
    }
    /// Whether the scene exists in this state (it is built at ExitInitializationMode).
    fn has_scene(self) -> bool {
        matches!(self, MachineState::StepComplete | MachineState::StepFailed | MachineState::Terminated)
    }
}

/// Masks of the states each function may run in (FMI-NOTES' table).
pub mod mask {
    use super::MachineState::*;
    pub const INSTANTIATED: u8 = Instantiated.bit();
    pub const INIT: u8 = InitializationMode.bit();
    pub const STEP_COMPLETE: u8 = StepComplete.bit();
    pub const TERMINATE: u8 = StepComplete.bit() | StepFailed.bit();
    pub const SET: u8 = Instantiated.bit() | InitializationMode.bit() | StepComplete.bit();
    pub const GET: u8 =
        InitializationMode.bit() | StepComplete.bit() | StepFailed.bit() | Terminated.bit() | Error.bit();
    pub const STATUS: u8 = StepComplete.bit() | StepFailed.bit() | Terminated.bit();
    pub const ANY: u8 = u8::MAX;
    pub const NONE: u8 = 0;
}

/// Everything an FMU state holds; `Clone` is fmi2GetFMUstate.
#[derive(Debug, Clone)]
pub struct Core {
    pub state: MachineState,
    pub params: Params,
    pub inputs: Inputs,
    /// fmi2SetupExperiment's startTime: the FMU time of the scene's t = 0.
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Built at ExitInitializationMode (or earlier, when outputs are read in initializationMode).
    pub scene: Option<Scene>,
    /// `scene.loads_and_motion()` at the current time, computed on the first Get* of one after a step.
    pub outputs: Option<Outputs>,
    /// `scene.diagnostics()` at the current time, computed on the first Get* of one after a step (most
    /// of an output's cost, which a master that reads no energies does not pay).
    pub diagnostics: Option<Diagnostics>,
}

impl Core {
    pub fn new() -> Core {
        Core {
            state: MachineState::Instantiated,
            params: Params::default(),
            inputs: Inputs::default(),
            start_time: 0.0,
            stop_time: None,
            scene: None,
            outputs: None,
            diagnostics: None,
        }
    }
    /// Forgets the outputs computed at the current time (after a step, or when the scene changes).
    pub fn clear_outputs(&mut self) {
        self.outputs = None;
        self.diagnostics = None;
    }
    /// The FMU time.
    pub fn time(&self) -> f64 {
        self.start_time + self.scene.as_ref().map_or(0.0, |s| s.time())
    }
    /// A copy of everything but the scene.
    pub fn without_scene(&self) -> Core {
        Core {
            state: self.state,
            params: self.params.clone(),
            inputs: self.inputs,
            start_time: self.start_time,
            stop_time: self.stop_time,
            scene: None,
            outputs: self.outputs.clone(),
            diagnostics: self.diagnostics.clone(),
        }
    }
}

/// An FMU state (what an fmi2FMUstate holds): the core, with its scene as the scene's `Snapshot`
/// (fmi2GetFMUstate: restored into the instance's own scene, which it was taken of), or whole (a
/// deserialized state, whose scene was rebuilt from its parameters).
#[derive(Debug, Clone)]
pub struct Saved {
    pub core: Core,
    pub snapshot: Option<Snapshot>,
}

impl Saved {
    /// fmi2GetFMUstate: the core and a snapshot of its scene.
    pub fn of(core: &Core) -> Saved {
        Saved { core: core.without_scene(), snapshot: core.scene.as_ref().map(Scene::snapshot) }
    }

    /// A whole core (a deserialized state).
    pub fn whole(core: Core) -> Saved {
        Saved { core, snapshot: None }
    }

    /// The scene's state vector, if the state holds a scene.
    fn scene_state(&self) -> Option<Vec<f64>> {
        match (&self.snapshot, &self.core.scene) {
            (Some(s), _) => Some(s.state_vector()),
            (None, Some(scene)) => Some(scene.state_vector()),
            (None, None) => None,
        }
    }
}

impl Default for Core {
    fn default() -> Self {
        Core::new()
    }
}

const MAGIC: &[u8; 8] = b"FLXBLDST";
/// 2: the state vector carries the source of its K̂ factorization (`State::k_source`).
/// 3: and generalized-α's pseudo-acceleration (`State::acc`, empty for Newmark).
/// 4: and each frame's last update time (`State::frame_times`, for lazy frame updates).
/// 5: and the precone and the station loads of the last step (`State::precone`, `State::station_loads`).
/// 6: and the consistent multipliers of the trapezoidal rule (`State::lam_out`).
const VERSION: u32 = 6;

/// FNV-1a, 64 bit: the checksum at the end of a serialized state.
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x100000001b3))
}

/// The serialized form: magic, version, GUID, machine state, times, the inputs and every parameter (in table
/// order, each with its value reference and type), the scene's state vector, and an FNV-1a checksum.
pub fn serialize(saved: &Saved, guid: &str) -> Vec<u8> {
    let core = &saved.core;
    let mut w = Writer(Vec::with_capacity(1024));
    w.0.extend_from_slice(MAGIC);
    w.u32(VERSION);
    w.str(guid);
    w.u8(core.state as u8);
    w.f64(core.start_time);
    w.u8(core.stop_time.is_some() as u8);
    w.f64(core.stop_time.unwrap_or(0.0));
    for v in VARIABLES {
        if let Binding::Input { get, .. } = v.binding {
            w.f64(get(&core.inputs));
        }
    }
    let params: Vec<_> = VARIABLES.iter().filter(|v| v.is_parameter()).collect();
    w.u32(params.len() as u32);
    for v in params {
        w.u32(v.vr);
        match v.param_value(&core.params).expect("a parameter has a value") {
            Value::Real(x) => {
                w.u8(0);
                w.f64(x)
            }
            Value::Integer(x) => {
                w.u8(1);
                w.u64(x as u64)
            }
            Value::Boolean(x) => {
                w.u8(2);
                w.u8(x as u8)
            }
            Value::String(s) => {
                w.u8(3);
                w.str(&s)
            }
        }
    }
    match (saved.scene_state(), core.state.has_scene()) {
        (Some(v), true) => {
            w.u8(1);
            w.u64(v.len() as u64);
            for x in v {
                w.f64(x);
            }
        }
        _ => w.u8(0),
    }
    let sum = fnv1a_64(&w.0);
    w.u64(sum);
    w.0
}

/// What a serialized state holds before its scene is rebuilt.
#[derive(Debug)]
pub struct Decoded {
    pub core: Core,
    /// The scene's state vector, when the state has a scene.
    pub scene_state: Option<Vec<f64>>,
}

/// Parses and checks a serialized state. Every inconsistency is an error naming what is wrong.
pub fn deserialize(bytes: &[u8], guid: &str) -> Result<Decoded, String> {
    if bytes.len() < MAGIC.len() + 4 + 8 {
        return Err(format!("serialized state of {} bytes is too short", bytes.len()));
    }
    if &bytes[..MAGIC.len()] != MAGIC {
        return Err("not a flexblade FMU state (wrong magic number)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a_64(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("checksum mismatch: the serialized state is corrupted".into());
    }
    let mut r = Reader { buf: body, pos: MAGIC.len() };
    let version = r.u32()?;
    if version != VERSION {
        return Err(format!("serialized state version {version}, this FMU reads version {VERSION}"));
    }
    let g = r.str()?;
    if g != guid {
        return Err(format!("serialized state of another FMU build (GUID {g}, this FMU is {guid})"));
    }
    let code = r.u8()?;
    let state = MachineState::from_code(code).ok_or_else(|| format!("unknown machine state {code}"))?;
    let mut core = Core::new();
    core.state = state;
    core.start_time = r.finite("startTime")?;
    let stop_defined = r.bool("stopTimeDefined")?;
    let stop = r.finite("stopTime")?;
    core.stop_time = stop_defined.then_some(stop);
    for v in VARIABLES {
        if let Binding::Input { set, .. } = v.binding {
            set(&mut core.inputs, r.finite(v.name)?);
        }
    }
    let params: Vec<_> = VARIABLES.iter().filter(|v| v.is_parameter()).collect();
    let n = r.u32()? as usize;
    if n != params.len() {
        return Err(format!("{n} parameters, this FMU has {}", params.len()));
    }
    for v in params {
        let vr = r.u32()?;
        if vr != v.vr {
            return Err(format!("parameter value reference {vr} where {} ({}) was expected", v.vr, v.name));
        }
        let tag = r.u8()?;
        let bad_type = || format!("parameter '{}' has type tag {tag}", v.name);
        match v.binding {
            Binding::Real { set, .. } if tag == 0 => {
                let x = r.f64()?;
                v.check_range(x)?;
                set(&mut core.params, x)
            }
            Binding::Integer { set, .. } if tag == 1 => {
                let x = r.u64()? as i64;
                v.check_range(x as f64)?;
                set(&mut core.params, x)
            }
            Binding::Boolean { set, .. } if tag == 2 => set(&mut core.params, r.bool(v.name)?),
            Binding::String { set, .. } if tag == 3 => set(&mut core.params, &r.str()?),
            _ => return Err(bad_type()),
        }
    }
    let has_scene = r.bool("scene flag")?;
    if has_scene != state.has_scene() {
        return Err(if has_scene {
            format!("machine state {} cannot carry a scene", state.name())
        } else {
            format!("machine state {} needs a scene", state.name())
        });
    }
    let scene_state = if has_scene {
        let n = r.u64()? as usize;
        if n > r.remaining() / 8 {
            return Err(format!("scene state of {n} numbers does not fit in the {} bytes left", r.remaining()));
        }
        Some((0..n).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?)
    } else {
        None
    };
    if r.remaining() != 0 {
        return Err(format!("{} unexpected bytes after the state", r.remaining()));
    }
    Ok(Decoded { core, scene_state })
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, x: u8) {
        self.0.push(x)
    }
    fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes())
    }
    fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes())
    }
    fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_bits().to_le_bytes())
    }
    fn str(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.0.extend_from_slice(s.as_bytes())
    }
}

struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if n > self.remaining() {
            return Err(format!("serialized state truncated at byte {}", self.pos));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn bool(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("{what}: {b} is not a boolean")),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn finite(&mut self, what: &str) -> Result<f64, String> {
        let x = self.f64()?;
        if x.is_finite() { Ok(x) } else { Err(format!("{what}: {x} is not finite")) }
    }
    fn str(&mut self) -> Result<String, String> {
        let n = self.u32()? as usize;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| "a string is not UTF-8".to_string())
    }
}
