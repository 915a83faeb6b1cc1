//! Unit tests of `src/fmi2/logging.rs`.

use flexblade::fmi2::logging::*;

#[test]
fn categories_switch_by_name() {
    let mut l = Logger::silent("x");
    assert!(l.switched_on(Category::Error) && !l.switched_on(Category::Calls));
    l.set_debug_logging(true, &["logCalls"]).unwrap();
    assert!(l.switched_on(Category::Calls) && !l.switched_on(Category::Solver));
    assert!(l.set_debug_logging(true, &["logNope"]).unwrap_err().contains("logNope"));
    l.set_debug_logging(false, &[]).unwrap();
    assert!(CATEGORIES.iter().all(|c| !l.switched_on(c.0)));
    for (i, (cat, name, _)) in CATEGORIES.iter().enumerate() {
        assert_eq!(cat.index(), i);
        assert_eq!(CATEGORY_CSTR[i].to_str().unwrap(), *name);
    }
}
