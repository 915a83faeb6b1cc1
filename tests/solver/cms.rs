//! Craig-Bampton and fixed-free reduction (Section 3): basis properties, exactness of the complete
//! basis, the Ritz property, and the fixed-base frequencies of the paper's two 33-DOF models.

use faer::Mat;
use faer::linalg::solvers::Solve;
use flexblade::cms::{self, Interface, ModeSelection, ReductionSpec};
use flexblade::scene::{Inputs, Reduction, RootJoint, Scene, SceneConfig};
use flexblade::substructure::Substructure;
use flexblade::assembly::BodyMatrices;
use flexblade::beam::BladeTable;
use flexblade::frame::Frame;
use nalgebra::{Matrix3, Vector3};

fn inner_fe() -> Substructure {
    // Substructure 1 of the paper blade with the pull of substructure 2 in its Kg.
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0)
}

fn spec(interface: Interface, modes: ModeSelection) -> ReductionSpec {
    ReductionSpec { interface, modes, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false }
}

#[test]
fn constraint_modes_hold_rigid_motion_exactly() {
    // A rigid motion of the boundary nodes, y_b, must give the rigid motion of every interior node
    // through V (constraint modes from Ke alone).
    let fe = inner_fe();
    for iface in [Interface::FixedFixed, Interface::FixedFree] {
        let b = cms::basis(&fe, &spec(iface, ModeSelection::Count(3)), false).unwrap();
        let (a, w) = ([0.1, -0.2, 0.05], [0.01, -0.02, 0.03]);
        let rigid = |node: usize| {
            let x = [0.0, 0.0, node as f64 * 2.24];
            let c = [w[1] * x[2] - w[2] * x[1], w[2] * x[0] - w[0] * x[2], w[0] * x[1] - w[1] * x[0]];
            [a[0] + c[0], a[1] + c[1], a[2] + c[2], w[0], w[1], w[2]]
        };
        let mut wv = vec![0.0; b.a.ncols()];
        for (c, &dof) in b.boundary.iter().enumerate() {
            wv[c] = rigid(dof / 6)[dof % 6];
        }
        for i in 0..fe.n {
            let y: f64 = (0..b.a.ncols()).map(|j| b.a[(i, j)] * wv[j]).sum();
            assert!((y - rigid(i / 6)[i % 6]).abs() < 1e-12, "{iface:?}: DOF {i}: {y} against {}", rigid(i / 6)[i % 6]);
        }
    }
}

#[test]
fn normal_modes_are_mass_orthonormal_and_reduced_mass_is_positive_definite() {
    let fe = inner_fe();
    let b = cms::basis(&fe, &spec(Interface::FixedFixed, ModeSelection::Count(10)), false).unwrap();
    let m = fe.mass.to_dense();
    let nb = b.boundary.len();
    let phi = Mat::from_fn(fe.n, 10, |i, j| if b.boundary.contains(&i) { 0.0 } else { b.a[(i, nb + j)] });
    let g = phi.transpose() * &m * &phi;
    for i in 0..10 {
        for j in 0..10 {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((g[(i, j)] - want).abs() < 1e-10, "Φᵀ Mee Φ ({i},{j}) = {}", g[(i, j)]);
        }
    }
    assert!(b.kept.windows(2).all(|w| w[0] <= w[1]), "modes not ascending");
    let red = cms::reduce(&fe, b);
    let mr = red.mass.to_dense();
    for i in 0..red.n {
        for j in 0..red.n {
            assert!((mr[(i, j)] - mr[(j, i)]).abs() < 1e-9 * mr[(i, i)].abs().max(1.0));
        }
    }
    assert!(mr.llt(faer::Side::Lower).is_ok(), "reduced mass is not positive definite");
}

fn clamped(reduction: Reduction, modes: &str) -> Vec<f64> {
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, reduction, modes: modes.into(), ..SceneConfig::default() };
    Scene::new(&cfg).unwrap().fixed_base_modes(1.6).unwrap().0
}

