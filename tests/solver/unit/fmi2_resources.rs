//! Unit tests of `src/fmi2/resources.rs`.

use flexblade::fmi2::resources::*;
use std::path::{Path, PathBuf};
use flexblade::scene::BladeSource;
use flexblade::fmi2::variables::Params;

#[test]
fn resource_uris() {
    for uri in ["file:///tmp/a%20b/resources", "file:/tmp/a%20b/resources", "file://localhost/tmp/a%20b/resources"] {
        assert_eq!(resource_dir(uri), Some(PathBuf::from("/tmp/a b/resources")), "{uri}");
    }
    assert_eq!(resource_dir("/x/y"), Some(PathBuf::from("/x/y")));
    assert_eq!(resource_dir("http://x/y"), None);
    assert_eq!(resource_dir("file:///bad%2"), None);
    assert_eq!(resource_dir(""), None);
}

#[test]
fn blade_resolution() {
    assert_eq!(resolve_blade("", None).unwrap(), BladeSource::Paper);
    let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    assert_eq!(resolve_blade("paper_blade.csv", Some(&res)).unwrap(), BladeSource::File(res.join("paper_blade.csv")));
    let e = resolve_blade("nope.csv", Some(&res)).unwrap_err().to_string();
    assert!(e.contains("blade_file") && e.contains("nope.csv") && e.contains("not found"), "{e}");
    assert!(resolve_blade("/no/such/blade.csv", None).is_err());
    let nrel = res.join("nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat");
    assert_eq!(resolve_blade("nrel5mw", Some(&res)).unwrap(), BladeSource::File(nrel.clone()));
    let ed = res.join("nrel5mw/NRELOffshrBsline5MW_Blade.dat");
    assert_eq!(
        resolve_blade("nrel5mw/NRELOffshrBsline5MW_Blade.dat ; nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat", Some(&res)).unwrap(),
        BladeSource::Files(vec![ed, nrel])
    );
    let e = resolve_blade("paper_blade.csv;", Some(&res)).unwrap_err().to_string();
    assert!(e.contains("empty path"), "{e}");
}

#[test]
fn bad_mode_requests_name_their_parameter() {
    let mut p = Params::default();
    p.cfg.reduction = flexblade::scene::Reduction::FixedFixed;
    p.cfg.modes = "3,12,4".into();
    let e = scene_config(&p, None).unwrap_err().to_string();
    assert!(e.contains("'modes'"), "{e}");
    p.cfg.modes = String::new();
    p.cfg.load.t2 = 5.0;
    assert!(scene_config(&p, None).unwrap_err().to_string().contains("'t2'"));
}
