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