#[test]
fn fixed_base_frequencies_of_the_paper_models() {
    let full = clamped(Reduction::Full, "");
    let ff = clamped(Reduction::FixedFixed, "");
    let fr = clamped(Reduction::FixedFree, "");
    for i in 0..3 {
        let e = ff[i] / full[i] - 1.0;
        assert!(e.abs() < 1e-3, "fixed-fixed mode {}: {:.4}% ", i + 1, 100.0 * e);
    }
    // Fixed-free: incompatible interface, the issue expects about +4.0 % and +2.9 % (torsion kept).
    for i in 0..2 {
        let e = fr[i] / full[i] - 1.0;
        assert!((0.02..=0.06).contains(&e), "fixed-free mode {}: {:.3}%", i + 1, 100.0 * e);
    }
}

#[test]
fn ritz_property_frequencies_fall_as_modes_are_added() {
    // Adding modes enlarges the Ritz subspace: the lowest three frequencies never rise and stay above
    // the full model's.
    let full = clamped(Reduction::Full, "");
    let mut prev = vec![f64::INFINITY; 3];
    for m in [1, 2, 3, 5, 8, 12, 20] {
        let f = clamped(Reduction::FixedFixed, &format!("{m},{m}"));
        for i in 0..3 {
            assert!(f[i] >= full[i] * (1.0 - 1e-10), "{m} modes, mode {}: {} below the full {}", i + 1, f[i], full[i]);
            assert!(f[i] <= prev[i] * (1.0 + 1e-10), "{m} modes, mode {}: {} above {}", i + 1, f[i], prev[i]);
            prev[i] = f[i];
        }
    }
}

#[test]
fn complete_basis_reproduces_the_full_model() {
    // modes = all: the basis is a constant change of coordinates, so the Section 5 response agrees
    // with the full FE model to the Newton tolerance (checked to 1e-6 of the signal's maximum). Both
    // refactorize K̂ at every step, so that the solver takes the same path in both coordinates: the
    // reuse policy refactorizes when an increment's norm contracts slowly, and norms are not invariant
    // under the change of coordinates; what reuse changes is bounded in tests/solver/factor_reuse.rs.
    for red in [Reduction::FixedFixed, Reduction::FixedFree] {
        let base = SceneConfig { newton_tol: 1e-12, reuse_factorization: false, ..SceneConfig::full_fe() };
        let mut a = Scene::new(&base).unwrap();
        let mut b = Scene::new(&SceneConfig { reduction: red, modes: "all".into(), ..base.clone() }).unwrap();
        assert_eq!(b.n_dof(), 132);
        let (mut tip, mut f1) = (vec![], vec![]);
        for _ in 0..1500 {
            a.advance(0.02, &Inputs::default()).unwrap();
            b.advance(0.02, &Inputs::default()).unwrap();
            let (oa, ob) = (a.outputs(), b.outputs());
            tip.push((oa.tip[0], ob.tip[0]));
            f1.push((oa.root_force[0], ob.root_force[0]));
        }
        for (name, v) in [("tip x1", &tip), ("root F1", &f1)] {
            let scale = v.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
            let dev = v.iter().map(|p| (p.0 - p.1).abs()).fold(0.0, f64::max) / scale;
            assert!(dev < 1e-6, "{red:?}: {name} deviates by {dev:e} of its maximum");
        }
    }
}

#[test]
fn invalid_mode_requests_are_rejected() {
    let bad = |cfg: SceneConfig, what: &str| {
        let e = Scene::new(&cfg).err().unwrap_or_else(|| panic!("accepted: {what}"));
        assert!(matches!(e, flexblade::SolverError::Parameter { .. }), "{what}: {e}");
    };
    let ff = SceneConfig { reduction: Reduction::FixedFixed, ..SceneConfig::default() };
    bad(SceneConfig { modes: "55,12".into(), ..ff.clone() }, "more modes than interior DOF");
    bad(SceneConfig { modes: "3,12,4".into(), ..ff.clone() }, "a count list of the wrong length");
    bad(SceneConfig { modes: "x".into(), ..ff.clone() }, "a non-number");
    bad(SceneConfig { mode_cutoff: -1.0, ..ff.clone() }, "a negative cutoff");
    bad(SceneConfig { mode_cutoff: 100.0, modes: "3".into(), ..ff.clone() }, "both modes and cutoff");
    bad(SceneConfig { reduction_per_substructure: "ff".into(), ..ff.clone() }, "a per-substructure list of the wrong length");
    // The paper's two models have 33 DOF.
    assert_eq!(Scene::new(&ff).unwrap().n_dof(), 33);
    assert_eq!(Scene::new(&SceneConfig { reduction: Reduction::FixedFree, ..SceneConfig::default() }).unwrap().n_dof(), 33);
    // A mixed model: inner full, outer fixed-free with 12 modes.
    let mixed = Scene::new(&SceneConfig { reduction_per_substructure: "full,fr".into(), ..SceneConfig::default() }).unwrap();
    assert_eq!(mixed.n_dof(), 66 + 18);
}

