//! The resources directory (from fmuResourceLocation) and the scene configuration built from the
//! parameters: the blade file is resolved here, the rest is passed to the solver unchanged.

use std::path::{Path, PathBuf};

use crate::error::SolverError;
use crate::scene::{BladeSource, SceneConfig};

use super::variables::Params;

/// The directory of a `file:` URI (`file:///p`, `file:/p`, `file://localhost/p`, percent-encoded), or of
/// a plain absolute path. `None` for anything else.
pub fn resource_dir(location: &str) -> Option<PathBuf> {
    let path = if let Some(r) = location.strip_prefix("file://localhost/") {
        format!("/{r}")
    } else if let Some(r) = location.strip_prefix("file:///") {
        format!("/{r}")
    } else if let Some(r) = location.strip_prefix("file:/") {
        format!("/{r}")
    } else if location.starts_with('/') {
        location.to_string()
    } else {
        return None;
    };
    percent_decode(&path).map(PathBuf::from)
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The blade files shipped in the FMU's resources that a short name selects.
pub const BLADE_ALIASES: [(&str, &str); 1] = [("nrel5mw", "nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat")];

/// `blade_file` as a blade source: empty = the built-in paper blade; a name of [`BLADE_ALIASES`];
/// otherwise one path or several joined by ';', each absolute, or relative to the resources
/// directory, then to the current directory.
pub fn resolve_blade(file: &str, resources: Option<&Path>) -> Result<BladeSource, SolverError> {
    let file = file.trim();
    if file.is_empty() {
        return Ok(BladeSource::Paper);
    }
    let file = BLADE_ALIASES.iter().find(|(a, _)| *a == file).map_or(file, |(_, p)| p);
    let mut paths = Vec::new();
    for part in file.split(';').map(str::trim) {
        if part.is_empty() {
            return Err(SolverError::param("blade_file", format!("'{file}': an empty path between ';'")));
        }
        paths.push(resolve_one(part, resources)?);
    }
    Ok(if paths.len() == 1 { BladeSource::File(paths.remove(0)) } else { BladeSource::Files(paths) })
}

fn resolve_one(file: &str, resources: Option<&Path>) -> Result<PathBuf, SolverError> {
    let given = Path::new(file);
    let candidates: Vec<PathBuf> = if given.is_absolute() {
        vec![given.to_path_buf()]
    } else {
        resources.map(|r| r.join(given)).into_iter().chain(std::env::current_dir().ok().map(|d| d.join(given))).collect()
    };
    match candidates.iter().find(|p| p.is_file()) {
        Some(p) => Ok(p.clone()),
        None => {
            let looked: Vec<_> = candidates.iter().map(|p| p.display().to_string()).collect();
            Err(SolverError::param("blade_file", format!("'{file}' not found (looked for {})", looked.join(", "))))
        }
    }
}

/// The solver configuration of a parameter set (every range checked, the blade resolved).
pub fn scene_config(p: &Params, resources: Option<&Path>) -> Result<SceneConfig, SolverError> {
    let mut cfg = p.cfg.clone();
    cfg.blade = resolve_blade(&p.blade_file, resources)?;
    cfg.validate()?;
    Ok(cfg)
}

#[cfg(test)]
mod tests {
    use super::*;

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
        p.cfg.reduction = crate::scene::Reduction::FixedFixed;
        p.cfg.modes = "3,12,4".into();
        let e = scene_config(&p, None).unwrap_err().to_string();
        assert!(e.contains("'modes'"), "{e}");
        p.cfg.modes = String::new();
        p.cfg.load.t2 = 5.0;
        assert!(scene_config(&p, None).unwrap_err().to_string().contains("'t2'"));
    }
}
