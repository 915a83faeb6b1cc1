//! The committed model description and the table in docs/variables.md must equal what the variable table
//! generates, the generated XML must say what the table says (read back with quick-xml, independently of
//! the writer), and its `version` must be the changelog's newest.

use fmu_build::*;
use flexblade::fmi2::variables::{Causality, VARIABLES};
use quick_xml::Reader;
use quick_xml::events::Event;

#[test]
fn committed_model_description_is_up_to_date() {
    let committed = std::fs::read_to_string(committed_model_description()).expect("modelDescription/modelDescription.xml exists");
    assert!(
        committed == model_description_xml(),
        "modelDescription/modelDescription.xml is stale: run `cargo run --release -p fmu-build -- --update`"
    );
}

#[test]
fn variables_doc_table_is_up_to_date() {
    let doc = std::fs::read_to_string(variables_doc()).expect("docs/variables.md exists");
    let regenerated = with_variables_table(&doc).expect("docs/variables.md has the variable-table markers");
    assert!(regenerated == doc, "docs/variables.md's variable table is stale: run `cargo run --release -p fmu-build -- --update`");
}

#[test]
fn readme_holds_no_variable_table() {
    // The table moved to docs/variables.md (issue 21); a second copy in the README would drift.
    let readme = std::fs::read_to_string(workspace_root().join("README.md")).expect("README.md exists");
    assert!(!readme.contains(VARIABLES_BEGIN), "README.md still holds a generated variable table");
}

#[test]
fn model_description_version_is_the_changelogs_newest() {
    let log = std::fs::read_to_string(changelog()).expect("CHANGELOG.md exists");
    let newest = changelog_version(&log).expect("CHANGELOG.md names a version in its first `## ` heading");
    assert_eq!(newest, flexblade::fmi2::VERSION, "CHANGELOG.md's newest version against Cargo.toml's `version`");
    assert!(model_description_xml().contains(&format!(" version=\"{newest}\" ")), "the model description's version");
}

#[test]
fn changelog_version_reads_the_first_heading() {
    assert_eq!(changelog_version("# Changelog\n\n## [0.2.0] - Unreleased\n\n## [0.1.0] - 2026-12-20\n").as_deref(), Some("0.2.0"));
    assert_eq!(changelog_version("## [1.10.3] - 2027-01-02\n").as_deref(), Some("1.10.3"));
    assert_eq!(changelog_version("## [Unreleased]\n## [0.1.0]\n"), None);
    assert_eq!(changelog_version("no heading"), None);
}

/// (name, valueReference, causality, start, unit) of every ScalarVariable, in order.
fn parse(xml: &str) -> (String, Vec<(String, u32, String, Option<String>, Option<String>)>) {
    let mut r = Reader::from_str(xml);
    let mut guid = String::new();
    let mut vars = Vec::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |k: &str| {
                    e.attributes().flatten().find(|a| a.key.as_ref() == k.as_bytes()).map(|a| a.unescape_value().unwrap().into_owned())
                };
                match e.name().as_ref() {
                    b"fmiModelDescription" => guid = attr("guid").unwrap(),
                    b"ScalarVariable" => vars.push((
                        attr("name").unwrap(),
                        attr("valueReference").unwrap().parse().unwrap(),
                        attr("causality").unwrap(),
                        None,
                        None,
                    )),
                    b"Real" | b"Integer" | b"Boolean" | b"String" => {
                        let last = vars.last_mut().unwrap();
                        last.3 = attr("start");
                        last.4 = attr("unit");
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    (guid, vars)
}

#[test]
fn generated_xml_agrees_with_the_table() {
    let (guid, vars) = parse(&model_description_xml());
    assert_eq!(guid, flexblade::fmi2::guid());
    assert_eq!(vars.len(), VARIABLES.len());
    for (v, (name, vr, causality, start, unit)) in VARIABLES.iter().zip(&vars) {
        assert_eq!((v.name, v.vr), (name.as_str(), *vr));
        assert_eq!(start.clone(), v.start().map(|s| s.to_xml()), "{name}");
        assert_eq!(unit.as_deref(), v.unit, "{name}");
        let expected = match v.causality() {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        assert_eq!(causality, expected);
    }
    // Start values of Real parameters read back as the binary's defaults, bit for bit.
    for (v, (_, _, _, start, _)) in VARIABLES.iter().zip(&vars) {
        if let Some(flexblade::fmi2::variables::Value::Real(x)) = v.start() {
            assert_eq!(start.as_ref().unwrap().parse::<f64>().unwrap().to_bits(), x.to_bits(), "{}", v.name);
        }
    }
}

#[test]
fn model_structure_indices() {
    let (outputs, initial) = model_structure();
    for i in &outputs {
        assert_eq!(VARIABLES[i - 1].causality(), Causality::Output);
    }
    assert_eq!(outputs.len(), VARIABLES.iter().filter(|v| v.causality() == Causality::Output).count());
    let n_dof = VARIABLES.iter().position(|v| v.name == "n_dof").unwrap() + 1;
    assert!(initial.contains(&n_dof));
    assert!(initial.windows(2).all(|w| w[0] < w[1]), "InitialUnknowns in variable order");
}

#[test]
fn a_failed_write_leaves_the_archive_as_it_was() {
    // write_fmu renames a complete archive over the old one, so a failed write (here: the resources
    // directory is missing) leaves the old archive byte for byte, and no partial file beside it.
    let dir = std::env::temp_dir().join(format!("fmu-build-test-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    std::fs::write(dir.join("resources").join("blade.csv"), "r,m\n0,1\n").unwrap();
    std::fs::write(dir.join("lib.so"), b"not really a library").unwrap();
    let out = dir.join("out").join("flexblade.fmu");
    write_fmu(&out, &dir.join("lib.so"), &dir.join("resources")).expect("first write");
    let before = std::fs::read(&out).unwrap();
    let names: Vec<String> =
        zip::ZipArchive::new(std::io::Cursor::new(&before)).unwrap().file_names().map(str::to_owned).collect();
    assert!(names.iter().any(|n| n == "resources/blade.csv"), "{names:?}");
    let failed = write_fmu(&out, &dir.join("lib.so"), &dir.join("no-such-resources"));
    assert!(failed.as_ref().is_err_and(|e| e.contains("no-such-resources")), "{failed:?}");
    assert!(std::fs::read(&out).unwrap() == before, "the failed write changed the archive");
    let left: Vec<_> = std::fs::read_dir(dir.join("out")).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, vec![std::ffi::OsString::from("flexblade.fmu")], "files left beside the archive");
    std::fs::remove_dir_all(&dir).unwrap();
}
