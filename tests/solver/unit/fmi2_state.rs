//! Unit tests of `src/fmi2/state.rs`.

use flexblade::fmi2::state::*;
use flexblade::fmi2::variables::by_name;

fn sample() -> Core {
    let mut c = Core::new();
    c.state = MachineState::InitializationMode;
    c.start_time = 1.5;
    c.stop_time = Some(30.0);
    c.inputs.f_ext = [1.0, -2.0, 3.0];
    c.inputs.rotor_speed_in = 1.6;
    c.params.cfg.alpha = 0.1;
    c.params.cfg.elements = 7;
    c.params.cfg.update_frames = false;
    c.params.blade_file = "blades/ü.csv".into();
    c
}

#[test]
fn round_trip_without_scene() {
    let c = sample();
    let b = serialize(&Saved::of(&c), "{g}");
    let d = deserialize(&b, "{g}").unwrap();
    assert!(d.scene_state.is_none());
    assert_eq!(d.core.params, c.params);
    assert_eq!(d.core.inputs, c.inputs);
    assert_eq!((d.core.start_time, d.core.stop_time, d.core.state), (1.5, Some(30.0), c.state));
}

#[test]
fn malformed_states_are_rejected() {
    let b = serialize(&Saved::of(&sample()), "{g}");
    assert!(deserialize(&b, "{other}").unwrap_err().contains("GUID"));
    assert!(deserialize(&b[..b.len() - 1], "{g}").is_err());
    assert!(deserialize(&[], "{g}").is_err());
    for i in 0..b.len() {
        let mut c = b.clone();
        c[i] ^= 0x40;
        assert!(deserialize(&c, "{g}").is_err(), "byte {i} flipped was accepted");
    }
    let mut extra = b[..b.len() - 8].to_vec();
    extra.push(0);
    let sum = fnv1a_64(&extra);
    extra.extend_from_slice(&sum.to_le_bytes());
    assert!(deserialize(&extra, "{g}").unwrap_err().contains("unexpected bytes"));
}

#[test]
fn out_of_range_parameter_in_a_valid_blob_is_rejected() {
    let mut c = sample();
    c.params.cfg.alpha = 0.9; // not reachable through Set*, but a blob could say so
    let b = serialize(&Saved::of(&c), "{g}");
    let e = deserialize(&b, "{g}").unwrap_err();
    assert!(e.contains("'alpha'"), "{e}");
    assert!(by_name("alpha").is_some());
}

#[test]
fn a_stepping_state_without_scene_is_rejected() {
    let mut c = sample();
    c.state = MachineState::StepComplete; // but no scene
    let b = serialize(&Saved::of(&c), "{g}");
    assert!(deserialize(&b, "{g}").unwrap_err().contains("needs a scene"));
}
