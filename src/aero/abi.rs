//! C entry points of the BEM kernel, exported by the FMU's shared library beside the fmi2 functions, for
//! masters that load it themselves (`flexblade.aero.Compiled`, through ctypes): a rotor is built once
//! (`flexblade_bem_rotor_new`), solved every step (`flexblade_bem_solve` for given inflows,
//! `flexblade_bem_station_loads` from the stations' motion, `flexblade_bem_power` for what the loads do)
//! and freed (`flexblade_bem_rotor_free`). Each catches panics; an error returns a null rotor or a
//! nonzero status with the reason written into the caller's buffer.

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;
use std::slice;

use nalgebra::Vector3;

use crate::error::panic_message;

use super::Rotor;
use super::bem::{Inflow, Station};
use super::stations::{Air, MOTION, StationLoads, power};

/// The rows of `flexblade_bem_solve`'s output, in order (`Station::fields`).
pub const FIELDS: usize = 11;

/// Writes `msg` into the caller's buffer (NUL-terminated, truncated to fit), if it gave one.
///
/// # Safety
/// `err` is null or points to `len` writable bytes.
unsafe fn report(err: *mut c_char, len: usize, msg: &str) {
    if err.is_null() || len == 0 {
        return;
    }
    let n = msg.len().min(len - 1);
    // SAFETY: the caller's buffer holds len bytes, n + 1 ≤ len.
    unsafe {
        ptr::copy_nonoverlapping(msg.as_ptr() as *const c_char, err, n);
        *err.add(n) = 0;
    }
}

/// # Safety
/// `p` is null or points to `n` readable numbers.
unsafe fn numbers<'a>(p: *const f64, n: usize, what: &str) -> Result<&'a [f64], String> {
    if p.is_null() {
        return Err(format!("{what}: null pointer"));
    }
    // SAFETY: the caller's contract.
    Ok(unsafe { slice::from_raw_parts(p, n) })
}

/// `numbers` of an optional input: None for a null pointer.
unsafe fn optional_numbers<'a>(p: *const f64, n: usize, what: &str) -> Result<Option<&'a [f64]>, String> {
    if p.is_null() { Ok(None) } else { unsafe { numbers(p, n, what) }.map(Some) }
}

/// Writes one value per station and field as rows: field k of station j at k count + j (count the
/// stations, dst's length over N).
fn rows<const N: usize>(dst: &mut [f64], fields: impl Iterator<Item = [f64; N]>) {
    let count = dst.len() / N;
    for (j, f) in fields.enumerate() {
        for (k, v) in f.into_iter().enumerate() {
            dst[k * count + j] = v;
        }
    }
}

/// A rotor of `n` stations (radii `r`, chords `chord`, m; `twist`, rad; `ac`, null or n pairs of the
/// aerodynamic centre's offsets, m) with `grid_len` polar rows per station in `table` (3 n grid_len
/// numbers, station by station, rows of cl, cd, cm every `step` rad from `grid0`), or null with the
/// reason in `err`. Free it with `flexblade_bem_rotor_free`.
///
/// # Safety
/// The pointers point to as many numbers as stated; `err` is null or holds `err_len` bytes.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexblade_bem_rotor_new(
    n: usize,
    r: *const f64,
    chord: *const f64,
    twist: *const f64,
    ac: *const f64,
    r_hub: f64,
    r_tip: f64,
    blades: f64,
    rho: f64,
    grid_len: usize,
    grid0: f64,
    step: f64,
    table: *const f64,
    err: *mut c_char,
    err_len: usize,
) -> *mut Rotor {
    let built = catch_unwind(AssertUnwindSafe(|| {
        let size = n.checked_mul(grid_len).and_then(|m| m.checked_mul(3)).ok_or("table size overflows")?;
        // SAFETY: the caller's contract.
        let (r, chord, twist, table) =
            unsafe { (numbers(r, n, "r")?, numbers(chord, n, "chord")?, numbers(twist, n, "twist")?, numbers(table, size, "table")?) };
        let ac = unsafe { optional_numbers(ac, 2 * n, "ac")? };
        Rotor::new(r, chord, twist, ac, r_hub, r_tip, blades, rho, grid0, step, table)
    }));
    match built {
        Ok(Ok(rotor)) => Box::into_raw(Box::new(rotor)),
        Ok(Err(msg)) => {
            unsafe { report(err, err_len, &format!("flexblade_bem_rotor_new: {msg}")) };
            ptr::null_mut()
        }
        Err(p) => {
            unsafe { report(err, err_len, &format!("flexblade_bem_rotor_new: internal error: {}", panic_message(&*p))) };
            ptr::null_mut()
        }
    }
}

