//! The C types of FMI 2.0 (fmi2TypesPlatform.h, fmi2FunctionTypes.h).

use std::ffi::{c_char, c_int, c_void};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type Real = f64;
pub type Integer = c_int;
/// fmi2Boolean is a C int.
pub type Boolean = c_int;
pub type FmiString = *const c_char;
pub type Byte = c_char;
pub type StatusCode = c_int;

pub const FMI2_TRUE: Boolean = 1;
pub const FMI2_FALSE: Boolean = 0;

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// fmi2Type.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
pub const FMI2_CO_SIMULATION: c_int = 1;

/// fmi2StatusKind.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
pub const FMI2_PENDING_STATUS: c_int = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
pub const FMI2_TERMINATED: c_int = 3;

/// fmi2CallbackLogger: printf-style, variadic.
pub type LoggerFn = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: FmiString,
    status: StatusCode,
    category: FmiString,
    message: FmiString,
    ...
);

/// fmi2CallbackFunctions (the memory functions are not used: Rust's allocator serves the instance).
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, StatusCode)>,
    pub component_environment: *mut c_void,
}
