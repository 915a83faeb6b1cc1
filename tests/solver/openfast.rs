//! The NREL 5-MW blade read from its OpenFAST decks (resources/nrel5mw, copies of OpenFAST/r-test).
//!
//! References (quoted in /work/shared/blades/nrel5mw/README.md and resources/nrel5mw/NOTICE): BeamDyn's
//! summary file `bd_primary.inp.sum` of the 5-MW blade gives "Blade mass (kg) 16844.752", the centre of
//! mass at z = 2.05073E+01 m and the mass moment of inertia 1.11816E+07 kg m² about the root (∫ m z² dz:
//! the blade is straight along z). ElastoDyn's blade file sets AdjBlMs = 1.04536, which ElastoDyn
//! applies to BMassDen.

use std::path::{Path, PathBuf};

use flexblade::beam::openfast::{self, E_REF, G_REF};
use flexblade::beam::BladeTable;
use flexblade::scene::{BladeSource, RootJoint, Scene, SceneConfig};

const BD_MASS: f64 = 16844.752;
const BD_CM: f64 = 20.5073;
const BD_INERTIA: f64 = 1.11816e7;
const ADJ_BL_MS: f64 = 1.04536;

fn res(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/nrel5mw").join(name)
}
fn primary() -> PathBuf {
    res("NRELOffshrBsline5MW_BeamDyn.dat")
}
fn elastodyn() -> PathBuf {
    res("NRELOffshrBsline5MW_Blade.dat")
}
fn text(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}
fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// (mass, centre of mass, ∫ m z²) of a table by the trapezoid rule over its stations.
fn table_integrals(t: &BladeTable) -> (f64, f64, f64) {
    let [m, m1, m2] = t.trapezoid_moments();
    (m, m1 / m, m2)
}

/// The same integrals of the FE model (Σ over the substructures of ∫ μ, ∫ μ s3, ∫ μ s3² of each body,
/// moved to the blade root).
fn fe_integrals(blade: BladeSource, nb: usize, ne: usize) -> (f64, f64, f64) {
    let cfg = SceneConfig { blade, substructures: nb, elements: ne, root_joint: RootJoint::Clamped, scene_load: false, load_radius: 0.0, ..SceneConfig::full_fe() };
    let scene = Scene::new(&cfg).unwrap();
    let (mut m, mut m1, mut m2) = (0.0, 0.0, 0.0);
    for b in &scene.system().model.bodies {
        let r0 = b.root_radius;
        m += b.mass_total;
        m1 += b.first_moment + r0 * b.mass_total;
        m2 += b.second_moment + 2.0 * r0 * b.first_moment + r0 * r0 * b.mass_total;
    }
    (m, m1 / m, m2)
}

#[test]
fn beamdyn_blade_matches_beamdyn_summary() {
    let t = BladeTable::from_file(&primary()).unwrap();
    assert_eq!(t.stations.len(), 49);
    assert!((t.length() - 61.5).abs() < 1e-12, "length {}", t.length());
    let (m, cm, j) = table_integrals(&t);
    eprintln!("table: mass {m:.4} kg, centre of mass {cm:.5} m, ∫ m z² {j:.6e} kg m²");
    assert!(rel(m, BD_MASS).abs() < 1e-4, "mass {m}");
    assert!(rel(cm, BD_CM).abs() < 1e-4, "centre of mass {cm}");
    assert!(rel(j, BD_INERTIA).abs() < 1e-4, "∫ m z² {j}");
    let (fm, fcm, fj) = fe_integrals(BladeSource::File(primary()), 8, 10);
    eprintln!("FE 8 x 10: mass {fm:.4} kg ({:+.3e}), centre of mass {fcm:.5} m ({:+.3e}), ∫ m z² {fj:.6e} ({:+.3e})", rel(fm, BD_MASS), rel(fcm, BD_CM), rel(fj, BD_INERTIA));
    assert!(rel(fm, BD_MASS).abs() < 5e-3 && rel(fcm, BD_CM).abs() < 5e-3 && rel(fj, BD_INERTIA).abs() < 5e-3);
}

