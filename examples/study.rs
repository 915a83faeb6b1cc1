//! The study (issue 5, sections 1-3 and 5): speed against accuracy (with the auto models), the stability map and scaling. Runs
//! every configuration in process through the pure solver and writes CSVs into `out/study/`;
//! `examples/study.py` draws them and `examples/study.sh` does both.
//!
//! `cargo run --release --example study -- [key=value ...]`
//! Keys (defaults in brackets):
//! - `sections=pareto,auto,stability,scaling` which sections to run [all four]; `auto` is the
//!   `modes = "auto"` models of issue 5, section 5 (auto.csv, drawn on the Pareto chart and in auto.png)
//! - `out=out/study` output directory
//! - `repeats=3` timing repeats (the median is reported)
//! - `threads=2` worker threads of the stability map (timings always run on one thread, alone)
//! - `frame_update_tol=0`, `update_frames=1`, `newton_tol=1e-8`, `max_iterations=30`: applied to every
//!   configuration (the scene's defaults), so that the study can be rerun for another frame policy
//! - `ref_dt=0.0025` the reference step (its halving, ref_dt/2, is run to show it converged)
//! - `speed_factor=2` the higher-rotor-speed variant scales P0 and Omega_n by this
//!
//! pareto.csv also has the reduction error err_red_tip1, err_red_F1 (issue 5, section 5): the same RMS
//! error, but against the full FE model with the same mesh, substructures, Δt and α (0 for a full FE
//! configuration), so that only the reduction error is measured; empty when that model fails. Its
//! last two columns, `integrator` (newmark, generalized-alpha) and `rho_inf` (generalized-α only), mark
//! the generalized-α points (issue 18, ρ∞ = 0.852), whose reduction error is against the full FE model
//! with the same integrator. `iterations_per_step`: Newton iterations per step of the first repeat
//! (frame updates included), a cost measure that the machine's load does not change.
//!
//! stability.csv is the map over Newmark's α and Δt; stability_ga.csv (issue 18) the same Δt grid over
//! generalized-α's ρ∞ (columns `integrator`, `rho_inf` in place of `alpha`) for the full FE and the
//! fixed-fixed 3+12 model, on the baseline scene and at the higher rotor speed.
//!
//! Definitions (the issue's): error = RMS over 10-30 s of (x − x_ref) / RMS of x_ref, for the tip's
//! fixed-frame x̄1 and the root force F1, x_ref being the full FE model on the scene's mesh (2 × 10
//! elements) at `ref_dt`, linearly interpolated to the run's step times. A run fails when a step
//! returns an error (Newton not converged within max_iterations, non-finite state, frame updates not
//! converged), when the energy balance |E_kin + E_strain − E_0 − W_ext + W_damp| exceeds 5 % of the
//! run's largest E_kin + E_strain, when the constraint residual exceeds 1e-6 of the blade length, or
//! when the frame gap exceeds 5 % of the substructure length; it is inaccurate when it does not fail
//! and an error exceeds 5 %.

use flexblade::scene::{Inputs, Integrator, Reduction, Scene, SceneConfig};
use std::fmt::Write as _;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

const T_END: f64 = 30.0;
const WINDOW: (f64, f64) = (10.0, 30.0);
const ENERGY_TOL: f64 = 0.05;
const DRIFT_TOL: f64 = 1e-6;
const GAP_TOL: f64 = 0.05;
const ACCURACY_TOL: f64 = 0.05;

/// CPU time of the calling thread, s (on an idle core the same as the wall time; on this shared machine
/// it is not inflated by other processes).
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes into the timespec it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// One run of a scene: the recorded outputs and the run's failure measures.
#[derive(Debug, Clone, Default)]
struct Run {
    t: Vec<f64>,
    tip1: Vec<f64>,
    f1: Vec<f64>,
    wall: f64,
    cpu: f64,
    /// A step error: (time of the failed step, reason).
    step_error: Option<(f64, String)>,
    /// max |E_kin + E_strain − E_0 − W_ext + W_damp| over the run, J.
    energy_imbalance: f64,
    /// max E_kin + E_strain over the run, J.
    energy_max: f64,
    /// max constraint residual, m.
    drift: f64,
    /// max frame gap, m.
    gap: f64,
    iterations: usize,
    steps: usize,
    length: f64,
    substructure_length: f64,
    n_dof: usize,
}

