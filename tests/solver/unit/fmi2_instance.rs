//! Unit tests of `src/fmi2/instance.rs`.

use flexblade::fmi2::instance::*;
use flexblade::scene::Scene;
use flexblade::fmi2::logging::Logger;
use flexblade::fmi2::state::MachineState;
use flexblade::fmi2::types::FMI2_CO_SIMULATION;
use flexblade::fmi2::variables::guid;
use flexblade::fmi2::variables::by_name;
use flexblade::scene::{Inputs, SceneConfig};

fn instance() -> Instance {
    Instance::new(Logger::silent("t"), guid(), Some("file:///nonexistent/resources"))
}
fn vr(name: &str) -> u32 {
    by_name(name).unwrap().vr
}

#[test]
fn instantiate_checks() {
    assert!(check_instantiate(&guid(), FMI2_CO_SIMULATION).is_ok());
    assert!(check_instantiate("{nope}", FMI2_CO_SIMULATION).unwrap_err().contains("GUID mismatch"));
    assert!(check_instantiate(&guid(), 0).unwrap_err().contains("co-simulation"));
}

#[test]
fn set_get_parameters_and_inputs_without_a_scene() {
    let mut i = instance();
    i.set_real(&[vr("alpha"), vr("F_ext.x2")], &[0.2, 5.0]).unwrap();
    i.set_integer(&[vr("elements")], &[4]).unwrap();
    i.set_boolean(&[vr("update_frames")], &[0]).unwrap();
    i.set_string(&[vr("modes")], &["3,12"]).unwrap();
    i.enter_initialization_mode().unwrap();
    let mut r = [0.0; 2];
    i.get_real(&[vr("alpha"), vr("F_ext.x2")], &mut r).unwrap();
    assert_eq!(r, [0.2, 5.0]);
    let mut n = [0];
    i.get_integer(&[vr("elements")], &mut n).unwrap();
    assert_eq!(n, [4]);
    i.get_boolean(&[vr("update_frames")], &mut n).unwrap();
    assert_eq!(n, [0]);
    let mut p = [std::ptr::null(); 1];
    i.get_string(&[vr("modes")], &mut p).unwrap();
    assert_eq!(unsafe { std::ffi::CStr::from_ptr(p[0]) }.to_str().unwrap(), "3,12");
    assert_eq!(i.core.params.cfg.elements, 4);
    assert!(!i.core.params.cfg.update_frames);
}

#[test]
fn bad_values_are_refused_and_nothing_is_applied() {
    let mut i = instance();
    let e = i.set_real(&[vr("alpha"), vr("dt")], &[0.3, -1.0]).unwrap_err();
    assert!(e.contains("'dt'"), "{e}");
    assert_eq!(i.core.params.cfg.alpha, 0.08, "the valid alpha of a refused call was applied");
    assert!(i.set_real(&[vr("F_ext.x1")], &[f64::NAN]).unwrap_err().contains("'F_ext.x1'"));
    assert!(i.set_real(&[vr("root_torque")], &[f64::INFINITY]).is_err());
    assert!(i.set_integer(&[vr("root_joint")], &[4]).unwrap_err().contains("'root_joint'"));
    assert!(i.set_integer(&[vr("substructures")], &[0]).is_err());
    assert!(i.set_real(&[9999], &[1.0]).unwrap_err().contains("unknown value reference 9999"));
    assert!(i.set_real(&[vr("elements")], &[1.0]).unwrap_err().contains("not a Real"));
    assert!(i.set_real(&[vr("tip.x1")], &[1.0]).unwrap_err().contains("output"));
    assert!(i.set_integer(&[vr("n_dof")], &[1]).unwrap_err().contains("calculated"));
    i.core.state = MachineState::StepComplete;
    assert!(i.set_real(&[vr("alpha")], &[0.1]).unwrap_err().contains("after initialization"));
    i.set_real(&[vr("F_ext.x1")], &[1.0]).unwrap();
}

#[test]
fn outputs_without_scene_after_failed_init_are_an_error() {
    let mut i = instance();
    i.core.state = MachineState::Error;
    let mut r = [0.0];
    assert!(i.get_real(&[vr("tip.x1")], &mut r).unwrap_err().contains("not built"));
    i.get_real(&[vr("alpha")], &mut r).unwrap();
    assert_eq!(r[0], 0.08);
}

#[test]
fn an_invalid_mode_request_is_refused_at_exit_initialization() {
    let mut i = instance();
    i.set_integer(&[vr("reduction")], &[2]).unwrap();
    i.set_string(&[vr("modes")], &["3,12,4"]).unwrap();
    i.enter_initialization_mode().unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(e.contains("'modes'"), "{e}");
    assert_eq!(i.core.state, MachineState::InitializationMode);
}

/// The energies, read alone, in one call with the loads or after steps whose loads were read
/// without them, are those of the current state, as `Scene::outputs` gives them for a scene
/// stepped alongside: the diagnostics are computed when first read and forgotten at every step
/// (a value one step old differs from the current one by ~1e-3 of itself here).
#[test]
fn diagnostics_are_computed_when_read_and_forgotten_at_each_step() {
    let started = || {
        let mut i = instance();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    };
    let (mut alone, mut together, mut seldom) = (started(), started(), started());
    let mut scene = Scene::new(&SceneConfig::default()).unwrap();
    let names = ["energy.kinetic", "energy.strain", "rotor.angular_momentum", "blade.inertia_x1", "tip.x1"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let h = 0.02;
    for k in 0..40 {
        let t = k as f64 * h;
        for i in [&mut alone, &mut together, &mut seldom] {
            i.do_step(t, h).unwrap();
        }
        scene.advance(h, &Inputs::default()).unwrap();
        let o = scene.outputs();
        let want = [o.kinetic_energy, o.strain_energy, o.angular_momentum, o.inertia_x1, o.tip[0]];
        let mut tip = [0.0];
        alone.get_real(&vrs[4..], &mut tip).unwrap();
        let mut got = [0.0; 5];
        alone.get_real(&vrs[..4], &mut got[..4]).unwrap();
        got[4] = tip[0];
        assert_eq!(got, want, "read alone, step {k}");
        together.get_real(&vrs, &mut got).unwrap();
        assert_eq!(got, want, "read together, step {k}");
        seldom.get_real(&vrs[4..], &mut tip).unwrap();
        if k % 13 == 12 {
            seldom.get_real(&vrs[..4], &mut got[..4]).unwrap();
            assert_eq!(got[..4], want[..4], "read after steps without them, step {k}");
        }
    }
}

#[test]
fn serialize_round_trip_without_scene() {
    let mut i = instance();
    i.set_real(&[vr("P1")], &[1.0e5]).unwrap();
    let b = i.serialize(&flexblade::fmi2::state::Saved::of(&i.core));
    let j = instance();
    let c = j.deserialize(&b).unwrap();
    assert_eq!(c.params.cfg.load.p1, 1.0e5);
    assert!(j.deserialize(&b[1..]).is_err());
}