/// Solves `count` stations (a whole number of blades; station j takes the rotor's station j mod n):
/// inflow `vx`, `vy` (m/s) and `theta` (twist plus pitch, rad), guesses `phi0` (null for none). Writes
/// `FIELDS` rows of `count` numbers into `out` (phi, alpha, a, ap, W, cl, cd, cm, Np, Tp, Mp) and the
/// residual evaluations into `calls` (if not null). Returns 0, or 1 with the reason in `err`.
///
/// # Safety
/// `rotor` is null or from `flexblade_bem_rotor_new` and not freed; the arrays hold `count` numbers,
/// `out` `FIELDS` × `count`; `err` is null or holds `err_len` bytes.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexblade_bem_solve(
    rotor: *const Rotor,
    count: usize,
    vx: *const f64,
    vy: *const f64,
    theta: *const f64,
    phi0: *const f64,
    out: *mut f64,
    calls: *mut usize,
    err: *mut c_char,
    err_len: usize,
) -> i32 {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract.
        let rotor = unsafe { rotor.as_ref() }.ok_or("null rotor")?;
        let (vx, vy, theta) = unsafe { (numbers(vx, count, "vx")?, numbers(vy, count, "vy")?, numbers(theta, count, "theta")?) };
        let phi0 = unsafe { optional_numbers(phi0, count, "phi0")? };
        if out.is_null() {
            return Err("out: null pointer".to_string());
        }
        let inflow: Vec<Inflow> = (0..count).map(|j| Inflow { vx: vx[j], vy: vy[j], theta: theta[j] }).collect();
        let mut stations = vec![Station::default(); count];
        let used = rotor.solve(&inflow, phi0, &mut stations)?;
        // SAFETY: out holds FIELDS × count numbers.
        rows(unsafe { slice::from_raw_parts_mut(out, FIELDS * count) }, stations.iter().map(Station::fields));
        if !calls.is_null() {
            unsafe { *calls = used };
        }
        Ok(())
    }));
    unsafe { finish(result, err, err_len, "flexblade_bem_solve") }
}

/// The numbers of `flexblade_bem_station_loads`'s `air`, in order: hub-height wind (m/s), shear
/// exponent, hub height (m), the shaft axis (3, unit), rotor speed (rad/s), rigid motion (1: the
/// stations' velocity from rotation at that speed, no aerodynamic damping; 0: their own), the
/// aerodynamic centre's moment arm (1: added; 0: not).
pub const AIR: usize = 9;

/// Station loads from station motion (`Rotor::station_loads`) for `count` stations (a whole number
/// of blades of the rotor's n): `motion` holds `MOTION` numbers a station in the order of the FMU's
/// `station[i].*` outputs (x, v, dcm, ω), `air` the `AIR` numbers, `phi0` null or a guess a station.
/// Writes, blade by blade, the point forces then the moments of its n stations in blade-frame
/// components into `loads_blade` (the order of the FMU's `F_station[i].x1..3`, `M_station[i].x1..3`
/// inputs, 6 n numbers a blade), the same in fixed-frame components into `loads_fixed` (null to skip),
/// the rows Vx, Vy, elastic twist into `inflow` (3 × count; null to skip), the BEM rows of
/// `flexblade_bem_solve` into `bem` (`FIELDS` × count; null to skip), and the residual evaluations
/// into `calls` (null to skip). Returns 0, or 1 with the reason in `err`.
///
/// # Safety
/// `rotor` is null or a live rotor; the arrays hold the numbers stated; `err` is null or holds
/// `err_len` bytes.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexblade_bem_station_loads(
    rotor: *const Rotor,
    count: usize,
    motion: *const f64,
    air: *const f64,
    phi0: *const f64,
    loads_blade: *mut f64,
    loads_fixed: *mut f64,
    inflow: *mut f64,
    bem: *mut f64,
    calls: *mut usize,
    err: *mut c_char,
    err_len: usize,
) -> i32 {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let rotor = unsafe { rotor.as_ref() }.ok_or("null rotor")?;
        let size = count.checked_mul(MOTION).ok_or("count overflows")?;
        let (motion, a) = unsafe { (numbers(motion, size, "motion")?, numbers(air, AIR, "air")?) };
        let phi0 = unsafe { optional_numbers(phi0, count, "phi0")? };
        if loads_blade.is_null() {
            return Err("loads_blade: null pointer".to_string());
        }
        let air = Air {
            u_hub: a[0],
            shear: a[1],
            hub_height: a[2],
            axis: Vector3::new(a[3], a[4], a[5]),
            omega: a[6],
            rigid_motion: a[7] != 0.0,
            ac_transfer: a[8] != 0.0,
        };
        if let Some(k) = a.iter().position(|v| !v.is_finite()) {
            return Err(format!("air[{k}] = {}", a[k]));
        }
        let mut out = vec![StationLoads::default(); count];
        let used = rotor.station_loads(motion, &air, phi0, &mut out)?;
        let n = rotor.len();
        let write = |p: *mut f64, pick: &dyn Fn(&StationLoads) -> (Vector3<f64>, Vector3<f64>)| {
            if p.is_null() {
                return;
            }
            // SAFETY: p holds 6 × count numbers.
            let dst = unsafe { slice::from_raw_parts_mut(p, 6 * count) };
            for (j, s) in out.iter().enumerate() {
                let (b, i) = (j / n, j % n);
                let (f, m) = pick(s);
                dst[6 * n * b + 3 * i..6 * n * b + 3 * i + 3].copy_from_slice(f.as_slice());
                dst[6 * n * b + 3 * n + 3 * i..6 * n * b + 3 * n + 3 * i + 3].copy_from_slice(m.as_slice());
            }
        };
        write(loads_blade, &|s| (s.f_blade, s.m_blade));
        write(loads_fixed, &|s| (s.f_fixed, s.m_fixed));
        if !inflow.is_null() {
            rows(unsafe { slice::from_raw_parts_mut(inflow, 3 * count) }, out.iter().map(|s| s.inflow));
        }
        if !bem.is_null() {
            rows(unsafe { slice::from_raw_parts_mut(bem, FIELDS * count) }, out.iter().map(|s| s.bem.fields()));
        }
        if !calls.is_null() {
            unsafe { *calls = used };
        }
        Ok(())
    }));
    unsafe { finish(result, err, err_len, "flexblade_bem_station_loads") }
}