#[test]
fn beamdyn_terms_land_in_the_right_columns() {
    // Station 1 of the BeamDyn file: EA 9.729480E+09, EI_Edg 1.811360E+10, EI_Flp 1.811000E+10,
    // GJ 5.564400E+09, m 6.789350E+02, i_plr 1.945900E+03; twist 13.308 deg at the first key point.
    let t = BladeTable::from_file(&primary()).unwrap();
    let s = t.section_at(0.0);
    for (got, want) in [(s.ea, 9.729480e9), (s.ei1, 1.811360e10), (s.ei2, 1.811000e10), (s.gk, 5.564400e9), (s.mu, 6.789350e2), (s.rho_ip, 1.945900e3)] {
        assert!(rel(got, want).abs() < 1e-12, "{got} against {want}");
    }
    assert!((s.twist - 13.308f64.to_radians()).abs() < 1e-12);
    assert_eq!((t.stations[0].e, t.stations[0].g), (E_REF, G_REF));
    // Between key points the twist is linear in z: key points 19 and 20 at 18.200925 and 20.200290 m.
    let z = 0.5 * (18.200925 + 20.200290);
    let tw = t.section_at(z).twist.to_degrees();
    assert!((tw - 0.5 * (10.232 + 9.672)).abs() < 1e-9, "twist {tw}");
}

#[test]
fn elastodyn_blade_is_the_beamdyn_mass_times_adjblms() {
    // ElastoDyn with the BeamDyn primary file alongside (length; EA, GJ, i_plr from its blade file).
    let both = openfast::read_files(&[elastodyn(), primary()], None).unwrap();
    let bd = BladeTable::from_file(&primary()).unwrap();
    let (m, cm, j) = table_integrals(&both);
    let (mb, cmb, jb) = table_integrals(&bd);
    eprintln!("ElastoDyn: mass {m:.3} kg = {:.6} x BeamDyn's", m / mb);
    assert!(rel(m, ADJ_BL_MS * BD_MASS).abs() < 1e-4, "mass {m}");
    assert!(rel(m, ADJ_BL_MS * mb).abs() < 1e-9 && rel(cm, cmb).abs() < 1e-9 && rel(j, ADJ_BL_MS * jb).abs() < 1e-9);
    assert!(both.notes.iter().any(|n| n.contains("AdjBlMs = 1.04536")), "{:?}", both.notes);
    // Same stiffness as BeamDyn's at every station (the README's checks: K(4,4) = EdgStff, K(5,5) = FlpStff).
    for (a, b) in both.stations.iter().zip(&bd.stations) {
        assert!(rel(a.e * a.i1, b.e * b.i1).abs() < 1e-12 && rel(a.e * a.i2, b.e * b.i2).abs() < 1e-12 && rel(a.g * a.k, b.g * b.k).abs() < 1e-12);
    }
    // ElastoDyn alone needs a length; with it, EA and GJ come from the reference material.
    let e = openfast::read_files(&[elastodyn()], None).unwrap_err().to_string();
    assert!(e.contains("blade_length") && e.contains("fractions"), "{e}");
    let alone = openfast::read_files(&[elastodyn()], Some(61.5)).unwrap();
    assert!(rel(table_integrals(&alone).0, m).abs() < 1e-12);
    let s = alone.section_at(0.0);
    assert!(rel(s.ea, E_REF / openfast::RHO_REF * s.mu).abs() < 1e-12 && rel(s.gk, G_REF / E_REF * (s.ei1 + s.ei2)).abs() < 1e-12);
}

#[test]
fn crlf_decks_read_the_same() {
    let crlf = |p: &Path| text(p).replace('\n', "\r\n");
    let (ed, bd) = (crlf(&elastodyn()), crlf(&res("NRELOffshrBsline5MW_BeamDyn_Blade.dat")));
    let a = openfast::parse_texts(&[("ed.dat", &ed), ("bd.dat", &bd), ("p.dat", &crlf(&primary()))], None).unwrap();
    let b = openfast::read_files(&[elastodyn(), primary()], None).unwrap();
    assert_eq!(a.stations, b.stations);
}

/// The error of a deck edited by `edit`, which must name the file and line (0: the last line) and
/// contain `needle`.
fn deck_error(file: &str, edit: &dyn Fn(&str) -> String, line: usize, needle: &str) {
    let t = edit(&text(&res(file)));
    let line = if line == 0 { t.lines().count() } else { line };
    let files: Vec<(&str, &str)> = vec![("deck.dat", &t)];
    let e = openfast::parse_texts(&files, Some(61.5)).unwrap_err().to_string();
    eprintln!("{e}");
    assert!(e.contains(&format!("deck.dat:{line}:")), "'{e}' does not name deck.dat:{line}");
    assert!(e.contains(needle), "'{e}' lacks '{needle}'");
}

