//! The exported FMI 2.0 co-simulation functions. Each one checks its pointers, runs its body through
//! [`guard`] (instance pointer, allowed states, panics, logging of the reason of an error) and hands the
//! work to [`Instance`]. Nothing here is global: an instance is the only state.

#![allow(non_snake_case)]

use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

use super::instance::{Instance, check_instantiate};
use super::logging::{Category, Logger};
use super::state::{Core, MachineState, mask};
use super::types::*;

const OK: StatusCode = Status::Ok as StatusCode;
const ERROR: StatusCode = Status::Error as StatusCode;

/// What an fmi2FMUstate points to.
struct SavedState {
    magic: u64,
    core: Core,
}

const STATE_MAGIC: u64 = 0x666c_7862_7374_6174; // "flxbstat"

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_default()
}

/// # Safety
/// `c` is null or a pointer returned by fmi2Instantiate and not yet freed.
unsafe fn instance<'a>(c: Component) -> Option<&'a mut Instance> {
    let inst = unsafe { (c as *mut Instance).as_mut()? };
    inst.is_valid().then_some(inst)
}

/// The common frame of every function that takes an instance: a null or foreign pointer is refused, the
/// call must be allowed in the current state (`allowed`, a mask of `MachineState` bits), a panic becomes
/// fmi2Error and moves the instance to `error`, and the reason of every error is logged.
fn guard(c: Component, fname: &str, allowed: u8, body: impl FnOnce(&mut Instance) -> Result<(), String>) -> StatusCode {
    // SAFETY: the importer passes what fmi2Instantiate returned (the FMI contract).
    let Some(inst) = (unsafe { instance(c) }) else {
        return ERROR;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.enabled(Category::Calls) {
            inst.log.log(Status::Ok, Category::Calls, &format!("{fname} (state {}, t = {})", inst.core.state.name(), inst.core.time()));
        }
        if allowed & inst.core.state.bit() == 0 {
            return Err(format!("illegal call sequence: {fname} is not allowed in state {}", inst.core.state.name()));
        }
        body(inst)
    }));
    match result {
        Ok(Ok(())) => OK,
        Ok(Err(msg)) => {
            inst.log.error(&format!("{fname}: {msg}"));
            ERROR
        }
        Err(p) => {
            inst.core.state = MachineState::Error;
            inst.log.error(&format!("{fname}: internal error (panic: {}); the instance is now in state error", panic_message(&*p)));
            ERROR
        }
    }
}

/// A slice of `n` items at `p` (`n` = 0 allows null).
///
/// # Safety
/// `p` points to `n` valid items when not null.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} elements"));
    }
    if n > isize::MAX as usize / size_of::<T>().max(1) {
        return Err(format!("{what}: {n} elements is not a valid length"));
    }
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `p` points to `n` writable items when not null.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    unsafe { slice(p as *const T, n, what) }?;
    Ok(if n == 0 { &mut [] } else { unsafe { std::slice::from_raw_parts_mut(p, n) } })
}

/// # Safety
/// `p` is null or a NUL-terminated string.
unsafe fn string<'a>(p: FmiString, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| format!("{what} is not UTF-8"))
}

/// # Safety
/// `s` is null or an fmi2FMUstate of this FMU.
unsafe fn saved<'a>(s: FmuState) -> Result<&'a mut SavedState, String> {
    match unsafe { (s as *mut SavedState).as_mut() } {
        Some(st) if st.magic == STATE_MAGIC => Ok(st),
        Some(_) => Err("FMUstate is not a state of this FMU".into()),
        None => Err("FMUstate is NULL".into()),
    }
}

// ---------------------------------------------------------------- inquire, instantiate, free

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0 contract: `categories` holds `n` strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: Component, on: Boolean, n: usize, categories: *const FmiString) -> StatusCode {
    guard(c, "fmi2SetDebugLogging", mask::ANY, |inst| {
        let cats = unsafe { slice(categories, n, "categories") }?;
        let names = cats.iter().map(|&p| unsafe { string(p, "a category") }).collect::<Result<Vec<_>, _>>()?;
        inst.log.set_debug_logging(on != FMI2_FALSE, &names)
    })
}

