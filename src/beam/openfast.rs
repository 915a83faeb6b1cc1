//! OpenFAST blade decks read into a [`BladeTable`]: the ElastoDyn blade file, the BeamDyn blade file
//! and the BeamDyn primary file (key points with twist, and the name of its blade file).
//!
//! # Detection
//! By content, not by extension: the first non-blank line of an OpenFAST input file names its module
//! and kind (`--- ELASTODYN ... INDIVIDUAL BLADE INPUT FILE ---`, `--- BEAMDYN ... INDIVIDUAL BLADE
//! INPUT FILE ---`, `--- BEAMDYN ... INPUT FILE ---`). Anything else is read as the project's CSV.
//! CRLF and LF line endings are both accepted.
//!
//! # Which file gives what
//! OpenFAST blade files place their stations as fractions of the blade length (ElastoDyn `BlFract`,
//! BeamDyn `eta`); the length comes from the BeamDyn primary file (its key points, which must run
//! straight along z: `kp_xr = kp_yr = 0`), or else from the `blade_length` parameter. A primary file
//! brings the blade file its `BldFile` names (relative to the primary file's directory) unless a
//! BeamDyn blade file is given explicitly; with an ElastoDyn blade file, that BeamDyn blade file is
//! the one "given alongside" below.
//!
//! - **BeamDyn blade file** (the model's stations are BeamDyn's): from each 6x6 matrix in BeamDyn's
//!   local axes (X_l towards the suction side, normal to the chord; Y_l towards the trailing edge;
//!   Z_l along the reference axis — the model's x1', x2', x3'), the diagonal terms the 3D
//!   Bernoulli-Euler element uses:
//!
//!   | BeamDyn | meaning | model |
//!   |---|---|---|
//!   | K(3,3) | EA | E·A |
//!   | K(4,4) | EI_Edg, bending about X_l | E·I1' (edgewise) |
//!   | K(5,5) | EI_Flp, bending about Y_l | E·I2' (flapwise) |
//!   | K(6,6) | GJ | G·K |
//!   | M(1,1) = M(2,2) = M(3,3) | m | μ = ρ·A |
//!   | M(6,6) | i_plr | ρ(I1'+I2'), the torsional inertia (`rho_ip`) |
//!
//!   The table stores A, I1', I2', K, E, G, ρ, so E and G are reference values, `E_REF` and
//!   `G_REF` = `E_REF`/2.6 (the paper's material), and ρ = m/A follows at each station; every
//!   product the element uses (EA, EI, GK, μ) is then BeamDyn's. K(1,1), K(2,2) (shear: the
//!   Bernoulli-Euler beam is rigid in shear) and M(4,4), M(5,5) (the element has no rotary inertia
//!   of bending) are not used. Off-diagonal terms of either matrix above `COUPLING_TOL` of
//!   sqrt(A_ii A_jj) (elastic couplings, a centre-of-mass offset, a cross product of inertia) cannot
//!   be represented and are rejected, naming the station and the term; so are unequal M(1,1), M(2,2),
//!   M(3,3). BeamDyn's damping is not used (the model has `damping_ratio`).
//!   Pretwist: the primary file's `initial_twist` at the key points (IEC: about −Z_l, which is the
//!   model's φ: from x2 towards +x1), linearly interpolated to the stations; 0 without a primary file.
//! - **ElastoDyn blade file** (the model's stations are ElastoDyn's): μ = `BMassDen`·`AdjBlMs`
//!   (ElastoDyn applies the factor to the mass density, so does this reader, and says so in the
//!   log), E·I1' = `EdgStff`·`AdjEdSt`, E·I2' = `FlpStff`·`AdjFlSt`, φ = `StrcTwst`. ElastoDyn has no
//!   axial or torsional stiffness, no torsional inertia and no E or ρ. With a BeamDyn blade file
//!   alongside, EA, GJ and i_plr come from it (linear in eta at ElastoDyn's `BlFract`). Without one
//!   they come from the reference material: A = μ/`RHO_REF`, I = EI/`E_REF`, K = I1' + I2' (the
//!   polar moment, exact for a thin circular tube), G = `G_REF`, ρ = `RHO_REF`.

