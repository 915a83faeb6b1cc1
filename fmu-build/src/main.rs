//! fmu-build: builds the release cdylib (the crate `flexblade-fmu`, `fmu-build/cdylib`) and packages
//! `target/fmu/flexblade.fmu`.
//!
//! ```text
//! cargo run --release -p fmu-build              # build the .so, write target/fmu/flexblade.fmu
//! cargo run --release -p fmu-build -- --check   # fail if modelDescription/ or docs/variables.md is stale
//! cargo run --release -p fmu-build -- --update  # rewrite modelDescription/modelDescription.xml and the table in docs/variables.md
//! ```
//! `--skip-cargo` packages the existing `target/release/libflexblade_fmu.so` without running cargo.

use std::path::PathBuf;
use std::process::{Command, ExitCode};

use fmu_build::*;

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| workspace_root().join("target"))
}

/// What is stale: the committed model description and the table of docs/variables.md against the
/// variable table, and the changelog's newest version against the crate's.
fn stale() -> Vec<String> {
    let mut out = Vec::new();
    let md = committed_model_description();
    if std::fs::read_to_string(&md).ok().as_deref() != Some(model_description_xml().as_str()) {
        out.push(format!("{} differs from the generated model description", md.display()));
    }
    let doc = variables_doc();
    match std::fs::read_to_string(&doc) {
        Ok(text) => match with_variables_table(&text) {
            Some(t) if t == text => {}
            Some(_) => out.push(format!("{}: the variable table differs from the generated one", doc.display())),
            None => out.push(format!("{}: no variable table markers ({VARIABLES_BEGIN} ... {VARIABLES_END})", doc.display())),
        },
        Err(e) => out.push(format!("{}: {e}", doc.display())),
    }
    let log = changelog();
    match std::fs::read_to_string(&log).map(|t| changelog_version(&t)) {
        Ok(Some(v)) if v == flexblade::fmi2::VERSION => {}
        Ok(v) => out.push(format!(
            "{}: newest version {} but the FMU's is {} (the `version` in Cargo.toml)",
            log.display(),
            v.as_deref().unwrap_or("(none)"),
            flexblade::fmi2::VERSION
        )),
        Err(e) => out.push(format!("{}: {e}", log.display())),
    }
    out
}

fn update() -> Result<(), String> {
    let md = committed_model_description();
    std::fs::create_dir_all(md.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    std::fs::write(&md, model_description_xml()).map_err(|e| format!("{}: {e}", md.display()))?;
    println!("wrote {}", md.display());
    let doc = variables_doc();
    let text = std::fs::read_to_string(&doc).map_err(|e| format!("{}: {e}", doc.display()))?;
    let new = with_variables_table(&text)
        .ok_or_else(|| format!("{}: no variable table markers ({VARIABLES_BEGIN} ... {VARIABLES_END})", doc.display()))?;
    std::fs::write(&doc, new).map_err(|e| format!("{}: {e}", doc.display()))?;
    println!("updated the variable table in {}", doc.display());
    Ok(())
}

fn build(skip_cargo: bool) -> Result<PathBuf, String> {
    if !skip_cargo {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .args(["build", "--release", "-p", "flexblade-fmu"])
            .current_dir(workspace_root())
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        if !status.success() {
            return Err(format!("cargo build --release -p flexblade-fmu failed ({status})"));
        }
    }
    let so = target_dir().join("release").join("libflexblade_fmu.so");
    let out = target_dir().join("fmu").join(format!("{}.fmu", flexblade::fmi2::MODEL_IDENTIFIER));
    std::fs::create_dir_all(out.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    let packed = without_debug_info(&so, &target_dir().join("fmu").join("libflexblade.so"));
    write_fmu(&out, &packed, &workspace_root().join("resources"))?;
    Ok(out)
}

/// A copy of the library without its debug information, for the archive; the library itself when
/// `strip` is missing or fails (with a warning).
///
/// The release profile keeps line tables for profiling (`debug = 1`), which made the library 18 MB
/// against 4.5 MB, and every `fmpy.simulate_fmu` call extracts the archive first: 72 ms of its
/// 131-147 ms for the 30 s Section 5 scene went to unpacking them.
fn without_debug_info(so: &std::path::Path, copy: &std::path::Path) -> PathBuf {
    let done = std::fs::copy(so, copy).map_err(|e| e.to_string()).and_then(|_| {
        let status = Command::new("strip").arg("--strip-debug").arg(copy).status().map_err(|e| format!("cannot run strip: {e}"))?;
        if status.success() { Ok(()) } else { Err(format!("strip --strip-debug failed ({status})")) }
    });
    match done {
        Ok(()) => copy.to_path_buf(),
        Err(e) => {
            eprintln!("fmu-build: warning: {e}; the FMU carries the library's debug information");
            so.to_path_buf()
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |f: &str| args.iter().any(|a| a == f);
    if let Some(bad) = args.iter().find(|a| !["--check", "--update", "--skip-cargo"].contains(&a.as_str())) {
        eprintln!("fmu-build: unknown argument {bad} (use --check, --update or --skip-cargo)");
        return ExitCode::from(2);
    }
    if has("--update") {
        return match update() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("fmu-build: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let stale = stale();
    for s in &stale {
        eprintln!("fmu-build: warning: {s}; run `cargo run --release -p fmu-build -- --update`");
    }
    if has("--check") {
        return if stale.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE };
    }
    match build(has("--skip-cargo")) {
        Ok(out) => {
            println!("{}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
