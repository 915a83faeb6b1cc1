//! Per-DoStep cost of the FMI layer, in process (the same code as the .so, linked as an rlib).
//!
//! `cargo run --release -p fmu-build --example abi_overhead [steps]`
//!
//! 1. Glue alone: the guard and checks of fmi2DoStep (a call refused for its communication point, before
//!    the solver), fmi2SetReal of the 5 inputs and fmi2GetReal of every Real output with the outputs cached
//!    (no solver work), averaged over many calls.
//! 2. Difference: a small scene (1 substructure, 2 elements) stepped through fmi2DoStep + fmi2GetReal
//!    against the same scene through Scene::advance + Scene::outputs, interleaved in rounds, median per step.

use std::ffi::CString;
use std::hint::black_box;
use std::ptr;
use std::time::Instant;

use flexblade::fmi2::abi::*;
use flexblade::fmi2::types::FMI2_CO_SIMULATION;
use flexblade::fmi2::variables::{Binding, VARIABLES, by_name};
use flexblade::scene::{Inputs, Scene, SceneConfig};

fn instance(params: &[(&str, i32)]) -> *mut std::ffi::c_void {
    let guid = CString::new(flexblade::fmi2::guid()).unwrap();
    let c = unsafe { fmi2Instantiate(c"bench".as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), ptr::null(), ptr::null(), 0, 0) };
    assert!(!c.is_null());
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
    for (name, v) in params {
        assert_eq!(unsafe { fmi2SetInteger(c, &by_name(name).unwrap().vr, 1, v) }, 0);
    }
    assert_eq!(fmi2EnterInitializationMode(c), 0);
    assert_eq!(fmi2ExitInitializationMode(c), 0);
    c
}

fn main() {
    let steps: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(2000);
    let outputs: Vec<u32> = VARIABLES.iter().filter(|v| matches!(v.binding, Binding::Output(_) | Binding::Diagnostic(_))).map(|v| v.vr).collect();
    let inputs: Vec<u32> = VARIABLES.iter().filter(|v| matches!(v.binding, Binding::Input { .. })).map(|v| v.vr).collect();
    let mut values = vec![0.0; outputs.len()];
    let zeros = vec![0.0; inputs.len()];

    // 1. glue alone
    let c = instance(&[]);
    assert_eq!(unsafe { fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) }, 0);
    let n = 200_000;
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(fmi2DoStep(c, black_box(1.0), 0.02, 0)); // refused: wrong communication point
    }
    let refused = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(unsafe { fmi2SetReal(c, inputs.as_ptr(), inputs.len(), zeros.as_ptr()) });
    }
    let set = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(unsafe { fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) });
    }
    let get = t0.elapsed().as_secs_f64() / n as f64;
    unsafe { fmi2FreeInstance(c) };
    println!("glue: DoStep guard+checks {:.3} us, SetReal({} inputs) {:.3} us, GetReal({} outputs, cached) {:.3} us, total {:.3} us per step",
        refused * 1e6, inputs.len(), set * 1e6, outputs.len(), get * 1e6, (refused + set + get) * 1e6);

    // 2. difference against the solver called directly
    let small = [("substructures", 1), ("elements", 2)];
    let mut cfg = SceneConfig::default();
    cfg.substructures = 1;
    cfg.elements = 2;
    let (mut through_fmi, mut direct) = (Vec::new(), Vec::new());
    for _round in 0..7 {
        let c = instance(&small);
        let t0 = Instant::now();
        let mut t = 0.0;
        for _ in 0..steps {
            assert_eq!(fmi2DoStep(c, t, 0.02, 0), 0);
            t += 0.02;
            unsafe { fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
        }
        through_fmi.push(t0.elapsed().as_secs_f64() / steps as f64);
        unsafe { fmi2FreeInstance(c) };

        let mut s = Scene::new(&cfg).unwrap();
        let t0 = Instant::now();
        for _ in 0..steps {
            s.advance(0.02, &Inputs::default()).unwrap();
            black_box(s.take_messages());
            black_box(s.outputs());
        }
        direct.push(t0.elapsed().as_secs_f64() / steps as f64);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (f, d) = (median(&mut through_fmi), median(&mut direct));
    println!("small scene: {:.2} us per step through fmi2DoStep+fmi2GetReal, {:.2} us direct, difference {:.2} us (median of 7 rounds of {steps} steps; noise of the solver time included)",
        f * 1e6, d * 1e6, (f - d) * 1e6);
}