use std::path::{Path, PathBuf};

use crate::beam::table::{BladeTable, Station};
use crate::error::SolverError;

/// Reference Young's modulus for imported tables, Pa (the paper's GFRP, Section 5).
pub const E_REF: f64 = 3.0e10;
/// Reference shear modulus, Pa: E/2.6 as in the paper.
pub const G_REF: f64 = E_REF / 2.6;
/// Reference density for an ElastoDyn file alone, kg/m³ (the paper's).
pub const RHO_REF: f64 = 2000.0;
/// Largest off-diagonal term of a BeamDyn 6x6 matrix, relative to sqrt(A_ii A_jj), that is taken as zero.
pub const COUPLING_TOL: f64 = 1e-3;

/// The format of a blade file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Csv,
    ElastoDynBlade,
    BeamDynBlade,
    BeamDynPrimary,
    /// Recognized only to say that its blade file is wanted.
    ElastoDynPrimary,
}

/// Detects the format from the first non-blank line.
pub fn detect(text: &str) -> Kind {
    let first = text.lines().map(|l| l.trim_start_matches('\u{feff}').trim()).find(|l| !l.is_empty()).unwrap_or("");
    let up = first.to_ascii_uppercase();
    let is_header = up.starts_with('-') || up.contains("INPUT FILE");
    match (is_header, up.contains("ELASTODYN"), up.contains("BEAMDYN"), up.contains("BLADE")) {
        (true, true, _, true) => Kind::ElastoDynBlade,
        (true, _, true, true) => Kind::BeamDynBlade,
        (true, _, true, false) => Kind::BeamDynPrimary,
        (true, true, false, false) => Kind::ElastoDynPrimary,
        _ => Kind::Csv,
    }
}

/// An input file split into lines (CR stripped), with its name for messages.
struct Deck<'a> {
    name: String,
    lines: Vec<&'a str>,
}

fn num(s: &str) -> Option<f64> {
    // Fortran exponents (1.0D+03) are accepted too.
    let v: f64 = s.replace(['D', 'd'], "E").parse().ok()?;
    v.is_finite().then_some(v)
}

impl<'a> Deck<'a> {
    fn new(text: &'a str, name: &str) -> Self {
        Deck { name: name.to_string(), lines: text.lines().map(|l| l.trim_end_matches('\r')).collect() }
    }

    fn err(&self, line: usize, msg: impl std::fmt::Display) -> SolverError {
        SolverError::Blade(format!("{}:{}: {msg}", self.name, line + 1))
    }

    /// The line `value  key  - description` (OpenFAST keys are case-insensitive): (index, value token).
    fn key_line(&self, key: &str) -> Result<(usize, &'a str), SolverError> {
        for (i, l) in self.lines.iter().enumerate() {
            let l = l.trim();
            let (value, rest) = if let Some(q) = l.strip_prefix('"') {
                match q.find('"') {
                    Some(e) => (&q[..e], &q[e + 1..]),
                    None => continue,
                }
            } else {
                let mut it = l.splitn(2, char::is_whitespace);
                (it.next().unwrap_or(""), it.next().unwrap_or(""))
            };
            if rest.split_whitespace().next().is_some_and(|k| k.eq_ignore_ascii_case(key)) {
                return Ok((i, value));
            }
        }
        Err(SolverError::Blade(format!("{}: no '{key}' line (expected 'value  {key}  - description')", self.name)))
    }

    fn real(&self, key: &str) -> Result<f64, SolverError> {
        let (i, v) = self.key_line(key)?;
        num(v).ok_or_else(|| self.err(i, format!("{key}: '{v}' is not a number")))
    }

    fn count(&self, key: &str) -> Result<usize, SolverError> {
        let (i, v) = self.key_line(key)?;
        v.parse::<usize>().ok().filter(|&n| n >= 2).ok_or_else(|| self.err(i, format!("{key}: '{v}' is not a count of at least 2")))
    }