impl Run {
    fn energy_rel(&self) -> f64 {
        self.energy_imbalance / self.energy_max.max(f64::MIN_POSITIVE)
    }
    fn drift_rel(&self) -> f64 {
        self.drift / self.length
    }
    fn gap_rel(&self) -> f64 {
        self.gap / self.substructure_length
    }
    /// The first failure criterion met, as (code, reason); None when the run passes all four.
    fn failure(&self) -> Option<(&'static str, String)> {
        if let Some((t, e)) = &self.step_error {
            let code = if e.contains("Newton did not converge") {
                "newton"
            } else if e.contains("non-finite") {
                "diverged"
            } else if e.contains("frame updates") {
                "frames"
            } else {
                "step"
            };
            return Some((code, format!("t = {t:.3} s: {e}")));
        }
        if self.energy_rel() > ENERGY_TOL {
            return Some(("energy", format!("energy balance off by {:.1} % of the largest energy", 100.0 * self.energy_rel())));
        }
        if self.drift_rel() > DRIFT_TOL {
            return Some(("drift", format!("constraint residual {:.2e} of the blade length", self.drift_rel())));
        }
        if self.gap_rel() > GAP_TOL {
            return Some(("gap", format!("frame gap {:.1} % of the substructure length", 100.0 * self.gap_rel())));
        }
        None
    }
}

/// Runs `cfg` for `t_end` seconds in steps of `cfg.dt`, computing the outputs after every step as the
/// FMU does. Err only when the scene cannot be built; a failed step ends the run and is recorded.
fn simulate(cfg: &SceneConfig, t_end: f64) -> Result<Run, String> {
    let mut s = Scene::new(cfg).map_err(|e| e.to_string())?;
    let steps = (t_end / cfg.dt).round() as usize;
    let length = s.blade().length();
    let mut r = Run {
        length,
        substructure_length: length / cfg.substructures as f64,
        n_dof: s.n_dof(),
        t: Vec::with_capacity(steps + 1),
        tip1: Vec::with_capacity(steps + 1),
        f1: Vec::with_capacity(steps + 1),
        ..Run::default()
    };
    let o = s.outputs();
    let e0 = o.kinetic_energy + o.strain_energy;
    let record = |r: &mut Run, o: &flexblade::scene::Outputs| {
        r.t.push(o.time);
        r.tip1.push(o.tip[0]);
        r.f1.push(o.root_force[0]);
        let e = o.kinetic_energy + o.strain_energy;
        r.energy_max = r.energy_max.max(e);
        r.energy_imbalance = r.energy_imbalance.max((e - e0 - o.external_work + o.damping_work).abs());
        r.drift = r.drift.max(o.constraint_residual);
        r.gap = r.gap.max(o.frame_gap);
        r.iterations += o.newton_iterations;
    };
    record(&mut r, &o);
    r.iterations = 0;
    let started = Instant::now();
    let cpu0 = thread_cpu();
    for _ in 0..steps {
        if let Err(e) = s.advance(cfg.dt, &Inputs::default()) {
            let t = match &e {
                flexblade::SolverError::Step { time, .. } => *time,
                _ => s.time() + cfg.dt,
            };
            r.step_error = Some((t, e.to_string()));
            break;
        }
        let o = s.outputs();
        record(&mut r, &o);
        r.steps += 1;
    }
    r.wall = started.elapsed().as_secs_f64();
    r.cpu = thread_cpu() - cpu0;
    Ok(r)
}

/// RMS over the window of (x − x_ref) divided by the RMS of x_ref, x_ref interpolated linearly to the
/// run's times. NaN when the run does not cover the window.
fn rms_error(t: &[f64], x: &[f64], tr: &[f64], xr: &[f64]) -> f64 {
    if t.last().is_none_or(|&l| l < WINDOW.1 - 1e-9) {
        return f64::NAN;
    }
    let (mut se, mut sr, mut n) = (0.0, 0.0, 0usize);
    let mut j = 0;
    for (&ti, &xi) in t.iter().zip(x) {
        if ti < WINDOW.0 - 1e-9 {
            continue;
        }
        while j + 2 < tr.len() && tr[j + 1] < ti {
            j += 1;
        }
        let w = ((ti - tr[j]) / (tr[j + 1] - tr[j])).clamp(0.0, 1.0);
        let xref = xr[j] + w * (xr[j + 1] - xr[j]);
        se += (xi - xref).powi(2);
        sr += xref * xref;
        n += 1;
    }
    if n == 0 { f64::NAN } else { (se / sr).sqrt() }
}

/// RMS of x over the window.
fn rms(t: &[f64], x: &[f64]) -> f64 {
    let v: Vec<f64> = t.iter().zip(x).filter(|(t, _)| **t >= WINDOW.0 - 1e-9).map(|(_, x)| x * x).collect();
    (v.iter().sum::<f64>() / v.len() as f64).sqrt()
}

struct Reference {
    t: Vec<f64>,
    tip1: Vec<f64>,
    f1: Vec<f64>,
}

impl Reference {
    fn of(r: &Run) -> Reference {
        Reference { t: r.t.clone(), tip1: r.tip1.clone(), f1: r.f1.clone() }
    }
    fn errors(&self, r: &Run) -> (f64, f64) {
        (rms_error(&r.t, &r.tip1, &self.t, &self.tip1), rms_error(&r.t, &r.f1, &self.t, &self.f1))
    }
}