/// Replaces line `n` (1-based) by `f(line)`.
fn edit_line(t: &str, n: usize, f: &dyn Fn(&str) -> String) -> String {
    t.lines().enumerate().map(|(i, l)| if i + 1 == n { f(l) } else { l.to_string() }).collect::<Vec<_>>().join("\n")
}

#[test]
fn malformed_elastodyn_decks_are_located() {
    let ed = "NRELOffshrBsline5MW_Blade.dat";
    // Line 15 is the column header, 17 the first station, 65 the last one.
    let drop_last = |l: &str| l.split_whitespace().take(4).collect::<Vec<_>>().join("  ");
    deck_error(ed, &|t| edit_line(t, 15, &drop_last), 15, "missing column 'EdgStff'");
    deck_error(ed, &|t| edit_line(t, 20, &drop_last), 20, "station 4: 4 values, expected 5");
    deck_error(ed, &|t| edit_line(t, 20, &|l: &str| l.replacen("7.4055", "7.4x55", 1)), 20, "station 4, column 3 (BMassDen): '7.4x55");
    deck_error(ed, &|t| t.replacen("         49   NBlInpSt", "         50   NBlInpSt", 1), 66, "expected station 50 of NBlInpSt = 50");
    deck_error(ed, &|t| t.replacen("         49   NBlInpSt", "         48   NBlInpSt", 1), 65, "after the 48 rows that NBlInpSt = 48 announces");
    deck_error(ed, &|t| t.replacen("1.04536   AdjBlMs", "1.0x536   AdjBlMs", 1), 11, "AdjBlMs: '1.0x536' is not a number");
}

#[test]
fn malformed_beamdyn_decks_are_located() {
    let bd = "NRELOffshrBsline5MW_BeamDyn_Blade.dat";
    // Station 1: eta on line 14, stiffness rows 15-20, blank 21, mass rows 22-27.
    deck_error(bd, &|t| edit_line(t, 17, &|l: &str| l.split_whitespace().take(5).collect::<Vec<_>>().join(" ")), 17, "station 1 (eta = 0), stiffness matrix row 3: 5 values, expected 6");
    deck_error(bd, &|t| edit_line(t, 17, &|l: &str| l.replacen("9.729480E+09", "9.72948O+09", 1)), 17, "K(3,3)): '9.72948O+09' is not a number");
    deck_error(bd, &|t| edit_line(t, 4, &|l: &str| l.replacen("49", "50", 1)), 0, "end of file: expected eta of station 50 of station_total = 50");
    deck_error(bd, &|t| edit_line(t, 4, &|l: &str| l.replacen("49", "48", 1)), 14 + 48 * 15, "after the 48 rows that station_total = 48 announces");
    let pr = "NRELOffshrBsline5MW_BeamDyn.dat";
    deck_error(pr, &|t| edit_line(t, 16, &|l: &str| l.replacen("49", "48", 1)), 68, "after the 48 rows that kp_total = 48 announces");
    deck_error(pr, &|t| edit_line(t, 16, &|l: &str| l.replacen("49", "50", 1)), 69, "expected key point 50 of kp_total = 50");
    let e = openfast::parse_texts(&[("p.dat", &text(&primary()))], None).unwrap_err().to_string();
    assert!(e.contains("primary file alone") && e.contains("NRELOffshrBsline5MW_BeamDyn_Blade.dat"), "{e}");
    deck_error(pr, &|t| edit_line(t, 31, &|l: &str| l.replacen("0.000000   0.000000  10.199775", "0.300000   0.000000  10.199775", 1)), 31, "curved or swept reference axis");
}