    /// Index of the first line at or after `from` containing `text` (case-insensitive).
    fn find(&self, from: usize, text: &str) -> Result<usize, SolverError> {
        let t = text.to_ascii_uppercase();
        (from..self.lines.len())
            .find(|&i| self.lines[i].to_ascii_uppercase().contains(&t))
            .ok_or_else(|| SolverError::Blade(format!("{}: no '{text}' section", self.name)))
    }

    /// The next non-blank line at or after `from`.
    fn next_line(&self, from: usize) -> Option<usize> {
        (from..self.lines.len()).find(|&i| !self.lines[i].trim().is_empty())
    }

    /// `n` numbers on line i; `what` names the row in messages, `cols` the columns.
    fn numbers(&self, i: usize, n: usize, what: &str, cols: &dyn Fn(usize) -> String) -> Result<Vec<f64>, SolverError> {
        let cells: Vec<&str> = self.lines[i].split_whitespace().collect();
        if cells.len() != n {
            return Err(self.err(i, format!("{what}: {} values, expected {n}", cells.len())));
        }
        cells.iter().enumerate().map(|(c, s)| num(s).ok_or_else(|| self.err(i, format!("{what}, column {} ({}): '{s}' is not a number", c + 1, cols(c))))).collect()
    }

    /// Fails if a numeric row follows the last expected one (the table is longer than its count says).
    fn no_more_rows(&self, from: usize, count_key: &str, n: usize) -> Result<(), SolverError> {
        if let Some(i) = self.next_line(from) {
            if self.lines[i].split_whitespace().next().and_then(num).is_some() {
                return Err(self.err(i, format!("a table row after the {n} rows that {count_key} = {n} announces")));
            }
        }
        Ok(())
    }
}

/// An ElastoDyn blade file's distributed properties and adjustment factors.
#[derive(Debug, Clone, PartialEq)]
pub struct ElastoDynBlade {
    pub bl_fract: Vec<f64>,
    pub strc_twst_deg: Vec<f64>,
    pub b_mass_den: Vec<f64>,
    pub flp_stff: Vec<f64>,
    pub edg_stff: Vec<f64>,
    pub adj_bl_ms: f64,
    pub adj_fl_st: f64,
    pub adj_ed_st: f64,
}

const ED_COLUMNS: [&str; 5] = ["BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff"];

/// Parses an ElastoDyn blade file.
pub fn parse_elastodyn(text: &str, name: &str) -> Result<ElastoDynBlade, SolverError> {
    let d = Deck::new(text, name);
    let n = d.count("NBlInpSt")?;
    let adj_bl_ms = d.real("AdjBlMs")?;
    let adj_fl_st = d.real("AdjFlSt")?;
    let adj_ed_st = d.real("AdjEdSt")?;
    for (k, v) in [("AdjBlMs", adj_bl_ms), ("AdjFlSt", adj_fl_st), ("AdjEdSt", adj_ed_st)] {
        if v <= 0.0 {
            return Err(d.err(d.key_line(k)?.0, format!("{k} = {v} must be > 0")));
        }
    }
    let sec = d.find(0, "DISTRIBUTED BLADE PROPERTIES")?;
    let hdr = d.next_line(sec + 1).ok_or_else(|| d.err(sec, "no column header after the section line"))?;
    let names: Vec<&str> = d.lines[hdr].split_whitespace().collect();
    let mut idx = [0usize; 5];
    for (k, col) in ED_COLUMNS.iter().enumerate() {
        idx[k] = names.iter().position(|c| c.eq_ignore_ascii_case(col)).ok_or_else(|| d.err(hdr, format!("missing column '{col}' (expected {})", ED_COLUMNS.join(", "))))?;
    }
    let units = d.next_line(hdr + 1).ok_or_else(|| d.err(hdr, "no units line after the column header"))?;
    let mut cols: [Vec<f64>; 5] = Default::default();
    let mut at = units + 1;
    for s in 0..n {
        let i = d.next_line(at).ok_or_else(|| d.err(d.lines.len().saturating_sub(1), format!("end of file: expected station {} of NBlInpSt = {n}", s + 1)))?;
        if d.lines[i].split_whitespace().next().and_then(num).is_none() {
            return Err(d.err(i, format!("expected station {} of NBlInpSt = {n} ({} numbers: {}), found '{}'", s + 1, names.len(), names.join(" "), d.lines[i].trim())));
        }
        let v = d.numbers(i, names.len(), &format!("station {}", s + 1), &|c| names[c].to_string())?;
        for k in 0..5 {
            cols[k].push(v[idx[k]]);
        }
        at = i + 1;
    }
    d.no_more_rows(at, "NBlInpSt", n)?;
    let [bl_fract, strc_twst_deg, b_mass_den, flp_stff, edg_stff] = cols;
    Ok(ElastoDynBlade { bl_fract, strc_twst_deg, b_mass_den, flp_stff, edg_stff, adj_bl_ms, adj_fl_st, adj_ed_st })
}