/// Deviation of a reduced model from the full one over 12 ≤ t ≤ 30 s: max |reduced − full| / max |full|
/// for tip x̄1 and root F1 (a pointwise ratio is 0/0 near t = 10 s, where the x̄1 load starts).
fn deviation(reduction: Reduction) -> (f64, f64) {
    // Frames updated every step, as in Section 5.
    let base = SceneConfig::full_fe();
    let mut a = Scene::new(&base).unwrap();
    let mut b = Scene::new(&SceneConfig { reduction, ..base.clone() }).unwrap();
    assert_eq!(b.n_dof(), 33);
    let (mut tip, mut f1) = (vec![], vec![]);
    for _ in 0..1500 {
        a.advance(0.02, &Inputs::default()).unwrap();
        b.advance(0.02, &Inputs::default()).unwrap();
        let (oa, ob) = (a.outputs(), b.outputs());
        tip.push((oa.time, oa.tip[0], ob.tip[0]));
        f1.push((oa.time, oa.root_force[0], ob.root_force[0]));
    }
    let dev = |v: &[(f64, f64, f64)]| {
        let scale = v.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        v.iter().filter(|p| p.0 >= 12.0).map(|p| (p.1 - p.2).abs()).fold(0.0, f64::max) / scale
    };
    (dev(&tip), dev(&f1))
}

#[test]
fn the_papers_two_reduced_models_on_the_section5_scene() {
    // Paper, Section 5.2: fixed-fixed modes give a response "very close to the full FE model"; with
    // fixed-free modes "the size of the response is notably changed".
    let (ff_tip, ff_f1) = deviation(Reduction::FixedFixed);
    let (fr_tip, fr_f1) = deviation(Reduction::FixedFree);
    eprintln!("deviation from the full model over 12-30 s: fixed-fixed tip {ff_tip:.2e}, F1 {ff_f1:.2e}; fixed-free tip {fr_tip:.2e}, F1 {fr_f1:.2e}");
    assert!(ff_tip < 0.02 && ff_f1 < 0.02, "fixed-fixed deviates by {ff_tip} (tip), {ff_f1} (F1)");
    assert!(fr_tip >= 3.0 * ff_tip && fr_f1 >= 3.0 * ff_f1, "fixed-free {fr_tip}, {fr_f1} against fixed-fixed {ff_tip}, {ff_f1}");
}

#[test]
fn projection_back_is_exact_in_the_span_and_at_the_joined_nodes() {
    // w = P y: exact for y = A w; for any y it reproduces y at the joined nodes (so that a frame
    // update does not open the constraints) and is M-orthogonal among the w that do.
    let fe = inner_fe();
    let m = fe.mass.to_dense();
    for iface in [Interface::FixedFixed, Interface::FixedFree] {
        let b = cms::basis(&fe, &spec(iface, ModeSelection::Count(9)), false).unwrap();
        let (nf, nr) = (b.a.nrows(), b.a.ncols());
        let joined = cms::joined_dofs(nf / 6, false);
        let w0: Vec<f64> = (0..nr).map(|j| ((j * 7 + 3) % 11) as f64 * 1e-3 - 5e-3).collect();
        let y = Mat::from_fn(nf, 1, |i, _| (0..nr).map(|j| b.a[(i, j)] * w0[j]).sum::<f64>());
        let w = &b.projector * &y;
        for j in 0..nr {
            assert!((w[(j, 0)] - w0[j]).abs() < 1e-12, "{iface:?}: in-span y not recovered: w[{j}] = {} against {}", w[(j, 0)], w0[j]);
        }
        // A field outside the span: a smooth, non-polynomial one.
        let y = Mat::from_fn(nf, 1, |i, _| ((i as f64) * 0.37).sin() * 1e-2);
        let w = &b.projector * &y;
        let r = &y - &b.a * &w;
        for &i in &joined {
            assert!(r[(i, 0)].abs() < 1e-12, "{iface:?}: joined DOF {i} moved by {}", r[(i, 0)]);
        }
        // Optimality: r is M-orthogonal to every A δw that leaves the joined DOF unchanged. Such δw
        // are the modal coordinates for fixed-fixed; for fixed-free, A δw with (A δw)_E = 0.
        let mr = &m * &r;
        let g = b.a.transpose() * &mr; // Aᵀ M r, must lie in the row space of A_E
        let ae = Mat::from_fn(joined.len(), nr, |i, j| b.a[(joined[i], j)]);
        // Least-squares fit g ≈ A_Eᵀ μ; the remainder must vanish.
        let mu = (&ae * ae.transpose()).partial_piv_lu().solve(&(&ae * &g));
        let rem = &g - ae.transpose() * &mu;
        let scale = g.norm_l2().max(1e-30);
        assert!(rem.norm_l2() / scale < 1e-9, "{iface:?}: not M-orthogonal: {}", rem.norm_l2() / scale);
    }
}

