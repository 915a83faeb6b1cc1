//! The exported FMI 2.0 co-simulation functions. Each one checks its pointers, runs its body through
//! [`guard`] (instance pointer, allowed states, panics, logging of the reason of an error) and hands the
//! work to [`Instance`]. Nothing here is global: an instance is the only state.

#![allow(non_snake_case)]

use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

use crate::error::panic_message;

use super::instance::{Instance, check_instantiate};
use super::logging::{Category, Logger};
use super::state::{MachineState, Saved, mask};
use super::types::*;

/// fmi2OK and fmi2Error as the C functions return them.
pub const OK: StatusCode = Status::Ok as StatusCode;
pub const ERROR: StatusCode = Status::Error as StatusCode;

/// What an fmi2FMUstate points to.
struct SavedState {
    magic: u64,
    saved: Saved,
}

const STATE_MAGIC: u64 = 0x666c_7862_7374_6174; // "flxbstat"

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
            *slot = Box::into_raw(Box::new(SavedState { magic: STATE_MAGIC, saved: Saved::of(&inst.core) })) as FmuState;
        } else {
            unsafe { saved(*slot) }?.saved = Saved::of(&inst.core);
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
        inst.set_state(&s.saved)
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
        *out = inst.serialize(&s.saved).len();
        Ok(())
    })
}

/// # Safety
/// `state` is an FMUstate of this FMU; `buffer` holds `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: Component, state: FmuState, buffer: *mut Byte, size: usize) -> StatusCode {
    guard(c, "fmi2SerializeFMUstate", mask::ANY, |inst| {
        let s = unsafe { saved(state) }?;
        let bytes = inst.serialize(&s.saved);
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
            *slot = Box::into_raw(Box::new(SavedState { magic: STATE_MAGIC, saved: Saved::whole(core) })) as FmuState;
        } else {
            unsafe { saved(*slot) }?.saved = Saved::whole(core);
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