/// A BeamDyn blade file: per station eta and the two 6x6 matrices (row-major), with their line numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamDynBlade {
    pub eta: Vec<f64>,
    pub stiffness: Vec<[[f64; 6]; 6]>,
    pub mass: Vec<[[f64; 6]; 6]>,
    /// 1-based line of each station's eta, for messages.
    pub lines: Vec<usize>,
    pub name: String,
}

/// Parses a BeamDyn blade file.
pub fn parse_beamdyn_blade(text: &str, name: &str) -> Result<BeamDynBlade, SolverError> {
    let d = Deck::new(text, name);
    let n = d.count("station_total")?;
    let sec = d.find(0, "Distributed Properties")?;
    let mut out = BeamDynBlade { eta: vec![], stiffness: vec![], mass: vec![], lines: vec![], name: name.to_string() };
    let mut at = sec + 1;
    let eof = |s: usize, what: &str| d.err(d.lines.len().saturating_sub(1), format!("end of file: expected {what} of station {} of station_total = {n}", s + 1));
    for s in 0..n {
        let i = d.next_line(at).ok_or_else(|| eof(s, "eta"))?;
        let cells: Vec<&str> = d.lines[i].split_whitespace().collect();
        let eta = match (cells.len(), cells.first().and_then(|c| num(c))) {
            (1, Some(e)) => e,
            _ => return Err(d.err(i, format!("expected the eta of station {} of station_total = {n} (one number), found '{}'", s + 1, d.lines[i].trim()))),
        };
        out.eta.push(eta);
        out.lines.push(i + 1);
        at = i + 1;
        for (m, what) in [(0, "stiffness"), (1, "mass")] {
            let mut a = [[0.0; 6]; 6];
            for (r, row) in a.iter_mut().enumerate() {
                let i = d.next_line(at).ok_or_else(|| eof(s, &format!("{what} row {}", r + 1)))?;
                let v = d.numbers(i, 6, &format!("station {} (eta = {eta}), {what} matrix row {}", s + 1, r + 1), &|c| format!("{}({},{})", if m == 0 { "K" } else { "M" }, r + 1, c + 1))?;
                row.copy_from_slice(&v);
                at = i + 1;
            }
            if m == 0 { out.stiffness.push(a) } else { out.mass.push(a) }
        }
    }
    d.no_more_rows(at, "station_total", n)?;
    Ok(out)
}

/// A BeamDyn primary file: the key points (z, twist in degrees) and the blade file it names.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamDynPrimary {
    pub kp_z: Vec<f64>,
    pub twist_deg: Vec<f64>,
    pub bld_file: String,
}