/// The study-wide settings.
#[derive(Clone)]
struct Opts {
    out: std::path::PathBuf,
    repeats: usize,
    threads: usize,
    base: SceneConfig,
    ref_dt: f64,
    speed_factor: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn num(x: f64) -> String {
    if x.is_finite() { format!("{x:.6e}") } else { String::new() }
}

fn csv_text(s: &str) -> String {
    format!("\"{}\"", s.replace('"', "'"))
}

fn write(opts: &Opts, name: &str, text: &str) {
    let p = opts.out.join(name);
    std::fs::write(&p, text).unwrap_or_else(|e| panic!("cannot write {}: {e}", p.display()));
    eprintln!("wrote {}", p.display());
}

fn reduced(base: &SceneConfig, red: Reduction, modes: &str) -> SceneConfig {
    SceneConfig { reduction: red, modes: modes.to_string(), ..base.clone() }
}

/// The reference run (full FE, the scene's mesh, `ref_dt`) of a base configuration.
fn reference_run(base: &SceneConfig, dt: f64) -> Run {
    let cfg = SceneConfig { reduction: Reduction::Full, substructures: 2, elements: 10, dt, ..base.clone() };
    let r = simulate(&cfg, T_END).expect("reference scene");
    if let Some((t, e)) = &r.step_error {
        panic!("the reference run (dt = {dt}) failed at t = {t}: {e}");
    }
    r
}

// ---------------------------------------------------------------- section 1: speed against accuracy

/// ρ∞ of the generalized-α points of the Pareto chart: damps the highest frequencies as Newmark at
/// α = 0.08 does.
const GA_PARETO_RHO_INF: f64 = 0.852;

fn pareto(opts: &Opts) -> Reference {
    let base = &opts.base;
    // The reference and its convergence in Δt: the ladder from 0.04 s down to ref_dt / 2.
    let mut ladder = vec![0.04, 0.02, 0.01, 0.005];
    let mut d = 0.005;
    while d > opts.ref_dt * 0.51 {
        d *= 0.5;
        ladder.push(d);
    }
    eprintln!("pareto: Δt ladder {ladder:?}");
    let iref = ladder.iter().position(|&d| (d - opts.ref_dt).abs() < 1e-12).expect("ref_dt must be 0.005 / 2^k");
    // Only the reference and its halving must complete; the coarse steps may fail (recorded).
    let runs: Vec<Run> = ladder
        .iter()
        .enumerate()
        .map(|(k, &dt)| if k >= iref { reference_run(base, dt) } else { simulate(&SceneConfig { reduction: Reduction::Full, substructures: 2, elements: 10, dt, ..base.clone() }, T_END).unwrap() })
        .collect();
    let reference = Reference::of(&runs[iref]);
    let mut text = String::from("dt,rms_tip1,rms_F1,rms_change_tip1,rms_change_F1,diff_to_half_tip1,diff_to_half_F1,is_reference,failure\n");
    for (k, (dt, r)) in ladder.iter().zip(&runs).enumerate() {
        let failure = r.failure().map_or(String::new(), |f| f.1);
        let (rt, rf) = if r.step_error.is_some() { (f64::NAN, f64::NAN) } else { (rms(&r.t, &r.tip1), rms(&r.t, &r.f1)) };
        let (ct, cf, dtip, df) = match runs.get(k + 1) {
            Some(h) if r.step_error.is_none() && h.step_error.is_none() => {
                let (ht, hf) = (rms(&h.t, &h.tip1), rms(&h.t, &h.f1));
                let e = Reference::of(h).errors(r);
                ((rt - ht).abs() / ht, (rf - hf).abs() / hf, e.0, e.1)
            }
            _ => (f64::NAN, f64::NAN, f64::NAN, f64::NAN),
        };
        eprintln!("dt = {dt}: RMS tip1 {rt:.6e}, F1 {rf:.6e}; halving changes them by {ct:.2e}, {cf:.2e} {failure}");
        writeln!(text, "{dt},{},{},{},{},{},{},{},{}", num(rt), num(rf), num(ct), num(cf), num(dtip), num(df), (k == iref) as u8, csv_text(&failure)).unwrap();
    }
    write(opts, "dt_convergence.csv", &text);

    // The configurations, on the scene's mesh (20 elements along the blade).
    let mut cases: Vec<(&str, String, SceneConfig)> = Vec::new();
    for dt in [0.04, 0.02, 0.01, 0.005] {
        cases.push(("full FE", format!("dt={dt}"), SceneConfig { reduction: Reduction::Full, dt, ..base.clone() }));
    }
    for (family, red) in [("fixed-fixed", Reduction::FixedFixed), ("fixed-free", Reduction::FixedFree)] {
        for n1 in [1, 2, 3, 4, 6, 9, 12] {
            for n2 in [3, 6, 9, 12, 18, 24] {
                cases.push((family, format!("{n1}+{n2}"), reduced(base, red, &format!("{n1},{n2}"))));
            }
        }
    }
    for dt in [0.04, 0.01] {
        cases.push(("fixed-fixed", format!("3+12 dt={dt}"), SceneConfig { dt, ..reduced(base, Reduction::FixedFixed, "3,12") }));
        cases.push(("fixed-free", format!("9+12 dt={dt}"), SceneConfig { dt, ..reduced(base, Reduction::FixedFree, "9,12") }));
    }
    let four = SceneConfig { substructures: 4, elements: 5, ..base.clone() };
    cases.push(("4 x 5 full FE", "dt=0.02".into(), SceneConfig { reduction: Reduction::Full, ..four.clone() }));
    for m in [2, 3, 4, 6, 9] {
        cases.push(("4 x 5 fixed-fixed", format!("{m} each"), reduced(&four, Reduction::FixedFixed, &m.to_string())));
        cases.push(("4 x 5 fixed-free", format!("{m} each"), reduced(&four, Reduction::FixedFree, &m.to_string())));
    }
    // Generalized-α at ρ∞ = GA_PARETO_RHO_INF (issue 18): the full model and the paper's two reduced
    // models over the scene's dt values, and the fixed-fixed models near the Newmark front at 0.02 s.
    let ga = |c: SceneConfig| SceneConfig { integrator: Integrator::GeneralizedAlpha, rho_inf: GA_PARETO_RHO_INF, ..c };
    for dt in [0.04, 0.02, 0.01, 0.005] {
        cases.push(("full FE", format!("dt={dt} GA"), ga(SceneConfig { reduction: Reduction::Full, dt, ..base.clone() })));
    }
    for dt in [0.04, 0.02, 0.01] {
        cases.push(("fixed-fixed", format!("3+12 dt={dt} GA"), ga(SceneConfig { dt, ..reduced(base, Reduction::FixedFixed, "3,12") })));
        cases.push(("fixed-free", format!("9+12 dt={dt} GA"), ga(SceneConfig { dt, ..reduced(base, Reduction::FixedFree, "9,12") })));
    }
    for modes in ["1,3", "1,6", "2,9"] {
        cases.push(("fixed-fixed", format!("{} dt=0.02 GA", modes.replace(',', "+")), ga(reduced(base, Reduction::FixedFixed, modes))));
    }
    // The reduction error (issue 5, section 5): each configuration against the full FE model with the
    // same mesh, substructures, Δt and α (integrator and ρ∞), so that the Δt error cancels. One run per distinct key; a
    // full FE configuration is its own such model (error 0).
    let mut same_models: Vec<((usize, usize, u64, u64, u8, u64), Option<Reference>)> = Vec::new();
    let mut same_model = |cfg: &SceneConfig| -> Option<usize> {
        let key = (cfg.substructures, cfg.elements, cfg.dt.to_bits(), cfg.alpha.to_bits(), cfg.integrator as u8, cfg.rho_inf.to_bits());
        if let Some(i) = same_models.iter().position(|(k, _)| *k == key) {
            return same_models[i].1.as_ref().map(|_| i);
        }
        let full = SceneConfig { reduction: Reduction::Full, modes: base.modes.clone(), tolerance: base.tolerance, ..cfg.clone() };
        let r = simulate(&full, T_END).unwrap_or_else(|e| panic!("same-model full FE {} x {} dt = {}: {e}", cfg.substructures, cfg.elements, cfg.dt));
        let ok = r.failure().is_none();
        eprintln!("pareto: full FE {} x {}, dt = {} as the same-model reference{}", cfg.substructures, cfg.elements, cfg.dt, if ok { "" } else { " failed: reduction errors left empty" });
        same_models.push((key, ok.then(|| Reference::of(&r))));
        ok.then_some(same_models.len() - 1)
    };
    let same_index: Vec<Option<usize>> = cases.iter().map(|(_, _, cfg)| same_model(cfg)).collect();
    let mut text = String::from("family,label,dt,substructures,elements,modes,n_dof,wall_median,wall_min,wall_max,cpu_median,err_tip1,err_F1,status,reason,err_red_tip1,err_red_F1,integrator,rho_inf,iterations_per_step\n");
    for (k, (family, label, cfg)) in cases.iter().enumerate() {
        // Timings: one thread, nothing else of the study running, median of the repeats.
        let (mut walls, mut cpus) = (Vec::new(), Vec::new());
        let mut first = None;
        for _ in 0..opts.repeats {
            let r = simulate(cfg, T_END).unwrap_or_else(|e| panic!("{family} {label}: {e}"));
            walls.push(r.wall);
            cpus.push(r.cpu);
            let failed = r.failure().is_some();
            first.get_or_insert(r);
            if failed {
                break;
            }
        }
        let r = first.unwrap();
        let (et, ef) = reference.errors(&r);
        let (rt, rf) = same_index[k].and_then(|i| same_models[i].1.as_ref()).map_or((f64::NAN, f64::NAN), |s| s.errors(&r));
        let (status, reason) = match r.failure() {
            Some((code, why)) => (code.to_string(), why),
            None if et.max(ef) > ACCURACY_TOL => ("inaccurate".into(), String::new()),
            None => ("ok".into(), String::new()),
        };
        let (wmin, wmax) = (walls.iter().copied().fold(f64::INFINITY, f64::min), walls.iter().copied().fold(0.0, f64::max));
        eprintln!("pareto {k:>3}/{}: {family} {label}: {} DOF, {:.3} s, errors {et:.2e} {ef:.2e}, reduction errors {rt:.2e} {rf:.2e} {status}", cases.len(), r.n_dof, median(walls.clone()));
        writeln!(
            text,
            "{family},{label},{},{},{},{},{},{},{},{},{},{},{},{status},{},{},{},{},{:.3}",
            cfg.dt,
            cfg.substructures,
            cfg.elements,
            csv_text(&cfg.modes),
            r.n_dof,
            num(median(walls)),
            num(wmin),
            num(wmax),
            num(median(cpus)),
            num(et),
            num(ef),
            csv_text(&reason),
            num(rt),
            num(rf),
            match cfg.integrator {
                Integrator::Newmark => "newmark,".to_string(),
                Integrator::GeneralizedAlpha => format!("generalized-alpha,{}", cfg.rho_inf),
            },
            r.iterations as f64 / r.steps.max(1) as f64
        )
        .unwrap();
    }
    write(opts, "pareto.csv", &text);

    // Mesh and substructure refinement of the full model (the separate convergence panel): the
    // difference from the reference is the reference's own discretization error in space.
    let mut text = String::from("substructures,elements,n_dof,dt,err_tip1,err_F1,wall\n");
    for (nb, ne) in [(2, 10), (2, 20), (2, 40), (3, 10), (4, 10), (4, 5)] {
        let cfg = SceneConfig { reduction: Reduction::Full, substructures: nb, elements: ne, dt: 0.005, ..base.clone() };
        let r = simulate(&cfg, T_END).unwrap();
        let (et, ef) = if r.step_error.is_some() { (f64::NAN, f64::NAN) } else { reference.errors(&r) };
        eprintln!("mesh {nb} x {ne}: {et:.2e} {ef:.2e}");
        writeln!(text, "{nb},{ne},{},{},{},{},{}", r.n_dof, cfg.dt, num(et), num(ef), num(r.wall)).unwrap();
    }
    write(opts, "mesh_convergence.csv", &text);
    reference
}

// ---------------------------------------------------------------- modes = "auto" (issue 5, section 5)

/// The tolerances of the auto points.
const AUTO_TOLERANCES: [f64; 4] = [1e-1, 1e-2, 1e-3, 1e-4];

/// The fixed-fixed `modes = "auto"` models for each tolerance, timed as the Pareto cases, with their
/// errors against the Pareto chart's reference and against the full FE model with the same mesh, Δt
/// and α (the reduction error alone, which is what `tolerance` bounds). Writes auto.csv.
fn auto_modes(opts: &Opts, reference: Option<&Reference>) {
    let base = &opts.base;
    let owned;
    let reference = match reference {
        Some(r) => r,
        None => {
            owned = Reference::of(&reference_run(base, opts.ref_dt));
            &owned
        }
    };
    let same = Reference::of(&reference_run(base, base.dt));
    let mut text = String::from("family,label,tolerance,dt,substructures,elements,modes,n_dof,wall_median,cpu_median,err_tip1,err_F1,err_same_dt_tip1,err_same_dt_F1,meets_tolerance,status,reason\n");
    for tol in AUTO_TOLERANCES {
        let cfg = SceneConfig { reduction: Reduction::FixedFixed, modes: "auto".into(), tolerance: tol, ..base.clone() };
        let counts: Vec<usize> = Scene::new(&cfg).expect("auto scene").system().model.bodies.iter().map(|b| b.basis.as_ref().map_or(0, |b| b.kept.len())).collect();
        let (mut walls, mut cpus, mut first) = (Vec::new(), Vec::new(), None);
        for _ in 0..opts.repeats {
            let r = simulate(&cfg, T_END).unwrap_or_else(|e| panic!("auto {tol:e}: {e}"));
            walls.push(r.wall);
            cpus.push(r.cpu);
            first.get_or_insert(r);
        }
        let r = first.unwrap();
        let (et, ef) = reference.errors(&r);
        let (st, sf) = same.errors(&r);
        let (status, reason) = match r.failure() {
            Some((code, why)) => (code.to_string(), why),
            None if et.max(ef) > ACCURACY_TOL => ("inaccurate".into(), String::new()),
            None => ("ok".into(), String::new()),
        };
        let label = format!("tol={tol:e} ({})", counts.iter().map(|c| c.to_string()).collect::<Vec<_>>().join("+"));
        eprintln!("auto {label}: {} DOF, {:.3} s, errors {et:.2e} {ef:.2e}, against the same-dt full model {st:.2e} {sf:.2e} {status}", r.n_dof, median(cpus.clone()));
        writeln!(
            text,
            "fixed-fixed auto,{label},{tol:e},{},{},{},{},{},{},{},{},{},{},{},{},{status},{}",
            cfg.dt,
            cfg.substructures,
            cfg.elements,
            csv_text(&counts.iter().map(|c| c.to_string()).collect::<Vec<_>>().join(",")),
            r.n_dof,
            num(median(walls)),
            num(median(cpus)),
            num(et),
            num(ef),
            num(st),
            num(sf),
            (st.max(sf) <= tol) as u8,
            csv_text(&reason)
        )
        .unwrap();
    }
    write(opts, "auto.csv", &text);
}

// ---------------------------------------------------------------- section 2: stability map

/// Generalized-α's ρ∞ on the vertical axis of the generalized-α stability panels (stability_ga.csv).
const GA_RHO_INF: [f64; 9] = [0.0, 0.25, 0.5, 0.7, 0.8, 0.852, 0.9, 0.95, 1.0];

fn stability(opts: &Opts, reference: Option<Reference>) {
    let base = &opts.base;
    let reference = reference.unwrap_or_else(|| Reference::of(&reference_run(base, opts.ref_dt)));
    let fast = {
        let mut c = base.clone();
        c.load.p0 *= opts.speed_factor;
        c.load.omega_n *= opts.speed_factor;
        c
    };
    eprintln!("stability: reference of the higher-speed scene");
    let reference_fast = Reference::of(&reference_run(&fast, opts.ref_dt));
    let ff = |c: &SceneConfig| reduced(c, Reduction::FixedFixed, "3,12");
    let full = |c: &SceneConfig| SceneConfig { reduction: Reduction::Full, ..c.clone() };
    let no_kg = SceneConfig { geometric_stiffness: false, ..base.clone() };
    let frozen = SceneConfig { update_frames: false, ..base.clone() };
    let paper_rates = SceneConfig { paper_frame_rates: true, ..base.clone() };
    let speed = format!("rotor speed x{}", opts.speed_factor);
    // (model, variant, configuration, uses the higher-speed reference)
    let panels: Vec<(&str, String, SceneConfig, bool)> = vec![
        ("full FE", "baseline".into(), full(base), false),
        ("fixed-fixed 3+12", "baseline".into(), ff(base), false),
        ("fixed-free 9+12", "fixed-free interface modes".into(), reduced(base, Reduction::FixedFree, "9,12"), false),
        ("full FE", "no geometric stiffness".into(), full(&no_kg), false),
        ("fixed-fixed 3+12", "no geometric stiffness".into(), ff(&no_kg), false),
        ("full FE", "frames never updated".into(), full(&frozen), false),
        ("fixed-fixed 3+12", "frames never updated".into(), ff(&frozen), false),
        ("full FE", "paper's frame rates (Eqs. 43, 52-54)".into(), full(&paper_rates), false),
        ("fixed-fixed 3+12", "paper's frame rates (Eqs. 43, 52-54)".into(), ff(&paper_rates), false),
        ("full FE", speed.clone(), full(&fast), true),
        ("fixed-fixed 3+12", speed.clone(), ff(&fast), true),
    ];
    let alphas = [0.0, 0.01, 0.02, 0.05, 0.08, 0.15, 0.3];
    let dts = [0.005, 0.01, 0.02, 0.04, 0.08, 0.2];
    // The generalized-α panels (issue 18; stability_ga.csv): the same dt grid with ρ∞ on the vertical
    // axis, for the full FE and the default fixed-fixed model on the baseline scene and at the higher
    // rotor speed.
    let ga_panels: Vec<(&str, String, SceneConfig, bool)> = vec![
        ("full FE", "baseline".into(), full(base), false),
        ("fixed-fixed 3+12", "baseline".into(), ff(base), false),
        ("full FE", speed.clone(), full(&fast), true),
        ("fixed-fixed 3+12", speed.clone(), ff(&fast), true),
    ];
    // (generalized-α, panel index in its CSV, configuration)
    let mut jobs: Vec<(bool, usize, SceneConfig)> = Vec::new();
    for (p, (_, _, cfg, _)) in panels.iter().enumerate() {
        for &alpha in &alphas {
            for &dt in &dts {
                jobs.push((false, p, SceneConfig { alpha, dt, ..cfg.clone() }));
            }
        }
    }
    for (p, (_, _, cfg, _)) in ga_panels.iter().enumerate() {
        for &rho_inf in &GA_RHO_INF {
            for &dt in &dts {
                jobs.push((true, p, SceneConfig { integrator: Integrator::GeneralizedAlpha, rho_inf, dt, ..cfg.clone() }));
            }
        }
    }
    // Most expensive first, so that the two workers finish together.
    let cost = |c: &SceneConfig| c.dt.recip() * (c.reduction == Reduction::Full) as u8 as f64 * 3.0 + c.dt.recip();
    jobs.sort_by(|a, b| cost(&b.2).total_cmp(&cost(&a.2)));
    let next = AtomicUsize::new(0);
    let rows = Mutex::new(Vec::new());
    let started = Instant::now();
    std::thread::scope(|sc| {
        for _ in 0..opts.threads.max(1) {
            sc.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some((ga, p, cfg)) = jobs.get(i) else { break };
                    let (model, variant, _, fast_ref) = if *ga { &ga_panels[*p] } else { &panels[*p] };
                    let r = simulate(cfg, T_END).unwrap_or_else(|e| panic!("{model} {variant}: {e}"));
                    let (et, ef) = if *fast_ref { reference_fast.errors(&r) } else { reference.errors(&r) };
                    let (status, reason) = match r.failure() {
                        Some((code, why)) => (code.to_string(), why),
                        None if et.max(ef) > ACCURACY_TOL => ("inaccurate".into(), format!("RMS error {:.1} %", 100.0 * et.max(ef))),
                        None => ("ok".into(), String::new()),
                    };
                    let t_fail = r.step_error.as_ref().map_or(f64::NAN, |e| e.0);
                    // stability.csv: the damping column is α; stability_ga.csv: the integrator and ρ∞.
                    let (damping, damping_label) = if *ga {
                        (format!("generalized-alpha,{}", cfg.rho_inf), format!("rho_inf={}", cfg.rho_inf))
                    } else {
                        (format!("{}", cfg.alpha), format!("alpha={}", cfg.alpha))
                    };
                    let line = format!(
                        "{p},{model},{},{damping},{},{status},{},{},{},{},{},{},{},{}",
                        csv_text(variant),
                        cfg.dt,
                        num(t_fail),
                        num(et),
                        num(ef),
                        num(r.energy_rel()),
                        num(r.drift_rel()),
                        num(r.gap_rel()),
                        num(r.wall),
                        csv_text(&reason)
                    );
                    eprintln!("stability {i:>3}/{}: {model} / {variant} {damping_label} dt={}: {status} {reason}", jobs.len(), cfg.dt);
                    let y = if *ga { cfg.rho_inf } else { cfg.alpha };
                    rows.lock().unwrap().push(((*ga, *p, (y * 1e6) as i64, (cfg.dt * 1e6) as i64), line));
                }
            });
        }
    });
    eprintln!("stability map: {} runs in {:.1} s on {} threads", jobs.len(), started.elapsed().as_secs_f64(), opts.threads);
    let mut rows = rows.into_inner().unwrap();
    rows.sort_by_key(|r| r.0);
    let tail = "dt,status,t_fail,err_tip1,err_F1,energy_rel,drift_rel,gap_rel,wall,reason\n";
    let mut text = format!("panel,model,variant,alpha,{tail}");
    let mut text_ga = format!("panel,model,variant,integrator,rho_inf,{tail}");
    for ((ga, ..), l) in rows {
        let t = if ga { &mut text_ga } else { &mut text };
        t.push_str(&l);
        t.push('\n');
    }
    write(opts, "stability.csv", &text);
    write(opts, "stability_ga.csv", &text_ga);
}

