//! Diagnostics: finite-difference Jacobian of one step of the free vibration around the trajectory.
//! `jac alpha dt t0`
use flexblade::frame::{rodrigues, spurrier};
use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
use nalgebra::{DMatrix, Matrix3, Vector3};

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (alpha, dt, t0) = (a[0], a[1], a[2]);
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, alpha, dt, newton_tol: std::env::var("JAC_TOL").ok().and_then(|v| v.parse().ok()).unwrap_or(1e-12), update_frames: true, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    s.start_in_fixed_base_mode(0, 0.1).unwrap();
    let n = s.n_dof();
    for _ in 0..(t0 / dt).round() as usize {
        s.advance(dt, &Inputs::default()).unwrap();
    }
    let v0 = s.state_vector();
    let nf = v0[1] as usize;
    let nc = v0[3] as usize;
    let step = |s: &mut Scene, v: &[f64]| -> Vec<f64> {
        s.set_state_vector(v).unwrap();
        s.advance(dt, &Inputs::default()).unwrap();
        s.state_vector()
    };
    let v1 = step(&mut s, &v0);
    // Reduced coordinates: per frame xc vc ac θ ω α (θ relative to a reference R), then z, zd, zdd.
    let nr = 18 * nf + 3 * n;
    let rmat = |v: &[f64], k: usize| Matrix3::from_column_slice(&v[4 + 24 * k + 9..4 + 24 * k + 18]);
    let to_red = |v: &[f64], vref: &[f64]| -> Vec<f64> {
        let mut r = Vec::with_capacity(nr);
        for k in 0..nf {
            let o = 4 + 24 * k;
            r.extend_from_slice(&v[o..o + 9]);
            let th = spurrier(&(rmat(vref, k).transpose() * rmat(v, k)));
            r.extend(th.iter());
            r.extend_from_slice(&v[o + 18..o + 24]);
        }
        let o = 4 + 24 * nf;
        r.extend_from_slice(&v[o..o + 3 * n]);
        r
    };
    let from_red = |r: &[f64], vref: &[f64]| -> Vec<f64> {
        let mut v = vref.to_vec();
        for k in 0..nf {
            let o = 4 + 24 * k;
            v[o..o + 9].copy_from_slice(&r[18 * k..18 * k + 9]);
            let th = Vector3::new(r[18 * k + 9], r[18 * k + 10], r[18 * k + 11]);
            let rr = rmat(vref, k) * rodrigues(&th);
            v[o + 9..o + 18].copy_from_slice(rr.as_slice());
            v[o + 18..o + 24].copy_from_slice(&r[18 * k + 12..18 * k + 18]);
        }
        let o = 4 + 24 * nf;
        v[o..o + 3 * n].copy_from_slice(&r[18 * nf..18 * nf + 3 * n]);
        v
    };
    let _ = nc;
    let r0 = to_red(&v0, &v0);
    let r1 = to_red(&v1, &v1);
    let base = 1e-7;
    let sc = [base, base * 2.0 / dt, base * 4.0 / (dt * dt)];
    let eps_of = |j: usize| -> f64 {
        if j < 18 * nf {
            let c = (j % 18) / 3; // 0 xc 1 vc 2 ac 3 θ 4 ω 5 α
            match c {
                0 | 3 => sc[0],
                1 | 4 => sc[1],
                _ => sc[2],
            }
        } else {
            sc[(j - 18 * nf) / n]
        }
    };
    let mut jm = DMatrix::<f64>::zeros(nr, nr);
    for j in 0..nr {
        let e = eps_of(j);
        let mut rp = r0.clone();
        rp[j] += e;
        let vp = step(&mut s, &from_red(&rp, &v0));
        let mut rm = r0.clone();
        rm[j] -= e;
        let vm = step(&mut s, &from_red(&rm, &v0));
        let op = to_red(&vp, &v1);
        let om = to_red(&vm, &v1);
        for i in 0..nr {
            // scaled Jacobian: output in units of eps_of(i)
            jm[(i, j)] = (op[i] - om[i]) / (2.0 * e) * e / eps_of(i);
        }
    }
    let _ = r1;
    let ev = jm.complex_eigenvalues();
    let mut evs: Vec<_> = ev.iter().cloned().collect();
    evs.sort_by(|a, b| b.norm().partial_cmp(&a.norm()).unwrap());
    for e in evs.iter().take(16) {
        println!("|rho|={:.6} arg/pi={:.5} ({:.6}, {:.6})", e.norm(), e.arg() / std::f64::consts::PI, e.re, e.im);
    }
    {
        use nalgebra::Complex;
        let mu = evs[0] * Complex::new(1.0 + 1e-9, 0.0);
        let jc: DMatrix<Complex<f64>> = jm.map(|x| Complex::new(x, 0.0));
        let mut a = jc.clone();
        for i in 0..nr {
            a[(i, i)] -= mu;
        }
        let lu = a.lu();
        let mut x = nalgebra::DVector::<Complex<f64>>::from_element(nr, Complex::new(1.0, 0.3));
        for _ in 0..6 {
            x = lu.solve(&x).unwrap();
            let nn = x.norm();
            x /= Complex::new(nn, 0.0);
        }
        let names = ["xc", "vc", "ac", "th", "w", "al"];
        for k in 0..nf {
            let mut line = format!("frame{k}:");
            for c in 0..6 {
                let m: f64 = (0..3).map(|q| x[18 * k + 3 * c + q].norm_sqr()).sum::<f64>().sqrt();
                line += &format!(" {}={:.2e} [{:.1e} {:.1e} {:.1e}]", names[c], m, x[18 * k + 3 * c].norm(), x[18 * k + 3 * c + 1].norm(), x[18 * k + 3 * c + 2].norm());
            }
            println!("{line}");
        }
        let nb = n / 2;
        for (g, gname) in ["z", "zd", "zdd"].iter().enumerate() {
            for b in 0..2 {
                let mut line = format!("{gname} body{b}:");
                for d in 0..6 {
                    let m: f64 = (0..nb / 6).map(|node| x[18 * nf + g * n + b * nb + 6 * node + d].norm_sqr()).sum::<f64>().sqrt();
                    line += &format!(" {:.2e}", m);
                }
                println!("{line}");
            }
        }
        if std::env::var_os("JAC_NODES").is_some() {
            for b in 0..2 {
                for node in 0..nb / 6 {
                    let o = 18 * nf + 2 * n + b * nb + 6 * node;
                    println!("zdd b{b} node{node}: {}", (0..6).map(|d| format!("{:+.2e}", x[o + d].re)).collect::<Vec<_>>().join(" "));
                }
            }
        }
    }
    if std::env::var_os("JAC_DUMP").is_some() {
        let mut out = String::new();
        for i in 0..nr {
            let row: Vec<String> = (0..nr).map(|j| format!("{:.10e}", jm[(i, j)])).collect();
            out += &row.join(",");
            out += "\n";
        }
        std::fs::write("/tmp/jac.csv", out).unwrap();
    }
}
