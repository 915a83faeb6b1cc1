//! Unit tests of `src/station_block.rs`: the stacked product against each station's own observer.

use flexblade::station_block::{MAX_ROWS, StationBlock};
use flexblade::substructure::Observer;

/// Observers with full rows (a reduced body's) on n coordinates, from a simple formula.
fn observers(k: usize, n: usize) -> Vec<Observer> {
    (0..k).map(|s| Observer::new(std::array::from_fn(|r| (0..n).map(|j| (j, ((s * 7 + r * 3 + j) as f64 * 0.37).sin())).collect()))).collect()
}

/// For 1 to 32 stations on bodies of 5 to 40 coordinates (every padding remainder, both transpose
/// paths of a large body): (u, φ) of every station at y and ẏ equal each observer's own values, and
/// f + Oᵀ g equals f + Σ Oᵢᵀ gᵢ, to 1e-13 relative.
#[test]
fn the_stacked_products_are_the_stations_own() {
    for (k, n) in [(1, 5), (2, 17), (3, 16), (10, 17), (19, 20), (32, 40), (5, 130)] {
        let obs = observers(k, n);
        let refs: Vec<&Observer> = obs.iter().collect();
        let blk = StationBlock::new(0, (0..k).collect(), &refs, n);
        let y: Vec<f64> = (0..n).map(|j| (j as f64 * 0.91).cos()).collect();
        let yd: Vec<f64> = (0..n).map(|j| (j as f64 * 0.53 + 0.2).sin()).collect();
        let mut one = [0.0; MAX_ROWS];
        let mut two = [0.0; 2 * MAX_ROWS];
        blk.values(&y, &mut one);
        blk.values2(&y, &yd, &mut two);
        let ld = blk.ld();
        for (s, o) in obs.iter().enumerate() {
            for r in 0..6 {
                let (want, want_d) = (o.value(r, &y), o.value(r, &yd));
                let tol = 1e-13 * (n as f64);
                assert!((one[6 * s + r] - want).abs() <= tol && (two[6 * s + r] - want).abs() <= tol, "{k} x {n}: station {s} row {r}");
                assert!((two[ld + 6 * s + r] - want_d).abs() <= tol, "{k} x {n}: station {s} row {r} at ẏ");
            }
        }
        let mut g = vec![0.0; ld];
        for (i, v) in g.iter_mut().take(6 * k).enumerate() {
            *v = (i as f64 * 1.3).sin() * 100.0;
        }
        let mut got: Vec<f64> = (0..n).map(|j| j as f64).collect();
        let mut want = got.clone();
        blk.add_transpose(&g, &mut got);
        for (s, o) in obs.iter().enumerate() {
            o.add_transpose(&std::array::from_fn(|r| g[6 * s + r]), &mut want);
        }
        for j in 0..n {
            assert!((got[j] - want[j]).abs() <= 1e-13 * 100.0 * (6 * k) as f64, "{k} x {n}: coordinate {j}: {} against {}", got[j], want[j]);
        }
    }
}
