//! Unit tests of `src/beam/table.rs`.

use flexblade::beam::table::*;

fn expect_err(text: &str, needle: &str) {
    match BladeTable::parse(text, "t.csv") {
        Ok(_) => panic!("expected an error containing '{needle}'"),
        Err(e) => {
            let m = e.to_string();
            assert!(m.contains(needle), "error '{m}' lacks '{needle}'");
        }
    }
}
const H: &str = "r_m,area_m2,i1_m4,i2_m4,k_m4,twist_deg,e_pa,g_pa,rho_kgm3\n";

#[test]
fn paper_blade_reads_and_has_its_length() {
    let t = BladeTable::paper();
    assert_eq!(t.stations.len(), 41);
    assert_eq!(t.length(), 44.8);
}

#[test]
fn crlf_and_comments_are_accepted() {
    let text = format!("# c\n{H}0,1,1,1,1,0,1,1,1\n2,1,1,1,1,0,1,1,1\n").replace('\n', "\r\n");
    let t = BladeTable::parse(&text, "x").unwrap();
    assert_eq!(t.stations.len(), 2);
}

#[test]
fn malformed_tables_give_file_line_and_column() {
    expect_err("r_m,area_m2\n0,1\n", "t.csv:1: missing column 'i1_m4'");
    expect_err(&format!("{}", H.replace("rho_kgm3", "rho_kgm3,foo")), "t.csv:1: column 10: unknown column 'foo'");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n1,x,1,1,1,0,1,1,1\n"), "t.csv:3: column 2 (area_m2): 'x' is not a number");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n1,NaN,1,1,1,0,1,1,1\n"), "t.csv:3: column 2 (area_m2): 'NaN' is not finite");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n1,1,-1,1,1,0,1,1,1\n"), "t.csv:3: column 3 (i1_m4): -1 must be >= 0");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n0,1,1,1,1,0,1,1,1\n"), "t.csv:3: column 1 (r_m): radius 0 is not greater than the previous 0");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n"), "at least two are needed");
    expect_err(&format!("{H}0,1,1,1,1,0,1,1,1\n1,1,1,1\n"), "t.csv:3: 4 cells, the header has 9");
}

#[test]
fn torsional_inertia_column_is_optional() {
    let h = H.trim_end().to_string() + ",rho_ip_kgm\n";
    let t = BladeTable::parse(&format!("{h}0,1,1,1,1,0,1,1,2,4\n2,1,1,1,1,0,1,1,2,8\n"), "x").unwrap();
    assert_eq!(t.section_at(1.0).rho_ip, 6.0);
    // Without the column: rho (I1 + I2).
    assert_eq!(BladeTable::parse(&format!("{H}0,1,1,1,1,0,1,1,2\n2,1,1,1,1,0,1,1,2\n"), "x").unwrap().section_at(1.0).rho_ip, 4.0);
    expect_err(&format!("{h}0,1,1,1,1,0,1,1,2,4\n2,1,1,1,1,0,1,1,2,-1\n"), "t.csv:3: column 10 (rho_ip_kgm): '-1' is not a number > 0");
}

#[test]
fn interpolation_is_linear_between_stations() {
    let t = BladeTable::paper();
    let (a, b) = (&t.stations[0], &t.stations[1]);
    let s = t.section_at(0.5 * (a.r + b.r));
    let mu = 0.5 * (a.rho * a.area + b.rho * b.area);
    assert!((s.mu - mu).abs() < 1e-12 * mu);
}