#[test]
fn reduced_moments_are_the_fe_moments_of_the_recovered_state() {
    // The outputs' mass integrals of a reduced body (projected matrices, dense kernels) against the
    // FE body's (banded kernels) at y = A w, ẏ = A ẇ: the projection is exact for a state in the span.
    let fe = inner_fe();
    for (iface, modes) in [(Interface::FixedFixed, 3), (Interface::FixedFree, 9)] {
        let b = cms::basis(&fe, &spec(iface, ModeSelection::Count(modes)), false).unwrap();
        let a = b.a.clone();
        let red = cms::reduce(&fe, b);
        let w: Vec<f64> = (0..red.n).map(|j| 0.02 * ((j * 7 % 11) as f64 - 5.0)).collect();
        let wd: Vec<f64> = (0..red.n).map(|j| 0.3 * ((j * 5 % 13) as f64 - 6.0)).collect();
        let (y, yd) = (red.to_fe(&w), red.to_fe(&wd));
        assert_eq!(y.len(), a.nrows());
        let (mr, mf) = (red.moments(&w, &wd), fe.moments(&y, &yd));
        let close = |what: &str, r: &[f64], f: &[f64]| {
            let scale = f.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(1e-300);
            for (x, z) in r.iter().zip(f) {
                assert!((x - z).abs() <= 1e-10 * scale, "{iface:?} {what}: reduced {r:?} against FE {f:?}");
            }
        };
        close("mx", mr.mx.as_slice(), mf.mx.as_slice());
        close("mud", mr.mud.as_slice(), mf.mud.as_slice());
        close("svy", mr.svy.as_slice(), mf.svy.as_slice());
        close("svyd", mr.svyd.as_slice(), mf.svyd.as_slice());
        close("q", mr.q.as_slice(), mf.q.as_slice());
        close("c", &mr.c, &mf.c);
        close("tors_yd and m_yd_yd", &[mr.tors_yd, mr.m_yd_yd], &[mf.tors_yd, mf.m_yd_yd]);
    }
}