/// Parses a BeamDyn primary file; the reference axis must be straight along z.
pub fn parse_beamdyn_primary(text: &str, name: &str) -> Result<BeamDynPrimary, SolverError> {
    let d = Deck::new(text, name);
    let n = d.count("kp_total")?;
    let (_, bld) = d.key_line("BldFile")?;
    let kp0 = d.key_line("kp_total")?.0;
    let hdr = (kp0..d.lines.len()).find(|&i| d.lines[i].split_whitespace().next().is_some_and(|t| t.eq_ignore_ascii_case("kp_xr"))).ok_or_else(|| d.err(kp0, "no key-point header line ('kp_xr kp_yr kp_zr initial_twist') after kp_total"))?;
    let units = d.next_line(hdr + 1).ok_or_else(|| d.err(hdr, "no units line after the key-point header"))?;
    const KP: [&str; 4] = ["kp_xr", "kp_yr", "kp_zr", "initial_twist"];
    let (mut kp_z, mut twist_deg) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut at = units + 1;
    let mut xy_max: f64 = 0.0;
    let mut xy_line = 0;
    for s in 0..n {
        let i = d.next_line(at).ok_or_else(|| d.err(d.lines.len().saturating_sub(1), format!("end of file: expected key point {} of kp_total = {n}", s + 1)))?;
        if d.lines[i].split_whitespace().next().and_then(num).is_none() {
            return Err(d.err(i, format!("expected key point {} of kp_total = {n} (4 numbers: {}), found '{}'", s + 1, KP.join(" "), d.lines[i].trim())));
        }
        let v = d.numbers(i, 4, &format!("key point {}", s + 1), &|c| KP[c].to_string())?;
        if v[0].abs().max(v[1].abs()) > xy_max {
            xy_max = v[0].abs().max(v[1].abs());
            xy_line = i;
        }
        if let Some(&prev) = kp_z.last() {
            if v[2] <= prev {
                return Err(d.err(i, format!("key point {}: kp_zr = {} is not greater than the previous {prev}", s + 1, v[2])));
            }
        }
        kp_z.push(v[2]);
        twist_deg.push(v[3]);
        at = i + 1;
    }
    d.no_more_rows(at, "kp_total", n)?;
    let length = kp_z[n - 1] - kp_z[0];
    if xy_max > 1e-6 * length {
        return Err(d.err(xy_line, format!("kp_xr or kp_yr = {xy_max} m: a curved or swept reference axis (prebend, sweep) is not supported; the model's blade axis is straight along z")));
    }
    Ok(BeamDynPrimary { kp_z, twist_deg, bld_file: bld.to_string() })
}

/// Linear interpolation of (x, y) at t, clamped to the ends.
fn interp(x: &[f64], y: &[f64], t: f64) -> f64 {
    let j = x.partition_point(|&v| v <= t).clamp(1, x.len() - 1);
    let (a, b) = (x[j - 1], x[j]);
    let s = ((t - a) / (b - a)).clamp(0.0, 1.0);
    y[j - 1] + s * (y[j] - y[j - 1])
}

/// The BeamDyn diagonal terms the model uses at each station: (EA, EI_Edg, EI_Flp, GJ, m, i_plr);
/// anything the model cannot represent is an error naming the station and term.
fn beamdyn_terms(bd: &BeamDynBlade) -> Result<Vec<[f64; 6]>, SolverError> {
    let mut out = Vec::with_capacity(bd.eta.len());
    for s in 0..bd.eta.len() {
        let at = |what: String| SolverError::Blade(format!("{}:{}: station {} (eta = {}): {what}", bd.name, bd.lines[s], s + 1, bd.eta[s]));
        for (label, a) in [("K", &bd.stiffness[s]), ("M", &bd.mass[s])] {
            for i in 0..6 {
                if !(a[i][i] > 0.0) {
                    return Err(at(format!("{label}({},{}) = {} must be > 0", i + 1, i + 1, a[i][i])));
                }
            }
            for i in 0..6 {
                for j in 0..6 {
                    if i != j && a[i][j].abs() > COUPLING_TOL * (a[i][i] * a[j][j]).sqrt() {
                        let what = match (label, i.min(j), i.max(j)) {
                            ("M", 0 | 1, 5) | ("M", 2, 3 | 4) => "a centre-of-mass offset from the reference axis",
                            ("M", 3, 4) => "a cross product of inertia (mass principal axes turned from the section axes)",
                            ("K", 0..=2, 0..=2) => "a shear-extension coupling",
                            ("K", 3..=5, 3..=5) => "a bending-torsion or bending-bending coupling (elastic principal axes turned)",
                            _ => "an extension/shear-bending/torsion coupling (offset elastic or shear centre)",
                        };
                        return Err(at(format!(
                            "{label}({},{}) = {:e} is {what}, which the model cannot represent (|{label}_ij| must be at most {COUPLING_TOL} sqrt({label}_ii {label}_jj) = {:e})",
                            i + 1,
                            j + 1,
                            a[i][j],
                            COUPLING_TOL * (a[i][i] * a[j][j]).sqrt()
                        )));
                    }
                }
            }
        }
        let m = &bd.mass[s];
        if (m[1][1] - m[0][0]).abs() > 1e-6 * m[0][0] || (m[2][2] - m[0][0]).abs() > 1e-6 * m[0][0] {
            return Err(at(format!("M(1,1), M(2,2), M(3,3) = {}, {}, {} differ: they are all the mass per length m", m[0][0], m[1][1], m[2][2])));
        }
        let k = &bd.stiffness[s];
        out.push([k[2][2], k[3][3], k[4][4], k[5][5], m[0][0], m[5][5]]);
    }
    Ok(out)
}

