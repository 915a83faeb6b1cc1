//! Blade section tables: the project's CSV format (see `resources/paper_blade.csv` for its header).
//! OpenFAST decks (ElastoDyn and BeamDyn blade files) are read into the same table by
//! [`crate::beam::openfast`].

use crate::beam::element::Section;
use crate::error::SolverError;

/// The built-in default blade of Section 5 (44.8 m, 10 t), calibrated to the paper's figures.
pub const PAPER_BLADE_CSV: &str = include_str!("../../resources/paper_blade.csv");

/// One row of a blade table: the section properties at radius `r` from the root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Distance from the root along the blade axis x3, m.
    pub r: f64,
    /// Cross-section area A, m².
    pub area: f64,
    /// Principal moment I1' (edgewise stiffness E I1'), m⁴.
    pub i1: f64,
    /// Principal moment I2' (flapwise stiffness E I2'), m⁴.
    pub i2: f64,
    /// St. Venant torsion constant K, m⁴.
    pub k: f64,
    /// Pretwist φ, rad (from the tangential x2 axis towards +x1).
    pub twist: f64,
    /// Young's modulus, Pa.
    pub e: f64,
    /// Shear modulus, Pa.
    pub g: f64,
    /// Density, kg/m³.
    pub rho: f64,
    /// Torsional mass moment per length ρ(I1'+I2'), kg m, when given on its own (CSV column
    /// `rho_ip_kgm`, BeamDyn's i_plr); `None` means ρ·(I1 + I2), a section of one material.
    pub rho_ip: Option<f64>,
}

/// A uniform test blade: every station equal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniformBlade {
    pub length: f64,
    pub area: f64,
    pub i1: f64,
    pub i2: f64,
    pub k: f64,
    /// Pretwist, rad (constant).
    pub twist: f64,
    pub e: f64,
    pub g: f64,
    pub rho: f64,
}

impl Default for UniformBlade {
    /// A 40 m steel-like box of modest size; the tests override what they need.
    fn default() -> Self {
        UniformBlade { length: 40.0, area: 0.2, i1: 0.08, i2: 0.04, k: 0.05, twist: 0.0, e: 3e10, g: 3e10 / 2.6, rho: 2000.0 }
    }
}

/// A blade: stations at increasing radii, linearly interpolated between.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeTable {
    pub stations: Vec<Station>,
    /// What an import did that a user should know (factors applied, data left unused), for the log.
    pub notes: Vec<String>,
}

const COLUMNS: [&str; 9] = ["r_m", "area_m2", "i1_m4", "i2_m4", "k_m4", "twist_deg", "e_pa", "g_pa", "rho_kgm3"];
const OPTIONAL: [&str; 2] = ["chord_m", "rho_ip_kgm"];

impl BladeTable {
    /// The built-in Section 5 blade.
    pub fn paper() -> BladeTable {
        BladeTable::parse(PAPER_BLADE_CSV, "paper_blade.csv").expect("the built-in blade table is valid")
    }

    /// A uniform blade with two stations.
    pub fn uniform(u: &UniformBlade) -> Result<BladeTable, SolverError> {
        let st = |r| Station { r, area: u.area, i1: u.i1, i2: u.i2, k: u.k, twist: u.twist, e: u.e, g: u.g, rho: u.rho, rho_ip: None };
        let t = BladeTable { stations: vec![st(0.0), st(u.length)], notes: Vec::new() };
        t.check("uniform blade")?;
        Ok(t)
    }

    /// Reads a blade file of any supported format (detected by content: the project's CSV, an
    /// ElastoDyn blade file, a BeamDyn blade or primary file); errors name the file, line and column.
    /// OpenFAST blade files give fractions of the blade length only: see [`crate::beam::openfast`].
    pub fn from_file(path: &std::path::Path) -> Result<BladeTable, SolverError> {
        crate::beam::openfast::read_files(&[path.to_path_buf()], None)
    }