/// A synthetic BeamDyn blade file: two stations of a diagonal section, with `patch` applied to the
/// text of station 2's matrices.
fn synthetic_beamdyn(patch: &dyn Fn(&mut [[f64; 6]; 6], &mut [[f64; 6]; 6])) -> String {
    let mut s = String::from(" ------- BEAMDYN V1.00.* INDIVIDUAL BLADE INPUT FILE ----\n synthetic\n------ Blade Parameters ---\n2   station_total - n\n0   damp_type - none\n------ Distributed Properties ---\n");
    for (k, eta) in [0.0, 1.0].iter().enumerate() {
        let mut kk = [[0.0; 6]; 6];
        let mut mm = [[0.0; 6]; 6];
        for (i, v) in [1e9, 1e9, 1e10, 2e10, 1e10, 5e9].iter().enumerate() {
            kk[i][i] = *v;
        }
        for (i, v) in [500.0, 500.0, 500.0, 300.0, 200.0, 500.0].iter().enumerate() {
            mm[i][i] = *v;
        }
        if k == 1 {
            patch(&mut kk, &mut mm);
        }
        s += &format!("{eta}\n");
        for a in [&kk, &mm] {
            for r in a.iter() {
                s += &r.iter().map(|v| format!("{v:e}")).collect::<Vec<_>>().join(" ");
                s += "\n";
            }
            s += "\n";
        }
    }
    s
}

#[test]
fn couplings_and_offsets_are_rejected_with_station_and_term() {
    let ok = synthetic_beamdyn(&|_, _| {});
    let t = openfast::parse_texts(&[("syn.dat", &ok)], Some(10.0)).unwrap();
    assert!(rel(table_integrals(&t).0, 5000.0).abs() < 1e-12);
    // Station 2's eta is on line 22.
    let cases: [(&dyn Fn(&mut [[f64; 6]; 6], &mut [[f64; 6]; 6]), &str); 5] = [
        (&|k, _| { k[3][5] = 1e8; k[5][3] = 1e8; }, "K(4,6) = 1e8 is a bending-torsion or bending-bending coupling"),
        (&|k, _| { k[2][3] = 1e8; k[3][2] = 1e8; }, "K(3,4) = 1e8 is an extension/shear-bending/torsion coupling"),
        (&|_, m| { m[0][5] = -50.0; m[5][0] = -50.0; }, "M(1,6) = -5e1 is a centre-of-mass offset"),
        (&|_, m| { m[3][4] = -10.0; m[4][3] = -10.0; }, "M(4,5) = -1e1 is a cross product of inertia"),
        (&|_, m| { m[1][1] = 400.0; }, "M(1,1), M(2,2), M(3,3) = 500, 400, 500 differ"),
    ];
    for (patch, needle) in cases {
        let e = openfast::parse_texts(&[("syn.dat", &synthetic_beamdyn(patch))], Some(10.0)).unwrap_err().to_string();
        eprintln!("{e}");
        assert!(e.contains("syn.dat:22: station 2 (eta = 1)") && e.contains(needle), "'{e}' lacks '{needle}'");
    }
    // Below the threshold a coupling is taken as zero.
    let small = synthetic_beamdyn(&|k, _| { k[3][5] = 1e6; k[5][3] = 1e6; });
    assert!(openfast::parse_texts(&[("syn.dat", &small)], Some(10.0)).is_ok());
}

#[test]
fn formats_are_detected_by_content() {
    use openfast::Kind;
    assert_eq!(openfast::detect(&text(&elastodyn())), Kind::ElastoDynBlade);
    assert_eq!(openfast::detect(&text(&primary())), Kind::BeamDynPrimary);
    assert_eq!(openfast::detect(&text(&res("NRELOffshrBsline5MW_BeamDyn_Blade.dat"))), Kind::BeamDynBlade);
    assert_eq!(openfast::detect(flexblade::beam::table::PAPER_BLADE_CSV), Kind::Csv);
    let ed_primary = "------- ELASTODYN v1.03.* INPUT FILE -------------------------------------------\r\nNREL 5.0 MW\r\n";
    assert_eq!(openfast::detect(ed_primary), Kind::ElastoDynPrimary);
    let e = openfast::parse_texts(&[("ed.dat", ed_primary)], None).unwrap_err().to_string();
    assert!(e.contains("ed.dat: an ElastoDyn primary file") && e.contains("BldFile(1)"), "{e}");
    // An ElastoDyn deck under a .csv name is still read as ElastoDyn.
    let dir = std::env::temp_dir().join(format!("flexblade-openfast-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("blade.csv");
    std::fs::write(&p, text(&elastodyn())).unwrap();
    let t = openfast::read_files(&[p], Some(61.5)).unwrap();
    assert_eq!(t.stations.len(), 49);
    std::fs::remove_dir_all(&dir).ok();
}