/// Checks that station fractions run from 0 to 1, strictly increasing.
fn check_fractions(x: &[f64], what: &str, name: &str) -> Result<(), SolverError> {
    if x[0] != 0.0 || x[x.len() - 1] != 1.0 {
        return Err(SolverError::Blade(format!("{name}: {what} must run from 0 (root) to 1 (tip); found {} to {}", x[0], x[x.len() - 1])));
    }
    if let Some(k) = (1..x.len()).find(|&k| x[k] <= x[k - 1]) {
        return Err(SolverError::Blade(format!("{name}: station {}: {what} = {} is not greater than the previous {}", k + 1, x[k], x[k - 1])));
    }
    Ok(())
}

/// The files of one blade, each parsed by kind.
#[derive(Default)]
struct Parsed {
    csv: Option<(String, BladeTable)>,
    ed: Option<(String, ElastoDynBlade)>,
    bd: Option<(String, BeamDynBlade)>,
    primary: Option<(String, BeamDynPrimary, Option<PathBuf>)>,
}

impl Parsed {
    fn add(&mut self, name: &str, text: &str, path: Option<&Path>) -> Result<(), SolverError> {
        let dup = |what: &str, other: &str| SolverError::Blade(format!("{name}: a second {what} (the first is {other}); give one blade"));
        match detect(text) {
            Kind::Csv => {
                if let Some((o, _)) = &self.csv {
                    return Err(dup("CSV table", o));
                }
                self.csv = Some((name.to_string(), BladeTable::parse(text, name)?));
            }
            Kind::ElastoDynBlade => {
                if let Some((o, _)) = &self.ed {
                    return Err(dup("ElastoDyn blade file", o));
                }
                self.ed = Some((name.to_string(), parse_elastodyn(text, name)?));
            }
            Kind::BeamDynBlade => {
                if let Some((o, _)) = &self.bd {
                    return Err(dup("BeamDyn blade file", o));
                }
                self.bd = Some((name.to_string(), parse_beamdyn_blade(text, name)?));
            }
            Kind::ElastoDynPrimary => {
                return Err(SolverError::Blade(format!("{name}: an ElastoDyn primary file; give the ElastoDyn blade file it names (BldFile(1)), with the BeamDyn primary file or blade_length for the length")));
            }
            Kind::BeamDynPrimary => {
                if let Some((o, ..)) = &self.primary {
                    return Err(dup("BeamDyn primary file", o));
                }
                let dir = path.and_then(|p| p.parent()).map(|d| d.to_path_buf());
                self.primary = Some((name.to_string(), parse_beamdyn_primary(text, name)?, dir));
            }
        }
        Ok(())
    }
}

