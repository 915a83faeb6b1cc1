//! Unit tests of `src/fmi2/abi.rs`.

use flexblade::fmi2::abi::*;
use std::ffi::{CStr, c_char};
use std::ptr;
use flexblade::fmi2::types::*;
use flexblade::fmi2::variables::{by_name, guid};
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
    assert_eq!(unsafe { fmi2GetReal(f.c, &(flexblade::fmi2::VARIABLES.len() as u32 + 7), 1, &mut x) }, ERROR);
    assert!(f.last().contains(&format!("unknown value reference {}", flexblade::fmi2::VARIABLES.len() + 7)));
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