/// A reduced body's frame-dependent C and K, stored transposed and read by columns (`BodyMatrices`),
/// against the FE body's, row by row: C and K entry by entry against Aᵀ C A and Aᵀ K A, and
/// M ÿ + C ẏ + K y against Aᵀ (M A ÿ + C A ẏ + K A y), exact for a state in the span. The frame spins
/// and accelerates about all three axes, so that every antisymmetric term (G, Ġ) counts.
#[test]
fn reduced_products_read_by_columns_are_the_projected_fe_products() {
    let fe = inner_fe();
    let frame = Frame { omega: Vector3::new(1.6, 0.05, -0.03), alpha: Vector3::new(0.2, -0.1, 0.05), ..Frame::at_rest(Vector3::zeros(), Matrix3::identity()) };
    for (iface, modes) in [(Interface::FixedFixed, 3), (Interface::FixedFree, 9)] {
        let b = cms::basis(&fe, &spec(iface, ModeSelection::Count(modes)), false).unwrap();
        let a = b.a.clone();
        let red = cms::reduce(&fe, b);
        let (mut mr, mut mf) = (BodyMatrices::new(&red), BodyMatrices::new(&fe));
        assert!(mr.reads_by_columns() && !mf.reads_by_columns(), "{iface:?}");
        mr.form(&red, &frame, true);
        mf.form(&fe, &frame, true);
        let dense = |m: &BodyMatrices, n: usize, c: bool| {
            let mut d = Mat::<f64>::zeros(n, n);
            let mut put = |i: usize, j: usize, v: f64| d[(i, j)] = v;
            if c { m.for_each_c(&mut put) } else { m.for_each_k(&mut put) }
            d
        };
        for (what, c) in [("C", true), ("K", false)] {
            let (got, want) = (dense(&mr, red.n, c), a.transpose() * dense(&mf, fe.n, c) * &a);
            let scale = (0..red.n).flat_map(|i| (0..red.n).map(move |j| (i, j))).fold(0.0_f64, |m, (i, j)| m.max(want[(i, j)].abs()));
            for i in 0..red.n {
                for j in 0..red.n {
                    assert!((got[(i, j)] - want[(i, j)]).abs() <= 1e-10 * scale, "{iface:?} {what}[{i}, {j}] = {} against {}", got[(i, j)], want[(i, j)]);
                }
            }
        }
        let w: [Vec<f64>; 3] = std::array::from_fn(|c| (0..red.n).map(|j| 0.02 * (((j * 7 + 3 * c) % 11) as f64 - 5.0)).collect());
        let y: [Vec<f64>; 3] = std::array::from_fn(|c| red.to_fe(&w[c]));
        let mut rr = vec![0.5; red.n];
        mr.sub_products(&red, (&w[0], &w[1], &w[2]), &mut rr);
        let mut rf = vec![0.0; fe.n];
        mf.sub_products(&fe, (&y[0], &y[1], &y[2]), &mut rf);
        let want: Vec<f64> = (0..red.n).map(|j| 0.5 + (0..fe.n).map(|i| a[(i, j)] * rf[i]).sum::<f64>()).collect();
        let scale = want.iter().fold(0.0_f64, |m, v| m.max((v - 0.5).abs()));
        for (j, (g, w)) in rr.iter().zip(&want).enumerate() {
            assert!((g - w).abs() <= 1e-10 * scale, "{iface:?} row {j}: {g} against {w}");
        }
    }
}

/// The frame update's projection back from the nodes, w = P y (`NodalRoute::project`), against the
/// full product with P, for both interfaces: the boundary coordinates that P holds at the joined
/// nodes (all twelve of the fixed-fixed body, the six inboard ones of the fixed-free body) are read
/// from the nodal values, the rest multiplied out.
#[test]
fn nodal_projection_reads_the_joined_boundary_coordinates() {
    let fe = inner_fe();
    let node_s3: Vec<f64> = (0..fe.mesh.nodes()).map(|j| fe.mesh.node_s3(j)).collect();
    for (iface, modes, selected) in [(Interface::FixedFixed, 3, 12), (Interface::FixedFree, 9, 6)] {
        let b = cms::basis(&fe, &spec(iface, ModeSelection::Count(modes)), false).unwrap();
        let route = cms::nodal::NodalRoute::new(&b, &node_s3);
        assert_eq!(route.selected(), selected, "{iface:?}");
        let nf = fe.n;
        let ld = route.a.ld();
        let o: [Vec<f64>; 2] = std::array::from_fn(|c| (0..ld).map(|i| if i < nf { ((i * 7 + 5 * c) % 17) as f64 * 0.1 - 0.8 } else { 0.0 }).collect());
        let (mut x0, mut x1) = (vec![f64::NAN; b.a.ncols()], vec![f64::NAN; b.a.ncols()]);
        let mut work = vec![f64::NAN; route.work_len(2)];
        route.project([&o[0], &o[1]], [&mut x0, &mut x1], &mut work);
        for (c, x) in [&x0, &x1].into_iter().enumerate() {
            let want: Vec<f64> = (0..b.a.ncols()).map(|r| (0..nf).map(|i| b.projector[(r, i)] * o[c][i]).sum()).collect();
            let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (r, (g, w)) in x.iter().zip(&want).enumerate() {
                assert!((g - w).abs() <= 1e-11 * scale, "{iface:?} column {c}, w[{r}] = {g} against {w}");
            }
        }
    }
}