// ---------------------------------------------------------------- section 3: scaling

fn scaling(opts: &Opts) {
    let base = &opts.base;
    const STEPS: usize = 100;
    let mut text = String::from("sweep,model,substructures,elements,n_dof,us_per_step,cpu_us_per_step,iterations_per_step,updates_per_step,setup_s\n");
    let mut cases = Vec::new();
    for ne in [10, 20, 40, 80, 160] {
        cases.push(("elements", "full FE", SceneConfig { reduction: Reduction::Full, elements: ne, ..base.clone() }));
        cases.push(("elements", "fixed-fixed 3+12", SceneConfig { elements: ne, ..reduced(base, Reduction::FixedFixed, "3,12") }));
    }
    for nb in [1, 2, 4, 8, 16] {
        cases.push(("substructures", "full FE", SceneConfig { reduction: Reduction::Full, substructures: nb, ..base.clone() }));
        cases.push(("substructures", "fixed-fixed 6 each", SceneConfig { substructures: nb, ..reduced(base, Reduction::FixedFixed, "6") }));
    }
    for (sweep, model, cfg) in cases {
        let (mut walls, mut cpus) = (Vec::new(), Vec::new());
        let (mut iters, mut updates, mut setup, mut n_dof) = (0, 0, 0.0, 0);
        for _ in 0..opts.repeats {
            let t0 = Instant::now();
            let mut s = Scene::new(&cfg).unwrap_or_else(|e| panic!("{sweep} {model}: {e}"));
            setup = t0.elapsed().as_secs_f64();
            n_dof = s.n_dof();
            let (mut it, mut up) = (0, 0);
            let t = Instant::now();
            let c = thread_cpu();
            for _ in 0..STEPS {
                s.advance(cfg.dt, &Inputs::default()).unwrap_or_else(|e| panic!("{sweep} {model} {} x {}: {e}", cfg.substructures, cfg.elements));
                let o = std::hint::black_box(s.outputs());
                it += o.newton_iterations;
                up += o.frame_updates;
            }
            walls.push(t.elapsed().as_secs_f64());
            cpus.push(thread_cpu() - c);
            (iters, updates) = (it, up);
        }
        let us = median(walls) / STEPS as f64 * 1e6;
        let us_cpu = median(cpus) / STEPS as f64 * 1e6;
        eprintln!("scaling {sweep}: {model} {} x {}: {n_dof} DOF, {us:.1} us/step (CPU {us_cpu:.1}), {:.2} iterations/step", cfg.substructures, cfg.elements, iters as f64 / STEPS as f64);
        writeln!(
            text,
            "{sweep},{model},{},{},{n_dof},{us:.3},{us_cpu:.3},{:.3},{:.3},{setup:.4}",
            cfg.substructures,
            cfg.elements,
            iters as f64 / STEPS as f64,
            updates as f64 / STEPS as f64
        )
        .unwrap();
    }
    write(opts, "scaling.csv", &text);
}

