//! Unit tests of `src/fmi2/variables.rs`.

use flexblade::fmi2::variables::*;

#[test]
fn value_references_are_positions_and_names_unique() {
    for (i, v) in VARIABLES.iter().enumerate() {
        assert_eq!(v.vr as usize, i, "{} has vr {} at position {i}", v.name, v.vr);
        assert!(VARIABLES[..i].iter().all(|w| w.name != v.name), "{} appears twice", v.name);
        assert!(by_vr(v.vr).is_some() && by_name(v.name).is_some());
    }
    assert!(by_vr(VARIABLES.len() as u32).is_none());
}

#[test]
fn units_are_declared_and_only_on_reals() {
    for v in VARIABLES {
        if let Some(u) = v.unit {
            assert_eq!(v.var_type(), VarType::Real, "{}", v.name);
            assert!(UNITS.iter().any(|d| d.name == u), "{}: unit {u} not declared", v.name);
        }
    }
}

#[test]
fn start_values_are_in_range_and_round_trip() {
    let mut p = Params::default();
    for v in VARIABLES.iter().filter(|v| v.is_parameter()) {
        match v.param_value(&Params::default()).unwrap() {
            Value::Real(x) => {
                v.check_range(x).unwrap();
                assert_eq!(format_real(x).parse::<f64>().unwrap(), x);
                if let Binding::Real { set, .. } = v.binding {
                    set(&mut p, x);
                }
            }
            Value::Integer(x) => v.check_range(x as f64).unwrap(),
            _ => {}
        }
    }
    assert_eq!(p, Params::default());
}

#[test]
fn each_parameter_setter_changes_only_its_own_value() {
    for v in VARIABLES.iter().filter(|v| v.is_parameter()) {
        let mut p = Params::default();
        match v.binding {
            Binding::Real { get, set } => {
                set(&mut p, 0.123);
                assert_eq!(get(&p), 0.123);
            }
            Binding::Integer { get, set } => {
                // Another value inside the variable's range (2 or 3 where it has none).
                let lo = v.range.min.map_or(2, |m| m as i64);
                let x = (lo..lo + 3).find(|&c| c != get(&p) && v.check_range(c as f64).is_ok()).expect("another value in range");
                set(&mut p, x);
                assert_eq!(get(&p), x);
            }
            Binding::Boolean { get, set } => {
                let x = !get(&p);
                set(&mut p, x);
                assert_eq!(get(&p), x);
            }
            Binding::String { get, set } => {
                set(&mut p, "x.csv");
                assert_eq!(get(&p), "x.csv");
            }
            _ => unreachable!(),
        }
        let changed: Vec<_> = VARIABLES
            .iter()
            .filter(|w| w.is_parameter() && w.param_value(&p) != w.param_value(&Params::default()))
            .map(|w| w.name)
            .collect();
        assert_eq!(changed, vec![v.name]);
    }
}

#[test]
fn ranges() {
    let r = Range::half_open(0.0, 1.0);
    assert!(r.contains(0.0) && r.contains(0.999) && !r.contains(1.0) && !r.contains(-1e-300));
    assert!(!Range::above(0.0).contains(0.0) && Range::above(0.0).contains(1e-300));
    assert!(!Range::ANY.contains(f64::NAN));
    assert_eq!(r.describe(), "[0, 1)");
    let dt = by_name("dt").unwrap();
    let e = dt.check_range(0.0).unwrap_err();
    assert!(e.contains("'dt'") && e.contains("> 0"), "{e}");
    assert!(by_name("alpha").unwrap().check_range(f64::INFINITY).is_err());
}

#[test]
fn guid_is_stable_and_depends_on_the_table() {
    let g = guid();
    assert_eq!(g, guid());
    assert_eq!(g.len(), 38);
    assert!(interface_text().contains("alpha|6|Real|Parameter|Fixed|Some(Exact)|0.08|"));
}
