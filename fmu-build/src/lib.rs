//! Everything `fmu-build` writes, generated from flexblade's single variable table
//! (`flexblade::fmi2::variables::VARIABLES`): `modelDescription.xml`, the documentation page, the variable
//! table of `docs/variables.md`, and the `.fmu` archive itself.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

use flexblade::fmi2::logging::CATEGORIES;
use flexblade::fmi2::variables::{Causality, Initial, UNITS, VARIABLES, VarType, Variability, Variable, format_real, guid};
use flexblade::fmi2::{DEFAULT_EXPERIMENT, MODEL_IDENTIFIER};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

/// The workspace root (fmu-build lives one level below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu-build is inside the workspace").to_path_buf()
}

/// The committed model description, checked against the generated one.
pub fn committed_model_description() -> PathBuf {
    workspace_root().join("modelDescription").join("modelDescription.xml")
}

/// The committed variable reference, whose table between [`VARIABLES_BEGIN`] and [`VARIABLES_END`] is
/// generated.
pub fn variables_doc() -> PathBuf {
    workspace_root().join("docs").join("variables.md")
}

/// The changelog, whose newest version is the model description's `version`.
pub fn changelog() -> PathBuf {
    workspace_root().join("CHANGELOG.md")
}

pub const MODEL_DESCRIPTION_TEXT: &str = "Flexible wind-turbine blade (Holm-Jorgensen & Nielsen CMS multibody method), \
    nonlinear Newmark integration with moving frames; the Section 5 scene is the default";

fn causality(v: &Variable) -> &'static str {
    match v.causality() {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: &Variable) -> &'static str {
    match v.variability() {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn type_name(v: &Variable) -> &'static str {
    match v.var_type() {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A bound as it is written for the variable's type.
fn bound(v: &Variable, x: f64) -> String {
    if v.var_type() == VarType::Integer { format!("{}", x as i64) } else { format_real(x) }
}

/// The 1-based ModelVariables indices of the outputs and of the initial unknowns.
pub fn model_structure() -> (Vec<usize>, Vec<usize>) {
    let outputs = VARIABLES.iter().enumerate().filter(|(_, v)| v.causality() == Causality::Output).map(|(i, _)| i + 1).collect();
    let initial = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| match v.causality() {
            Causality::Output => v.initial() == Some(Initial::Calculated),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .map(|(i, _)| i + 1)
        .collect();
    (outputs, initial)
}

fn start(name: &str, attrs: &[(&str, &str)]) -> BytesStart<'static> {
    let mut e = BytesStart::new(name.to_string());
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

type Xml = Writer<Cursor<Vec<u8>>>;

fn open(w: &mut Xml, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Start(start(name, attrs)))
}
fn close(w: &mut Xml, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name.to_string())))
}
fn empty(w: &mut Xml, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Empty(start(name, attrs)))
}

/// modelDescription.xml, generated from the table (element order as the FMI 2.0 schema fixes it).
pub fn model_description_xml() -> String {
    write_model_description().expect("writing XML into memory cannot fail")
}

fn write_model_description() -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let g = guid();
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", &g),
            ("description", MODEL_DESCRIPTION_TEXT),
            ("version", flexblade_version()),
            ("generationTool", "flexblade fmu-build"),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    )?;
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    )?;
    open(&mut w, "UnitDefinitions", &[])?;
    for u in UNITS {
        open(&mut w, "Unit", &[("name", u.name)])?;
        let exps: Vec<(String, String)> = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)]
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(k, e)| (k.to_string(), e.to_string()))
            .collect();
        let attrs: Vec<(&str, &str)> = exps.iter().map(|(k, e)| (k.as_str(), e.as_str())).collect();
        empty(&mut w, "BaseUnit", &attrs)?;
        close(&mut w, "Unit")?;
    }
    close(&mut w, "UnitDefinitions")?;
    open(&mut w, "LogCategories", &[])?;
    for (_, name, description) in CATEGORIES {
        empty(&mut w, "Category", &[("name", name), ("description", description)])?;
    }
    close(&mut w, "LogCategories")?;
    let (t0, t1, h) = DEFAULT_EXPERIMENT;
    empty(
        &mut w,
        "DefaultExperiment",
        &[("startTime", &format_real(t0)), ("stopTime", &format_real(t1)), ("stepSize", &format_real(h))],
    )?;
    open(&mut w, "ModelVariables", &[])?;
    for v in VARIABLES {
        let vr = v.vr.to_string();
        let mut attrs = vec![
            ("name", v.name),
            ("valueReference", vr.as_str()),
            ("description", v.description),
            ("causality", causality(v)),
            ("variability", variability(v)),
        ];
        match v.initial() {
            Some(Initial::Exact) => attrs.push(("initial", "exact")),
            Some(Initial::Calculated) => attrs.push(("initial", "calculated")),
            None => {}
        }
        open(&mut w, "ScalarVariable", &attrs)?;
        let start_text = v.start().map(|s| s.to_xml());
        let min = v.range.min.map(|x| bound(v, x));
        let max = v.range.max.map(|x| bound(v, x));
        let mut t: Vec<(&str, &str)> = Vec::new();
        if let Some(u) = v.unit {
            t.push(("unit", u));
        }
        if let Some(s) = &start_text {
            t.push(("start", s));
        }
        if matches!(v.var_type(), VarType::Real | VarType::Integer) {
            if let Some(m) = &min {
                t.push(("min", m));
            }
            if let Some(m) = &max {
                t.push(("max", m));
            }
        }
        empty(&mut w, type_name(v), &t)?;
        close(&mut w, "ScalarVariable")?;
    }
    close(&mut w, "ModelVariables")?;
    let (outputs, initial) = model_structure();
    open(&mut w, "ModelStructure", &[])?;
    for (section, list) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
        open(&mut w, section, &[])?;
        for i in list {
            empty(&mut w, "Unknown", &[("index", &i.to_string())])?;
        }
        close(&mut w, section)?;
    }
    close(&mut w, "ModelStructure")?;
    close(&mut w, "fmiModelDescription")?;
    let mut text = String::from_utf8(w.into_inner().into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    Ok(text)
}