/// # Safety
/// FMI 2.0 contract: the strings are null or NUL-terminated, `functions` is null or valid and outlives
/// the instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: FmiString,
    fmu_type: c_int,
    fmu_guid: FmiString,
    resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    catch_unwind(AssertUnwindSafe(|| {
        let name = unsafe { string(instance_name, "instanceName") };
        let log = unsafe { Logger::new(functions, name.as_deref().unwrap_or("flexblade"), logging_on != FMI2_FALSE) };
        let checked = name.and_then(|_| unsafe { string(fmu_guid, "fmuGUID") }).and_then(|g| check_instantiate(g, fmu_type));
        let location = if resource_location.is_null() { None } else { unsafe { string(resource_location, "fmuResourceLocation") }.ok() };
        match checked {
            Ok(guid) => Box::into_raw(Box::new(Instance::new(log, guid, location))) as Component,
            Err(msg) => {
                log.error(&format!("fmi2Instantiate: {msg}"));
                ptr::null_mut()
            }
        }
    }))
    .unwrap_or(ptr::null_mut())
}

/// # Safety
/// `c` is null or an instance not yet freed; no other call on it runs.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = unsafe { instance(c) } {
            inst.invalidate();
            drop(unsafe { Box::from_raw(c as *mut Instance) });
        }
    }));
}

// ---------------------------------------------------------------- life cycle

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetupExperiment(
    c: Component,
    tolerance_defined: Boolean,
    tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> StatusCode {
    guard(c, "fmi2SetupExperiment", mask::INSTANTIATED, |inst| {
        inst.setup_experiment(
            (tolerance_defined != FMI2_FALSE).then_some(tolerance),
            start_time,
            (stop_time_defined != FMI2_FALSE).then_some(stop_time),
        )
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterInitializationMode(c: Component) -> StatusCode {
    guard(c, "fmi2EnterInitializationMode", mask::INSTANTIATED, |inst| inst.enter_initialization_mode())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2ExitInitializationMode(c: Component) -> StatusCode {
    guard(c, "fmi2ExitInitializationMode", mask::INIT, |inst| inst.exit_initialization_mode())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Terminate(c: Component) -> StatusCode {
    guard(c, "fmi2Terminate", mask::TERMINATE, |inst| {
        inst.terminate();
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Reset(c: Component) -> StatusCode {
    guard(c, "fmi2Reset", mask::ANY, |inst| {
        inst.reset();
        Ok(())
    })
}

// ---------------------------------------------------------------- Get* / Set*

macro_rules! getter {
    ($fname:ident, $t:ty, $method:ident) => {
        /// # Safety
        /// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: Component, vr: *const ValueReference, nvr: usize, value: *mut $t) -> StatusCode {
            guard(c, stringify!($fname), mask::GET, |inst| {
                let vrs = unsafe { slice(vr, nvr, "vr") }?;
                let out = unsafe { slice_mut(value, nvr, "value") }?;
                inst.$method(vrs, out)
            })
        }
    };
}

macro_rules! setter {
    ($fname:ident, $t:ty, $method:ident) => {
        /// # Safety
        /// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: Component, vr: *const ValueReference, nvr: usize, value: *const $t) -> StatusCode {
            guard(c, stringify!($fname), mask::SET, |inst| {
                let vrs = unsafe { slice(vr, nvr, "vr") }?;
                let vals = unsafe { slice(value, nvr, "value") }?;
                inst.$method(vrs, vals)
            })
        }
    };
}

getter!(fmi2GetReal, Real, get_real);
getter!(fmi2GetInteger, Integer, get_integer);
getter!(fmi2GetBoolean, Boolean, get_boolean);
getter!(fmi2GetString, FmiString, get_string);
setter!(fmi2SetReal, Real, set_real);
setter!(fmi2SetInteger, Integer, set_integer);
setter!(fmi2SetBoolean, Boolean, set_boolean);

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements, each a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(c: Component, vr: *const ValueReference, nvr: usize, value: *const FmiString) -> StatusCode {
    guard(c, "fmi2SetString", mask::SET, |inst| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let ptrs = unsafe { slice(value, nvr, "value") }?;
        let vals = ptrs.iter().map(|&p| unsafe { string(p, "a string value") }).collect::<Result<Vec<_>, _>>()?;
        inst.set_string(vrs, &vals)
    })
}

// ---------------------------------------------------------------- FMU state

/// # Safety
/// `state` is null or points to null or to an FMUstate of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> StatusCode {
    guard(c, "fmi2GetFMUstate", mask::ANY, |inst| {
        let slot = unsafe { state.as_mut() }.ok_or("FMUstate pointer is NULL")?;
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(SavedState { magic: STATE_MAGIC, core: inst.core.clone() })) as FmuState;
        } else {
            unsafe { saved(*slot) }?.core = inst.core.clone();
        }
        Ok(())
    })
}

/// # Safety
/// `state` is null or an FMUstate of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> StatusCode {
    guard(c, "fmi2SetFMUstate", mask::ANY, |inst| {
        let s = unsafe { saved(state) }?;
        inst.set_state(&s.core);
        Ok(())
    })
}

/// # Safety
/// `state` is null or points to null or to an FMUstate of this FMU, which is freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> StatusCode {
    guard(c, "fmi2FreeFMUstate", mask::ANY, |_| {
        let slot = unsafe { state.as_mut() }.ok_or("FMUstate pointer is NULL")?;
        if !slot.is_null() {
            let s = unsafe { saved(*slot) }?;
            s.magic = 0;
            drop(unsafe { Box::from_raw(*slot as *mut SavedState) });
            *slot = ptr::null_mut();
        }
        Ok(())
    })
}

/// # Safety
/// `state` is an FMUstate of this FMU; `size` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: Component, state: FmuState, size: *mut usize) -> StatusCode {
    guard(c, "fmi2SerializedFMUstateSize", mask::ANY, |inst| {
        let s = unsafe { saved(state) }?;
        let out = unsafe { size.as_mut() }.ok_or("size is NULL")?;
        *out = inst.serialize(&s.core).len();
        Ok(())
    })
}