fn main() {
    let mut opts = Opts { out: "out/study".into(), repeats: 3, threads: 2, base: SceneConfig::full_fe(), ref_dt: 0.0025, speed_factor: 2.0 };
    let mut sections = vec!["pareto".to_string(), "auto".into(), "stability".into(), "scaling".into()];
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').unwrap_or_else(|| panic!("argument '{arg}' is not key=value"));
        let f = || v.parse::<f64>().unwrap_or_else(|_| panic!("{k}: '{v}' is not a number"));
        match k {
            "sections" => sections = v.split(',').map(str::to_string).collect(),
            "out" => opts.out = v.into(),
            "repeats" => opts.repeats = (f() as usize).max(1),
            "threads" => opts.threads = (f() as usize).max(1),
            "frame_update_tol" => opts.base.frame_update_tol = f(),
            "update_frames" => opts.base.update_frames = f() != 0.0,
            "newton_tol" => opts.base.newton_tol = f(),
            "max_iterations" => opts.base.max_iterations = f() as usize,
            "ref_dt" => opts.ref_dt = f(),
            "speed_factor" => opts.speed_factor = f(),
            _ => panic!("unknown key '{k}'"),
        }
    }
    opts.base.validate().unwrap_or_else(|e| panic!("{e}"));
    std::fs::create_dir_all(&opts.out).unwrap();
    let mut settings = format!(
        "key,value\nframe_update_tol,{}\nupdate_frames,{}\nnewton_tol,{}\nmax_iterations,{}\nref_dt,{}\nspeed_factor,{}\nrepeats,{}\nthreads,{}\n",
        opts.base.frame_update_tol, opts.base.update_frames, opts.base.newton_tol, opts.base.max_iterations, opts.ref_dt, opts.speed_factor, opts.repeats, opts.threads
    );
    let started = Instant::now();
    let mut reference = None;
    for s in &sections {
        let t = Instant::now();
        match s.as_str() {
            // Timed sections first and alone; the stability map (two threads) after them.
            "pareto" => reference = Some(pareto(&opts)),
            "auto" => auto_modes(&opts, reference.as_ref()),
            "stability" => continue,
            "scaling" => scaling(&opts),
            o => panic!("unknown section '{o}' (pareto, auto, stability, scaling)"),
        }
        writeln!(settings, "seconds_{s},{:.1}", t.elapsed().as_secs_f64()).unwrap();
    }
    if sections.iter().any(|s| s == "stability") {
        let t = Instant::now();
        stability(&opts, reference);
        writeln!(settings, "seconds_stability,{:.1}", t.elapsed().as_secs_f64()).unwrap();
    }
    write(&opts, "settings.csv", &settings);
    eprintln!("study done in {:.1} s", started.elapsed().as_secs_f64());
}