fn flexblade_version() -> &'static str {
    flexblade::fmi2::VERSION
}

/// One row per variable: (name, causality, type, unit, default, range, meaning).
fn rows() -> Vec<[String; 7]> {
    VARIABLES
        .iter()
        .map(|v| {
            let default = match v.start() {
                Some(s) if v.var_type() == VarType::String => format!("\"{}\"", s.to_xml()),
                Some(s) => s.to_xml(),
                None => "(calculated)".into(),
            };
            let range = if v.var_type() == VarType::Integer && v.range.min.is_some() && v.range.max.is_some() {
                format!("{}..{}", bound(v, v.range.min.unwrap()), bound(v, v.range.max.unwrap()))
            } else {
                v.range.describe()
            };
            [
                v.name.to_string(),
                causality(v).to_string(),
                type_name(v).to_string(),
                v.unit.unwrap_or("").to_string(),
                default,
                range,
                v.description.to_string(),
            ]
        })
        .collect()
}

pub const VARIABLES_BEGIN: &str = "<!-- BEGIN VARIABLES (generated by `cargo run --release -p fmu-build -- --update`) -->";
pub const VARIABLES_END: &str = "<!-- END VARIABLES -->";

/// The variable table (markdown) of `docs/variables.md`, between [`VARIABLES_BEGIN`] and [`VARIABLES_END`].
pub fn variables_table() -> String {
    let mut s = String::from("| name | causality | type | unit | default | range | meaning |\n|---|---|---|---|---|---|---|\n");
    for r in rows() {
        let cells: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let c = c.replace('|', "\\|");
                if i == 0 && !c.is_empty() { format!("`{c}`") } else { c }
            })
            .collect();
        s.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    s
}

/// `text` (the content of `docs/variables.md`) with its variable table replaced by the generated one
/// (None if the markers are missing).
pub fn with_variables_table(text: &str) -> Option<String> {
    let b = text.find(VARIABLES_BEGIN)?;
    let e = text[b..].find(VARIABLES_END)? + b;
    Some(format!("{}{}\n{}{}", &text[..b], VARIABLES_BEGIN, variables_table(), &text[e..]))
}

/// The newest version the changelog names: the first heading `## [x.y.z]` (Keep a Changelog), or
/// `## [Unreleased] x.y.z` / `## [Unreleased]: x.y.z` for a version not yet released.
pub fn changelog_version(text: &str) -> Option<String> {
    let line = text.lines().find(|l| l.starts_with("## "))?;
    let is_version = |w: &str| {
        let parts: Vec<&str> = w.split('.').collect();
        parts.len() == 3 && parts.iter().all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_digit()))
    };
    line[3..]
        .split(|c: char| c.is_whitespace() || "[]():,".contains(c))
        .find(|w| is_version(w))
        .map(str::to_string)
}