/// # Safety
/// `state` is an FMUstate of this FMU; `buffer` holds `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: Component, state: FmuState, buffer: *mut Byte, size: usize) -> StatusCode {
    guard(c, "fmi2SerializeFMUstate", mask::ANY, |inst| {
        let s = unsafe { saved(state) }?;
        let bytes = inst.serialize(&s.core);
        if size < bytes.len() {
            return Err(format!("buffer of {size} bytes, the state needs {} (fmi2SerializedFMUstateSize)", bytes.len()));
        }
        let out = unsafe { slice_mut(buffer as *mut u8, bytes.len(), "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// # Safety
/// `buffer` holds `size` bytes; `state` is writable and points to null or an FMUstate of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: Component, buffer: *const Byte, size: usize, state: *mut FmuState) -> StatusCode {
    guard(c, "fmi2DeSerializeFMUstate", mask::ANY, |inst| {
        let bytes = unsafe { slice(buffer as *const u8, size, "serializedState") }?;
        let slot = unsafe { state.as_mut() }.ok_or("FMUstate pointer is NULL")?;
        let core = inst.deserialize(bytes).map_err(|e| format!("serialized state rejected: {e}"))?;
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(SavedState { magic: STATE_MAGIC, core })) as FmuState;
        } else {
            unsafe { saved(*slot) }?.core = core;
        }
        Ok(())
    })
}

// ---------------------------------------------------------------- unsupported optional functions

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const Real,
    _dv_unknown: *mut Real,
) -> StatusCode {
    guard(c, "fmi2GetDirectionalDerivative", mask::ANY, |_| {
        Err("not supported (providesDirectionalDerivative = false)".into())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *const Real,
) -> StatusCode {
    guard(c, "fmi2SetRealInputDerivatives", mask::ANY, |_| Err("not supported (canInterpolateInputs = false)".into()))
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *mut Real,
) -> StatusCode {
    guard(c, "fmi2GetRealOutputDerivatives", mask::ANY, |_| {
        Err("not supported (maxOutputDerivativeOrder = 0)".into())
    })
}

// ---------------------------------------------------------------- stepping and status

#[unsafe(no_mangle)]
pub extern "C" fn fmi2DoStep(c: Component, point: Real, h: Real, _no_set_prior: Boolean) -> StatusCode {
    guard(c, "fmi2DoStep", mask::STEP_COMPLETE, |inst| inst.do_step(point, h))
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2CancelStep(c: Component) -> StatusCode {
    guard(c, "fmi2CancelStep", mask::ANY, |_| {
        Err("illegal call sequence: fmi2DoStep never returns fmi2Pending, so there is no step to cancel".into())
    })
}

/// # Safety
/// `value` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, _value: *mut StatusCode) -> StatusCode {
    guard(c, "fmi2GetStatus", mask::STATUS, |_| {
        Err(format!("status kind {kind}: fmi2DoStep is never asynchronous, so there is no pending status"))
    })
}

/// # Safety
/// `value` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut Real) -> StatusCode {
    guard(c, "fmi2GetRealStatus", mask::STATUS, |inst| {
        let out = unsafe { value.as_mut() }.ok_or("value is NULL")?;
        *out = inst.last_successful_time(kind)?;
        Ok(())
    })
}

/// # Safety
/// `value` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Component, kind: c_int, _value: *mut Integer) -> StatusCode {
    guard(c, "fmi2GetIntegerStatus", mask::STATUS, |_| Err(format!("status kind {kind}: there is no Integer status")))
}

