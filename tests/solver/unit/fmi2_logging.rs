//! Unit tests of `src/fmi2/logging.rs`.

use flexblade::fmi2::logging::*;

#[test]
fn categories_switch_by_name() {
    let mut l = Logger::silent("x");
    assert!(l.is_enabled(Category::Error) && !l.is_enabled(Category::Calls));
    l.set_debug_logging(true, &["logCalls"]).unwrap();
    assert!(l.is_enabled(Category::Calls) && !l.is_enabled(Category::Solver));
    assert!(l.set_debug_logging(true, &["logNope"]).unwrap_err().contains("logNope"));
    l.set_debug_logging(false, &[]).unwrap();
    assert!(CATEGORIES.iter().all(|c| !l.is_enabled(c.0)));
    for (i, (cat, name, _)) in CATEGORIES.iter().enumerate() {
        assert_eq!(cat.index(), i);
        assert_eq!(CATEGORY_CSTR[i].to_str().unwrap(), *name);
    }
}