/// documentation/index.html of the FMU.
pub fn documentation_html() -> String {
    let esc = |s: &str| quick_xml::escape::escape(s).into_owned();
    let mut rows_html = String::new();
    for r in rows() {
        rows_html.push_str("<tr>");
        for (i, c) in r.iter().enumerate() {
            if i == 0 {
                rows_html.push_str(&format!("<td><code>{}</code></td>", esc(c)));
            } else {
                rows_html.push_str(&format!("<td>{}</td>", esc(c)));
            }
        }
        rows_html.push_str("</tr>\n");
    }
    let (t0, t1, h) = DEFAULT_EXPERIMENT;
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>flexblade FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}} table{{border-collapse:collapse}} td,th{{border:1px solid #bbb;padding:2px 6px;vertical-align:top}}</style>
</head>
<body>
<h1>flexblade {version}</h1>
<p>{desc}.</p>
<p>FMI 2.0 co-simulation, model identifier <code>{id}</code>, GUID <code>{guid}</code>.
Default experiment: {t0} to {t1} s, communication step {h} s. Communication steps of any size h &gt; 0 are
split into ceil(h/dt &minus; 1e-9) equal internal steps of at most <code>dt</code>. A step that still fails
after the solver's retries returns fmi2Error, logged under <code>logStatusError</code>, and the instance keeps
its state from before the step (state <code>stepFailed</code>: Get*, FMU state functions, Terminate, Reset).
The FMU state can be got, set and serialized.</p>
<p><code>blade_file</code>: empty selects the built-in Section 5 blade (also shipped as
<code>resources/paper_blade.csv</code>); <code>nrel5mw</code> the NREL 5-MW blade from its BeamDyn files in
<code>resources/nrel5mw/</code> (with their Apache-2.0 NOTICE); otherwise a path, or several joined by
<code>;</code> (the OpenFAST ElastoDyn/BeamDyn files of one blade, detected by content), each looked up as
given, in the FMU's <code>resources/</code> directory, then in the current directory.
<code>hub_radius</code> places the blade root on a rigid hub of that radius.</p>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>default</th><th>range</th><th>meaning</th></tr>
{rows_html}</table>
</body>
</html>
"#,
        version = esc(flexblade_version()),
        desc = esc(MODEL_DESCRIPTION_TEXT),
        id = MODEL_IDENTIFIER,
        guid = esc(&guid()),
    )
}

/// Writes the `.fmu` archive: modelDescription.xml, binaries/linux64/<id>.so, documentation/index.html
/// and every file under `resources` (recursively) as resources/...
///
/// The archive is written beside `out` under a temporary name and renamed over it when complete, so
/// that a reader never sees a half-written archive: the README test repackages the FMU while the
/// other tests, on the other pytest worker, open it. A failed write leaves `out` as it was.
pub fn write_fmu(out: &Path, shared_library: &Path, resources: &Path) -> Result<(), String> {
    let err = |what: &str, e: &dyn std::fmt::Display| format!("{what}: {e}");
    let so = std::fs::read(shared_library).map_err(|e| err(&shared_library.display().to_string(), &e))?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| err(&dir.display().to_string(), &e))?;
    }
    let mut tmp = out.as_os_str().to_owned();
    tmp.push(format!(".{}.partial", std::process::id()));
    let tmp = PathBuf::from(tmp);
    let written = write_archive(&tmp, &so, resources)
        .and_then(|()| std::fs::rename(&tmp, out).map_err(|e| err(&out.display().to_string(), &e)));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

fn write_archive(out: &Path, so: &[u8], resources: &Path) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let err = |what: &str, e: &dyn std::fmt::Display| format!("{what}: {e}");
    let file = std::fs::File::create(out).map_err(|e| err(&out.display().to_string(), &e))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let mut add = |name: &str, data: &[u8], mode: u32| -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(mode)).map_err(|e| err(name, &e))?;
        zip.write_all(data).map_err(|e| err(name, &e))
    };
    add("modelDescription.xml", model_description_xml().as_bytes(), 0o644)?;
    add(&format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), so, 0o755)?;
    add("documentation/index.html", documentation_html().as_bytes(), 0o644)?;
    let mut files = Vec::new();
    collect_files(resources, &mut files).map_err(|e| err(&resources.display().to_string(), &e))?;
    files.sort();
    for f in files {
        let rel = f.strip_prefix(resources).expect("under resources");
        let name = format!(
            "resources/{}",
            rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect::<Vec<_>>().join("/")
        );
        let data = std::fs::read(&f).map_err(|e| err(&f.display().to_string(), &e))?;
        add(&name, &data, 0o644)?;
    }
    zip.finish().map_err(|e| err(&out.display().to_string(), &e))?;
    Ok(())
}

fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let p = entry?.path();
        if p.is_dir() {
            collect_files(&p, out)?;
        } else {
            out.push(p);
        }
    }
    Ok(())
}