/// What blade-frame station loads (`loads_blade`, laid out as `flexblade_bem_station_loads` writes
/// them, for `count` stations of n a blade) do at the stations' motion `motion`: writes into `out` the
/// power Σ F·v + M·ω (W), the force along `axis` (3 numbers, unit; N) and the force's moment about
/// the axis through (0, 0, `hub_height`) (N m). Returns 0, or 1 with the reason in `err`.
///
/// # Safety
/// The arrays hold the numbers stated (`out` 3); `err` is null or holds `err_len` bytes.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexblade_bem_power(
    count: usize,
    n: usize,
    motion: *const f64,
    loads_blade: *const f64,
    axis: *const f64,
    hub_height: f64,
    out: *mut f64,
    err: *mut c_char,
    err_len: usize,
) -> i32 {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if n == 0 || count % n != 0 {
            return Err(format!("{count} stations in blades of {n}"));
        }
        let size = count.checked_mul(MOTION).ok_or("count overflows")?;
        let (motion, loads, axis) = unsafe { (numbers(motion, size, "motion")?, numbers(loads_blade, 6 * count, "loads_blade")?, numbers(axis, 3, "axis")?) };
        if out.is_null() {
            return Err("out: null pointer".to_string());
        }
        let v = |k: usize| Vector3::new(loads[k], loads[k + 1], loads[k + 2]);
        let (f, m): (Vec<_>, Vec<_>) = (0..count).map(|j| (v(6 * n * (j / n) + 3 * (j % n)), v(6 * n * (j / n) + 3 * n + 3 * (j % n)))).unzip();
        let p = power(motion, &f, &m, &Vector3::new(axis[0], axis[1], axis[2]), hub_height);
        unsafe { slice::from_raw_parts_mut(out, 3) }.copy_from_slice(&p);
        Ok(())
    }));
    unsafe { finish(result, err, err_len, "flexblade_bem_power") }
}

/// 0 for success, else 1 with the error or the panic's message reported.
unsafe fn finish(result: std::thread::Result<Result<(), String>>, err: *mut c_char, err_len: usize, fname: &str) -> i32 {
    let msg = match result {
        Ok(Ok(())) => return 0,
        Ok(Err(msg)) => msg,
        Err(p) => format!("internal error: {}", panic_message(&*p)),
    };
    unsafe { report(err, err_len, &format!("{fname}: {msg}")) };
    1
}

/// Frees a rotor of `flexblade_bem_rotor_new` (null is allowed).
///
/// # Safety
/// `rotor` is null or from `flexblade_bem_rotor_new` and not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexblade_bem_rotor_free(rotor: *mut Rotor) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if !rotor.is_null() {
            // SAFETY: the caller's contract.
            drop(unsafe { Box::from_raw(rotor) });
        }
    }));
}
