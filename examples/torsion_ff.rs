//! Diagnostics of fixed-free bases that cannot move their outboard node B freely (README, "Fixed-free
//! bases that cannot move node B freely"): `skip_torsion_modes` or fewer than six inner modes.
//!
//! `cargo run --release --example torsion_ff -- COMMAND [key=value ...]`
//! - `modes [interface=ff]`: each fixed-interface mode of both substructures of the Section 5 blade
//!   (fixed-free unless ff), its circular frequency, its index among the skip_torsion_modes
//!   candidates ("-": a torsion mode) and its modal mass per DOF type;
//! - `proj [skip=0] [interface=ff]`: the inner substructure's projector for several mode counts:
//!   max |P A − I|, max |P|, and what a twist of 1e-6 rad at node B alone projects to;
//! - `sv`: the singular values of node B's rows of the kept modes (columns normalized, displacement
//!   rows unweighted and weighted by 1/L), with and without skip_torsion_modes;
//! - `run [modes=20,7] [skip=0] [reduction=2] [dt=] [alpha=] [t_end=30] [every=25]`: the Section 5
//!   scene (skip_torsion_modes on unless skip=0) with its outputs, and on failure the last 15 steps,
//!   the coordinates and the multipliers;
//! - `cmp [dt=0.02] [substructures=2] [elements=10] reduction:modes:skip ...` (e.g. `2:20,7:1`,
//!   `2:auto0.01:1`): RMS errors of tip x̄1 and root F1 over 10-30 s against the full FE model with the
//!   same mesh, Δt and α, the energy balance and the largest constraint residual.

