//! The observers of one reduced body's load stations stacked into one matrix, O = [O_1; O_2; …] (6 rows
//! a station: displacement u and rotation vector φ at the station), so that every station's (u, φ) is
//! one product O y and their generalized forces one product Oᵀ g, instead of six dot products and six
//! row updates per station (`Observer`). A reduced body's observer rows are full (every modal
//! coordinate moves every point), so the stacked matrix is dense; a full FE body's rows have 12 entries
//! each and keep the per-station path.

use crate::dense::{PaddedMat, gemv};
use crate::substructure::{Observer, dot};

/// The most stations a block holds (`scene::config::MAX_STATIONS`), and so the most rows, 6 a station.
pub const MAX_ROWS: usize = 6 * crate::scene::config::MAX_STATIONS;

/// The stacked observers of the stations `stations` (indices into `System::stations`) of one body.
#[derive(Debug, Clone, PartialEq)]
pub struct StationBlock {
    pub body: usize,
    pub stations: Vec<usize>,
    /// O, 6k × n, column-major with each column padded to a multiple of four rows.
    o: PaddedMat,
    /// Oᵀ the same way, n × 6k, for `add_transpose` (a column a station row: AVX products over
    /// the coordinates; dot products of O's columns took three times the instructions).
    ot: PaddedMat,
}

/// The most coordinates of a body for which `add_transpose` goes through Oᵀ (its product needs a
/// buffer of the padded coordinates on the stack); larger bodies take O's columns' dot products.
const MAX_COORDS: usize = 128;

impl StationBlock {
    /// The block of the given stations' observers on a body of n coordinates.
    ///
    /// # Panics
    /// If there are more than `MAX_STATIONS` stations or an observer reaches past n.
    pub fn new(body: usize, stations: Vec<usize>, observers: &[&Observer], n: usize) -> Self {
        assert!(6 * observers.len() <= MAX_ROWS && observers.len() == stations.len());
        let mut m = faer::Mat::<f64>::zeros(6 * observers.len(), n);
        for (k, o) in observers.iter().enumerate() {
            for (r, row) in o.rows.iter().enumerate() {
                for &(j, v) in row {
                    m[(6 * k + r, j)] += v;
                }
            }
        }
        StationBlock { body, stations, o: PaddedMat::from_faer(m.as_ref()), ot: PaddedMat::from_faer(m.transpose()) }
    }

    /// Rows of O y in `values`' output, 6 k rounded up to four.
    pub fn ld(&self) -> usize {
        self.o.ld()
    }

    /// (u, φ) of every station at the body's coordinates y: out[6 k + r] for station k, r = 0..6.
    ///
    /// # Panics
    /// If y has fewer than n entries or out fewer than `ld`.
    pub fn values(&self, y: &[f64], out: &mut [f64]) {
        gemv(self.o.values(), self.o.ld(), &y[..self.o.cols()], out);
    }

    /// (u, φ) of every station at y and at ẏ: out[6 k + r] and out[ld + 6 k + r].
    ///
    /// # Panics
    /// If y or ẏ has fewer than n entries or out fewer than 2 `ld`.
    pub fn values2(&self, y: &[f64], yd: &[f64], out: &mut [f64]) {
        self.o.mul_cols([y, yd], out);
    }

    /// f += Oᵀ g, g the stations' six generalized-force rows [f; Jᵀ m] stacked (`ld` entries, the
    /// padding zero).
    ///
    /// # Panics
    /// If g has fewer than `ld` entries or f fewer than n.
    pub fn add_transpose(&self, g: &[f64], f: &mut [f64]) {
        let ld = self.o.ld();
        let g = &g[..ld];
        let n = self.o.cols();
        if self.ot.ld() <= MAX_COORDS {
            let mut out = [0.0; MAX_COORDS];
            gemv(self.ot.values(), self.ot.ld(), &g[..self.ot.cols()], &mut out);
            for (fj, o) in f[..n].iter_mut().zip(&out) {
                *fj += o;
            }
            return;
        }
        for (j, fj) in f[..n].iter_mut().enumerate() {
            *fj += dot(&self.o.values()[j * ld..(j + 1) * ld], g);
        }
    }
}