/// # Safety
/// `value` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, kind: c_int, value: *mut Boolean) -> StatusCode {
    guard(c, "fmi2GetBooleanStatus", mask::STATUS, |inst| {
        let out = unsafe { value.as_mut() }.ok_or("value is NULL")?;
        *out = if inst.terminated_status(kind)? { FMI2_TRUE } else { FMI2_FALSE };
        Ok(())
    })
}

/// # Safety
/// `value` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: Component, kind: c_int, _value: *mut FmiString) -> StatusCode {
    guard(c, "fmi2GetStringStatus", mask::STATUS, |_| {
        Err(format!("status kind {kind}: fmi2DoStep is never asynchronous, so there is no pending status string"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::{by_name, guid};
    use std::ffi::{CString, c_void};
    use std::sync::Mutex;

    /// Collects messages through a C-compatible logger (a real variadic callback is not definable in
    /// stable Rust, so the test logger reads the first variadic argument through a non-variadic
    /// signature, which matches the x86-64 / aarch64 SysV calling conventions for this call).
    unsafe extern "C" fn test_logger(env: *mut c_void, _name: FmiString, status: StatusCode, cat: FmiString, _fmt: FmiString, msg: FmiString) {
        let log = unsafe { &*(env as *const Mutex<Vec<(StatusCode, String, String)>>) };
        let cat = unsafe { CStr::from_ptr(cat) }.to_string_lossy().into_owned();
        let msg = unsafe { CStr::from_ptr(msg) }.to_string_lossy().into_owned();
        log.lock().unwrap().push((status, cat, msg));
    }

    struct Fmu {
        c: Component,
        log: Box<Mutex<Vec<(StatusCode, String, String)>>>,
        _functions: Box<CallbackFunctions>,
    }

    impl Fmu {
        fn new() -> Fmu {
            let log = Box::new(Mutex::new(Vec::new()));
            let functions = Box::new(CallbackFunctions {
                logger: Some(unsafe {
                    std::mem::transmute::<
                        unsafe extern "C" fn(*mut c_void, FmiString, StatusCode, FmiString, FmiString, FmiString),
                        LoggerFn,
                    >(test_logger)
                }),
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: &*log as *const _ as *mut c_void,
            });
            let g = CString::new(guid()).unwrap();
            let c = unsafe {
                fmi2Instantiate(c"a".as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), c"file:///tmp".as_ptr(), &*functions, 0, 0)
            };
            assert!(!c.is_null());
            Fmu { c, log, _functions: functions }
        }
        fn last(&self) -> String {
            self.log.lock().unwrap().last().map(|m| m.2.clone()).unwrap_or_default()
        }
    }

    impl Drop for Fmu {
        fn drop(&mut self) {
            unsafe { fmi2FreeInstance(self.c) }
        }
    }

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().vr
    }

    #[test]
    fn guid_mismatch_returns_null_and_free_null_is_harmless() {
        let c = unsafe { fmi2Instantiate(c"a".as_ptr(), 1, c"{x}".as_ptr(), ptr::null(), ptr::null(), 0, 0) };
        assert!(c.is_null());
        let c = unsafe { fmi2Instantiate(ptr::null(), 1, ptr::null(), ptr::null(), ptr::null(), 0, 0) };
        assert!(c.is_null());
        unsafe { fmi2FreeInstance(ptr::null_mut()) };
        assert_eq!(fmi2DoStep(ptr::null_mut(), 0.0, 1.0, 0), ERROR);
    }

    #[test]
    fn illegal_calls_are_refused_and_logged() {
        let f = Fmu::new();
        assert_eq!(fmi2DoStep(f.c, 0.0, 0.1, 0), ERROR);
        assert!(f.last().contains("illegal call sequence"), "{}", f.last());
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
        assert_eq!(fmi2Terminate(f.c), ERROR);
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(f.c, &vr("alpha"), 1, &mut x) }, ERROR, "Get* in instantiated");
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 30.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 30.0), ERROR);
        assert_eq!(unsafe { fmi2GetReal(f.c, &vr("alpha"), 1, &mut x) }, OK);
        assert_eq!(x, 0.08);
        assert_eq!(unsafe { fmi2GetReal(f.c, ptr::null(), 1, &mut x) }, ERROR);
        assert!(f.last().contains("vr is NULL"), "{}", f.last());
        assert_eq!(unsafe { fmi2GetReal(f.c, &(crate::fmi2::VARIABLES.len() as u32 + 7), 1, &mut x) }, ERROR);
        assert!(f.last().contains(&format!("unknown value reference {}", crate::fmi2::VARIABLES.len() + 7)));
        assert_eq!(fmi2CancelStep(f.c), ERROR);
        assert_eq!(fmi2Reset(f.c), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }

    #[test]
    fn debug_logging_categories() {
        let f = Fmu::new();
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) }, OK);
        fmi2EnterInitializationMode(f.c);
        assert!(f.log.lock().unwrap().iter().any(|m| m.1 == "logCalls" && m.2.contains("fmi2EnterInitializationMode")));
        let bad = [c"logBogus".as_ptr()];
        assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, bad.as_ptr()) }, ERROR);
        let (status, cat, msg) = f.log.lock().unwrap().last().cloned().unwrap();
        assert_eq!((status, cat.as_str()), (ERROR, "logStatusError"));
        assert!(msg.contains("logBogus"));
    }

    #[test]
    fn fmu_state_of_an_instantiated_instance_round_trips() {
        let f = Fmu::new();
        assert_eq!(unsafe { fmi2SetReal(f.c, &vr("alpha"), 1, &0.2) }, OK);
        let mut s: FmuState = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
        let mut n = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) }, OK);
        let mut buf = vec![0 as c_char; n];
        assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), n - 1) }, ERROR);
        assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), n) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
        assert!(s.is_null());

        let g = Fmu::new();
        let mut t: FmuState = ptr::null_mut();
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, buf.as_ptr(), n, &mut t) }, OK);
        assert_eq!(unsafe { fmi2SetFMUstate(g.c, t) }, OK);
        fmi2EnterInitializationMode(g.c);
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(g.c, &vr("alpha"), 1, &mut x) }, OK);
        assert_eq!(x, 0.2);
        buf[20] ^= 1;
        assert_eq!(unsafe { fmi2DeSerializeFMUstate(g.c, buf.as_ptr(), n, &mut t) }, ERROR);
        assert!(g.last().contains("rejected"), "{}", g.last());
        assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut t) }, OK);
        assert_eq!(unsafe { fmi2SetFMUstate(g.c, ptr::null_mut()) }, ERROR);
    }
}