use flexblade::cms::{interior_modes, Interface, ModeSelection, ReductionSpec};
use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cmd = args.first().map(String::as_str).unwrap_or("modes");
    let kv = |k: &str| args.iter().find_map(|a| a.strip_prefix(&format!("{k}=")).map(str::to_string));
    match cmd {
        "modes" => {
            let cfg = SceneConfig { reduction: Reduction::Full, ..SceneConfig::default() };
            let scene = Scene::new(&cfg).unwrap();
            let interface = if kv("interface").as_deref() == Some("ff") { Interface::FixedFixed } else { Interface::FixedFree };
            let nb = scene.system().model.bodies.len();
            for (k, b) in scene.system().model.bodies.iter().enumerate() {
                let spec = ReductionSpec { interface, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: true };
                let im = interior_modes(b, &spec, k + 1 == nb).unwrap();
                let m = b.mass.to_dense();
                println!("substructure {}: {} interior, {} candidates", k + 1, im.interior.len(), im.candidates.len());
                for j in 0..im.interior.len() {
                    // modal mass fraction per DOF type
                    let mut frac = [0.0; 6];
                    for (a, &ia) in im.interior.iter().enumerate() {
                        for (c, &ic) in im.interior.iter().enumerate() {
                            if ia % 6 == ic % 6 {
                                frac[ia % 6] += im.phi[(a, j)] * m[(ia, ic)] * im.phi[(c, j)];
                            }
                        }
                    }
                    let cand = im.candidates.iter().position(|&c| c == j);
                    println!(
                        "  {:3} {:10.3} rad/s  cand {:>4}  u1 {:.3} u2 {:.3} u3 {:.3} p1 {:.3} p2 {:.3} p3 {:.3}",
                        j,
                        im.freqs[j],
                        cand.map_or("-".to_string(), |c| c.to_string()),
                        frac[0], frac[1], frac[2], frac[3], frac[4], frac[5]
                    );
                }
            }
        }
        "run" => {
            let mut cfg = SceneConfig { reduction: Reduction::FixedFree, ..SceneConfig::default() };
            if let Some(v) = kv("reduction") {
                cfg.reduction = Reduction::from_code(v.parse().unwrap()).unwrap();
            }
            if let Some(v) = kv("modes") {
                cfg.modes = v;
            }
            if let Some(v) = kv("rps") {
                cfg.reduction_per_substructure = v;
            }
            cfg.skip_torsion_modes = kv("skip").as_deref() != Some("0");
            if let Some(v) = kv("dt") {
                cfg.dt = v.parse().unwrap();
            }
            if let Some(v) = kv("alpha") {
                cfg.alpha = v.parse().unwrap();
            }
            if let Some(v) = kv("modes_omega") {
                cfg.modes_omega = Some(v.parse().unwrap());
            }
            if let Some(v) = kv("geometric_stiffness") {
                cfg.geometric_stiffness = v != "0";
            }
            let t_end: f64 = kv("t_end").map_or(30.0, |v| v.parse().unwrap());
            let every: usize = kv("every").map_or(25, |v| v.parse().unwrap());
            let mut scene = Scene::new(&cfg).unwrap_or_else(|e| {
                eprintln!("{e}");
                std::process::exit(2)
            });
            for m in scene.take_messages() {
                println!("# {m}");
            }
            let steps = (t_end / cfg.dt).round() as usize;
            println!("t tip1 tip2 tip3 F1 Ekin Estrain Wext H1 speed resid iters updates gap");
            let mut hist: Vec<String> = Vec::new();
            for i in 1..=steps {
                let r = scene.advance(cfg.dt, &Inputs::default());
                let o = scene.outputs();
                let line = format!(
                    "{:.3} {:.6e} {:.6e} {:.6e} {:.6e} {:.6e} {:.6e} {:.6e} {:.6e} {:.6} {:.2e} {} {} {:.2e}",
                    o.time, o.tip[0], o.tip[1], o.tip[2], o.root_force[0], o.kinetic_energy, o.strain_energy, o.external_work, o.angular_momentum, o.rotor_speed, o.constraint_residual, o.newton_iterations, o.frame_updates, o.frame_gap
                );
                hist.push(line.clone());
                for m in scene.take_messages() {
                    println!("# {m}");
                }
                if let Err(e) = r {
                    println!("FAILED: {e}");
                    for l in hist.iter().rev().take(15).rev() {
                        println!("{l}");
                    }
                    let s = scene.state();
                    println!("z = {:?}", s.z.iter().map(|v| format!("{v:.3e}")).collect::<Vec<_>>());
                    println!("lam = {:?}", s.lam.iter().map(|v| format!("{v:.3e}")).collect::<Vec<_>>());
                    std::process::exit(1);
                }
                if i % every == 0 {
                    println!("{line}");
                }
            }
        }
        "proj" => {
            let cfg = SceneConfig { reduction: Reduction::Full, ..SceneConfig::default() };
            let scene = Scene::new(&cfg).unwrap();
            let b = &scene.system().model.bodies[0];
            let skip = kv("skip").as_deref() != Some("0");
            for c in [3usize, 9, 10, 15, 20, 30, 42, 50] {
                let interface = if kv("interface").as_deref() == Some("ff") { Interface::FixedFixed } else { Interface::FixedFree };
                let spec = ReductionSpec { interface, modes: ModeSelection::Count(c), omega_n: 1.6, geometric_stiffness: true, skip_torsion: skip };
                let basis = match flexblade::cms::basis(b, &spec, false) { Ok(x) => x, Err(e) => { println!("{c}: {e}"); continue; } };
                let (a, p) = (&basis.a, &basis.projector);
                let pa = p * a;
                let mut err: f64 = 0.0;
                for i in 0..pa.nrows() { for j in 0..pa.ncols() { err = err.max((pa[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs()); } }
                let pmax = p.col_iter().flat_map(|c| c.iter().copied().collect::<Vec<_>>()).fold(0.0f64, |m, v| m.max(v.abs()));
                // largest |φ3| entry of the kept modes at node B and elsewhere
                let n = a.nrows();
                let nb = basis.boundary.len();
                let mut phi3: f64 = 0.0;
                for j in nb..a.ncols() { for i in (5..n).step_by(6) { phi3 = phi3.max(a[(i, j)].abs()); } }
                // A φ3 field (twist at node B only): what the projection gives at the joined nodes
                let mut y = vec![0.0; n];
                y[n - 1] = 1e-6;
                let w: Vec<f64> = (0..p.nrows()).map(|i| (0..n).map(|k| p[(i, k)] * y[k]).sum()).collect();
                let ay: Vec<f64> = (0..n).map(|i| (0..a.ncols()).map(|k| a[(i, k)] * w[k]).sum()).collect();
                let wmax = w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let aymax = ay.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                println!("{c:3} modes: |PA - I| {err:.2e}, max|P| {pmax:.2e}, max|phi3| of kept modes {phi3:.2e}; twist 1e-6 at B -> max|w| {wmax:.2e}, max|A w| {aymax:.2e}, A w at A,B phi3: {:.2e} {:.2e}", ay[5], ay[n-1]);
            }
        }
        "sv" => {
            let cfg = SceneConfig { reduction: Reduction::Full, ..SceneConfig::default() };
            let scene = Scene::new(&cfg).unwrap();
            let b = &scene.system().model.bodies[0];
            for skip in [false, true] {
                for c in [3usize, 6, 7, 8, 9, 10, 20, 42, 50] {
                    let spec = ReductionSpec { interface: Interface::FixedFree, modes: ModeSelection::Count(c), omega_n: 1.6, geometric_stiffness: true, skip_torsion: skip };
                    let Ok(basis) = flexblade::cms::basis(b, &spec, false) else { continue };
                    let a = &basis.a;
                    let n = a.nrows();
                    for weight in [1.0, 1.0 / b.length] {
                        let mut phi = faer::Mat::from_fn(6, a.ncols() - 6, |i, j| a[(n - 6 + i, 6 + j)] * if i < 3 { weight } else { 1.0 });
                        for j in 0..phi.ncols() {
                            let nn = phi.col(j).norm_l2();
                            if nn > 0.0 { for i in 0..6 { phi[(i, j)] /= nn; } }
                        }
                        let s = phi.singular_values().unwrap();
                        println!("skip {skip} {c:2} modes, weight {weight:.3}: {:?}", s.iter().map(|v| format!("{:.1e}", v)).collect::<Vec<_>>());
                    }
                }
            }
        }
        "cmp" => {
            // Tip x̄1 and root F1 over 10-30 s against the full FE model (same mesh, Δt, α), the
            // energy balance and the largest constraint residual, for each model given as
            // reduction:modes:skip (e.g. 2:20,7:1); "auto0.01" as modes is auto with that tolerance.
            let dt: f64 = kv("dt").map_or(0.02, |v| v.parse().unwrap());
            // (tip x̄1, root F1 over 10-30 s, energy balance / largest energy, largest residual, largest energy, DOF)
            type Run = (Vec<f64>, Vec<f64>, f64, f64, f64, usize);
            let run = |cfg: &SceneConfig| -> Result<Run, String> {
                let mut s = Scene::new(cfg).map_err(|e| e.to_string())?;
                let (mut tip, mut f1, mut bal, mut emax, mut res) = (vec![], vec![], 0.0f64, 0.0f64, 0.0f64);
                let o0 = s.outputs();
                let e0 = o0.kinetic_energy + o0.strain_energy;
                let steps = (30.0 / cfg.dt).round() as usize;
                for _ in 0..steps {
                    s.advance(cfg.dt, &Inputs::default()).map_err(|e| e.to_string())?;
                    let o = s.outputs();
                    let e = o.kinetic_energy + o.strain_energy;
                    emax = emax.max(e);
                    bal = bal.max((e - e0 - o.external_work + o.damping_work).abs());
                    res = res.max(o.constraint_residual);
                    if s.time() >= 10.0 - 1e-9 {
                        tip.push(o.tip[0]);
                        f1.push(o.root_force[0]);
                    }
                }
                Ok((tip, f1, bal / emax, res, emax, s.n_dof()))
            };
            let rms = |x: &[f64], r: &[f64]| {
                let se: f64 = x.iter().zip(r).map(|(a, b)| (a - b).powi(2)).sum();
                let sr: f64 = r.iter().map(|b| b * b).sum();
                (se / sr).sqrt()
            };
            let substructures: usize = kv("substructures").map_or(2, |v| v.parse().unwrap());
            let elements: usize = kv("elements").map_or(10, |v| v.parse().unwrap());
            let full = run(&SceneConfig { dt, substructures, elements, ..SceneConfig::full_fe() }).unwrap();
            println!("full: energy balance {:.2e}, residual {:.2e}", full.2, full.3);
            for spec in args.iter().skip(1).filter(|a| a.contains(':')) {
                let p: Vec<&str> = spec.split(':').collect();
                let mut cfg = SceneConfig { dt, substructures, elements, reduction: Reduction::from_code(p[0].parse().unwrap()).unwrap(), skip_torsion_modes: p.get(2) == Some(&"1"), ..SceneConfig::default() };
                if let Some(t) = p[1].strip_prefix("auto") {
                    cfg.modes = "auto".into();
                    cfg.tolerance = t.parse().unwrap();
                } else {
                    cfg.modes = p[1].into();
                }
                let kept: Vec<usize> = Scene::new(&cfg).map(|s| s.system().model.bodies.iter().map(|b| b.basis.as_ref().map_or(0, |b| b.kept.len())).collect()).unwrap_or_default();
                match run(&cfg) {
                    Ok(r) => println!("{spec:>16} {kept:?}: {} DOF, tip x1 {:.2e}, F1 {:.2e}, energy balance {:.2e}, residual {:.2e}", r.5, rms(&r.0, &full.0), rms(&r.1, &full.1), r.2, r.3),
                    Err(e) => println!("{spec:>16} {kept:?}: {e}"),
                }
            }
        }
        _ => panic!("unknown command {cmd}"),
    }
}