    /// Parses the CSV format. Lines starting with '#' and blank lines are skipped; the first other line
    /// is the header. CRLF line endings are accepted.
    pub fn parse(text: &str, name: &str) -> Result<BladeTable, SolverError> {
        let err = |line: usize, msg: String| SolverError::Blade(format!("{name}:{line}: {msg}"));
        let mut header: Option<(usize, Vec<usize>, Option<usize>)> = None; // (column count, index of each required column, of rho_ip_kgm)
        let mut stations = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let lineno = i + 1;
            let line = raw.trim_end_matches('\r').trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(|c| c.trim()).collect();
            match &header {
                None => {
                    for (c, cell) in cells.iter().enumerate() {
                        if !COLUMNS.contains(cell) && !OPTIONAL.contains(cell) {
                            return Err(err(lineno, format!("column {}: unknown column '{cell}' (expected {})", c + 1, COLUMNS.join(", "))));
                        }
                        if cells[..c].contains(cell) {
                            return Err(err(lineno, format!("column {}: column '{cell}' appears twice", c + 1)));
                        }
                    }
                    let mut idx = Vec::with_capacity(COLUMNS.len());
                    for col in COLUMNS {
                        match cells.iter().position(|c| *c == col) {
                            Some(p) => idx.push(p),
                            None => return Err(err(lineno, format!("missing column '{col}'"))),
                        }
                    }
                    header = Some((cells.len(), idx, cells.iter().position(|c| *c == "rho_ip_kgm")));
                }
                Some((ncol, idx, ip_col)) => {
                    if cells.len() != *ncol {
                        return Err(err(lineno, format!("{} cells, the header has {ncol}", cells.len())));
                    }
                    let mut v = [0.0; 9];
                    for (k, &c) in idx.iter().enumerate() {
                        let cell = cells[c];
                        let x: f64 = cell.parse().map_err(|_| err(lineno, format!("column {} ({}): '{cell}' is not a number", c + 1, COLUMNS[k])))?;
                        if !x.is_finite() {
                            return Err(err(lineno, format!("column {} ({}): '{cell}' is not finite", c + 1, COLUMNS[k])));
                        }
                        // twist may be negative; every other property must be >= 0 (E, G, rho, A > 0).
                        let positive_required = matches!(k, 1 | 6 | 7 | 8);
                        if k != 5 && (x < 0.0 || (positive_required && x == 0.0)) {
                            let what = if positive_required { "must be > 0" } else { "must be >= 0" };
                            return Err(err(lineno, format!("column {} ({}): {cell} {what}", c + 1, COLUMNS[k])));
                        }
                        v[k] = x;
                    }
                    if let Some(prev) = stations.last() {
                        let prev: &Station = prev;
                        if v[0] <= prev.r {
                            return Err(err(lineno, format!("column {} (r_m): radius {} is not greater than the previous {}", idx[0] + 1, v[0], prev.r)));
                        }
                    }
                    let rho_ip = match ip_col {
                        Some(c) => {
                            let cell = cells[*c];
                            match cell.parse::<f64>() {
                                Ok(x) if x.is_finite() && x > 0.0 => Some(x),
                                _ => return Err(err(lineno, format!("column {} (rho_ip_kgm): '{cell}' is not a number > 0", c + 1))),
                            }
                        }
                        None => None,
                    };
                    stations.push(Station { r: v[0], area: v[1], i1: v[2], i2: v[3], k: v[4], twist: v[5].to_radians(), e: v[6], g: v[7], rho: v[8], rho_ip });
                }
            }
        }
        if header.is_none() {
            return Err(SolverError::Blade(format!("{name}: no header line")));
        }
        let t = BladeTable { stations, notes: Vec::new() };
        t.check(name)?;
        Ok(t)
    }

    pub(crate) fn check(&self, name: &str) -> Result<(), SolverError> {
        if self.stations.len() < 2 {
            return Err(SolverError::Blade(format!("{name}: {} station(s); at least two are needed", self.stations.len())));
        }
        if self.stations[0].r != 0.0 {
            return Err(SolverError::Blade(format!("{name}: the first station must be at the root, r_m = 0 (found {})", self.stations[0].r)));
        }
        for s in &self.stations {
            if !(s.i1 > 0.0 && s.i2 > 0.0 && s.k > 0.0) {
                return Err(SolverError::Blade(format!("{name}: station r = {}: i1, i2 and k must be > 0", s.r)));
            }
            if s.rho_ip.is_some() != self.stations[0].rho_ip.is_some() {
                return Err(SolverError::Blade(format!("{name}: station r = {}: rho_ip must be given at every station or at none", s.r)));
            }
        }
        Ok(())
    }

    /// Blade length (radius of the last station), m.
    pub fn length(&self) -> f64 {
        self.stations.last().map_or(0.0, |s| s.r)
    }

    /// Section properties at radius `r`, linearly interpolated (clamped to the table's ends).
    pub fn section_at(&self, r: f64) -> Section {
        let s = &self.stations;
        let j = s.partition_point(|st| st.r <= r).clamp(1, s.len() - 1);
        let (a, b) = (&s[j - 1], &s[j]);
        let t = ((r - a.r) / (b.r - a.r)).clamp(0.0, 1.0);
        let l = |x: f64, y: f64| x + t * (y - x);
        let (area, i1, i2, k, e, g, rho) = (l(a.area, b.area), l(a.i1, b.i1), l(a.i2, b.i2), l(a.k, b.k), l(a.e, b.e), l(a.g, b.g), l(a.rho, b.rho));
        let rho_ip = match (a.rho_ip, b.rho_ip) {
            (Some(x), Some(y)) => l(x, y),
            _ => rho * (i1 + i2),
        };
        Section { mu: rho * area, ea: e * area, ei1: e * i1, ei2: e * i2, gk: g * k, twist: l(a.twist, b.twist), rho_ip }
    }

    /// ∫ μ, ∫ μ r and ∫ μ r² dr (about the root) by the trapezoid rule over the stations.
    pub fn trapezoid_moments(&self) -> [f64; 3] {
        let mut m = [0.0; 3];
        for w in self.stations.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let (fa, fb) = (a.rho * a.area, b.rho * b.area);
            let h = 0.5 * (b.r - a.r);
            m[0] += h * (fa + fb);
            m[1] += h * (fa * a.r + fb * b.r);
            m[2] += h * (fa * a.r * a.r + fb * b.r * b.r);
        }
        m
    }
}