fn read_text(path: &Path) -> Result<String, SolverError> {
    let bytes = std::fs::read(path).map_err(|e| SolverError::Blade(format!("{}: cannot read: {e}", path.display())))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// Reads a blade from one or more files (formats detected by content; see the module documentation).
/// `length` is the blade length for OpenFAST blade files without a BeamDyn primary file.
pub fn read_files(paths: &[PathBuf], length: Option<f64>) -> Result<BladeTable, SolverError> {
    let mut p = Parsed::default();
    for path in paths {
        p.add(&path.display().to_string(), &read_text(path)?, Some(path))?;
    }
    if p.bd.is_none() {
        if let Some((pname, prim, Some(dir))) = &p.primary {
            let bld = dir.join(&prim.bld_file);
            let text = read_text(&bld).map_err(|e| SolverError::Blade(format!("{pname}: BldFile \"{}\": {e}", prim.bld_file)))?;
            p.add(&bld.display().to_string(), &text, Some(&bld))?;
        }
    }
    build(p, length)
}

/// Reads a blade from texts (name, content), as `read_files` does, without reading a primary file's BldFile.
pub fn parse_texts(files: &[(&str, &str)], length: Option<f64>) -> Result<BladeTable, SolverError> {
    let mut p = Parsed::default();
    for (name, text) in files {
        p.add(name, text, None)?;
    }
    build(p, length)
}

fn build(p: Parsed, length: Option<f64>) -> Result<BladeTable, SolverError> {
    let names: Vec<String> = [p.csv.as_ref().map(|c| c.0.clone()), p.ed.as_ref().map(|c| c.0.clone()), p.bd.as_ref().map(|c| c.0.clone()), p.primary.as_ref().map(|c| c.0.clone())].into_iter().flatten().collect();
    let all = names.join(" + ");
    if let Some((name, t)) = p.csv {
        if names.len() > 1 {
            return Err(SolverError::Blade(format!("{all}: a CSV table is a complete blade; give it alone")));
        }
        if length.is_some_and(|l| l > 0.0) {
            return Err(SolverError::Blade(format!("{name}: a CSV table gives its radii in m; blade_length must be 0")));
        }
        return Ok(t);
    }
    if p.ed.is_none() && p.bd.is_none() {
        let bld = p.primary.as_ref().map(|(_, pr, _)| pr.bld_file.clone()).unwrap_or_default();
        return Err(SolverError::Blade(format!("{all}: a BeamDyn primary file alone: its blade file (BldFile \"{bld}\") is needed")));
    }
    let mut notes = Vec::new();
    let l = match (&p.primary, length.filter(|&l| l > 0.0)) {
        (Some((name, prim, _)), given) => {
            let l = prim.kp_z[prim.kp_z.len() - 1] - prim.kp_z[0];
            if let Some(g) = given {
                if (g - l).abs() > 1e-9 * l {
                    return Err(SolverError::Blade(format!("{name}: the key points give a blade length of {l} m, blade_length is {g} m (set it to 0 to use the key points)")));
                }
            }
            notes.push(format!("{name}: blade length {l} m from the key points"));
            l
        }
        (None, Some(g)) => g,
        (None, None) => {
            return Err(SolverError::Blade(format!("{all}: OpenFAST blade files give stations as fractions of the blade length; give the BeamDyn primary file alongside (its key points give the length) or set blade_length")));
        }
    };
    let bd_terms = match &p.bd {
        Some((name, bd)) => {
            check_fractions(&bd.eta, "eta", name)?;
            Some((name.clone(), bd.eta.clone(), beamdyn_terms(bd)?))
        }
        None => None,
    };
    // Per station: (fraction, twist deg, EA, EI1, EI2, GJ, m, i_plr).
    let mut rows: Vec<(f64, f64, [f64; 6], Option<f64>)> = Vec::new();
    let source: String;
    if let Some((name, ed)) = &p.ed {
        check_fractions(&ed.bl_fract, "BlFract", name)?;
        for (k, v) in [("BMassDen", &ed.b_mass_den), ("FlpStff", &ed.flp_stff), ("EdgStff", &ed.edg_stff)] {
            if let Some(s) = v.iter().position(|x| !(*x > 0.0)) {
                return Err(SolverError::Blade(format!("{name}: station {} (BlFract = {}): {k} = {} must be > 0", s + 1, ed.bl_fract[s], v[s])));
            }
        }
        for s in 0..ed.bl_fract.len() {
            let m = ed.b_mass_den[s] * ed.adj_bl_ms;
            let (ei1, ei2) = (ed.edg_stff[s] * ed.adj_ed_st, ed.flp_stff[s] * ed.adj_fl_st);
            let (ea, gj, ip) = match &bd_terms {
                Some((_, eta, t)) => {
                    let col = |c: usize| interp(eta, &t.iter().map(|r| r[c]).collect::<Vec<_>>(), ed.bl_fract[s]);
                    (col(0), col(3), Some(col(5)))
                }
                None => (E_REF * m / RHO_REF, G_REF * (ei1 + ei2) / E_REF, None),
            };
            rows.push((ed.bl_fract[s], ed.strc_twst_deg[s], [ea, ei1, ei2, gj, m, 0.0], ip));
        }
        let raw = trapezoid(&ed.bl_fract, &ed.b_mass_den, l);
        notes.push(format!(
            "{name}: ElastoDyn AdjBlMs = {} applied to BMassDen, as ElastoDyn does: blade mass {:.3} kg x {} = {:.3} kg (trapezoid over the stations); AdjFlSt = {}, AdjEdSt = {} applied to FlpStff, EdgStff; twist from StrcTwst",
            ed.adj_bl_ms, raw, ed.adj_bl_ms, raw * ed.adj_bl_ms, ed.adj_fl_st, ed.adj_ed_st
        ));
        match &bd_terms {
            Some((bn, ..)) => notes.push(format!("{name}: EA, GJ and the torsional inertia i_plr from {bn} (linear in eta at BlFract)")),
            None => notes.push(format!(
                "{name}: ElastoDyn has no axial or torsional stiffness: EA = (E/rho) m, GJ = G (EI_edge + EI_flap)/E with the reference material E = {E_REF:e} Pa, G = E/2.6, rho = {RHO_REF} kg/m3 (K = I1 + I2)"
            )),
        }
        source = name.clone();
    } else {
        let (name, eta, t) = bd_terms.as_ref().expect("a BeamDyn blade file");
        let twist: Box<dyn Fn(f64) -> f64> = match &p.primary {
            Some((_, prim, _)) => {
                let z0 = prim.kp_z[0];
                let zs: Vec<f64> = prim.kp_z.iter().map(|z| z - z0).collect();
                let tw = prim.twist_deg.clone();
                Box::new(move |r| interp(&zs, &tw, r))
            }
            None => {
                notes.push(format!("{name}: no BeamDyn primary file: pretwist 0"));
                Box::new(|_| 0.0)
            }
        };
        for s in 0..eta.len() {
            let v = t[s];
            rows.push((eta[s], twist(eta[s] * l), [v[0], v[1], v[2], v[3], v[4], 0.0], Some(v[5])));
        }
        notes.push(format!(
            "{name}: BeamDyn K(3,3), K(4,4), K(5,5), K(6,6), M(1,1), M(6,6) as EA, EI_edge, EI_flap, GJ, m, i_plr (reference E = {E_REF:e} Pa, G = E/2.6); shear stiffness, M(4,4), M(5,5) and damping not used; mass {:.3} kg (trapezoid over the stations)",
            trapezoid(eta, &t.iter().map(|r| r[4]).collect::<Vec<_>>(), l)
        ));
        source = name.clone();
    }
    let stations = rows
        .iter()
        .map(|&(x, tw, [ea, ei1, ei2, gj, m, _], ip)| {
            let area = ea / E_REF;
            Station { r: x * l, area, i1: ei1 / E_REF, i2: ei2 / E_REF, k: gj / G_REF, twist: tw.to_radians(), e: E_REF, g: G_REF, rho: m / area, rho_ip: ip }
        })
        .collect();
    let t = BladeTable { stations, notes };
    t.check(&source)?;
    Ok(t)
}

/// ∫ f over fractions x of a blade of length l, trapezoid rule.
fn trapezoid(x: &[f64], f: &[f64], l: f64) -> f64 {
    (1..x.len()).map(|k| 0.5 * (f[k] + f[k - 1]) * (x[k] - x[k - 1]) * l).sum()
}
