//! The moving frame of reference of a substructure: rotations (Eqs. 3-4), prediction (Eqs. 34-37)
//! and the two-boundary-node update with a Householder reflection (Eqs. 41-54).

use crate::substructure::skew;
use nalgebra::{Matrix3, Vector3};

/// Rotation tensor of the pseudovector θ by the Rodrigues formula (Eq. 3),
/// R = I + (sin t / t) θ̃ + ((1 − cos t) / t²) θ̃² with t = |θ|, written out entry by entry through
/// θ̃² = θθᵀ − t² I.
pub fn rodrigues(theta: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = theta.norm_squared();
    let (a, b) = if t2 <= 0.01 {
        // Both coefficients by their Taylor series in t² to t⁸ (the first terms left out are below
        // 3e-18 at t = 0.1), with no division at t = 0: the node rotations the constraint rows read
        // are this small, and libm's sin_cos was 3 % of a reduced step.
        let a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)));
        let b = 0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0))));
        (a, b)
    } else {
        let t = t2.sqrt();
        let (s, c) = t.sin_cos();
        (s / t, (1.0 - c) / t2)
    };
    let (x, y, z) = (theta[0], theta[1], theta[2]);
    let d = 1.0 - b * t2;
    let (bxy, bxz, byz) = (b * x * y, b * x * z, b * y * z);
    let (ax, ay, az) = (a * x, a * y, a * z);
    Matrix3::new(d + b * x * x, bxy - az, bxz + ay, bxy + az, d + b * y * y, byz - ax, bxz - ay, byz + ax, d + b * z * z)
}

/// Pseudovector θ of a rotation tensor, |θ| ≤ π, through the quaternion of Spurrier's algorithm
/// (Crisfield, Vol. 2, Section 16.10): the largest of trace and diagonal picks the stable branch.
pub fn spurrier(r: &Matrix3<f64>) -> Vector3<f64> {
    let tr = r.trace();
    let d = [r[(0, 0)], r[(1, 1)], r[(2, 2)]];
    let (q0, q) = if tr >= d[0] && tr >= d[1] && tr >= d[2] {
        let q0 = 0.5 * (1.0 + tr).sqrt();
        let f = 0.25 / q0;
        (q0, Vector3::new((r[(2, 1)] - r[(1, 2)]) * f, (r[(0, 2)] - r[(2, 0)]) * f, (r[(1, 0)] - r[(0, 1)]) * f))
    } else {
        let i = if d[0] >= d[1] && d[0] >= d[2] { 0 } else if d[1] >= d[2] { 1 } else { 2 };
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let mut q = Vector3::zeros();
        q[i] = (0.5 * d[i] + 0.25 * (1.0 - tr)).sqrt();
        let f = 0.25 / q[i];
        let q0 = (r[(k, j)] - r[(j, k)]) * f;
        q[j] = (r[(j, i)] + r[(i, j)]) * f;
        q[k] = (r[(k, i)] + r[(i, k)]) * f;
        (q0, q)
    };
    // Same rotation with q0 ≥ 0 gives the angle in [0, π].
    let (q0, q) = if q0 < 0.0 { (-q0, -q) } else { (q0, q) };
    let s = q.norm();
    if s < 1e-300 {
        return Vector3::zeros();
    }
    q * (2.0 * s.atan2(q0) / s)
}

/// The state of a moving frame: origin position, velocity, acceleration (fixed-frame components),
/// rotation tensor R and angular velocity and acceleration (moving-frame components).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub xc: Vector3<f64>,
    pub vc: Vector3<f64>,
    pub ac: Vector3<f64>,
    pub r: Matrix3<f64>,
    pub omega: Vector3<f64>,
    pub alpha: Vector3<f64>,
}

/// The motion of a point of the body: position, velocity and acceleration relative to the frame
/// (moving components of s + u, u̇, ü) and its rotation φ, φ̇, φ̈.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeMotion {
    pub x: Vector3<f64>,
    pub xd: Vector3<f64>,
    pub xdd: Vector3<f64>,
    pub phi: Vector3<f64>,
    pub phid: Vector3<f64>,
    pub phidd: Vector3<f64>,
}

impl NodeMotion {
    /// The same motion with the rotation's rates as angular velocity and acceleration relative to the
    /// frame (`rotvec::angular_rates`): what `point_rotation` and the frame updates (Eqs. 49-54) read.
    /// The state holds the rates of the rotation vector φ.
    pub fn with_angular_rates(self) -> NodeMotion {
        let (phid, phidd) = crate::rotvec::angular_rates(&self.phi, &self.phid, &self.phidd);
        NodeMotion { phid, phidd, ..self }
    }
}

/// The relative rates of a body point re-expressed from one frame in another (`Frame::rates_map`):
/// x' = d0 + Q x, ẋ' = R'ᵀ(v − v_c') − ω̃' x', ẍ' = R'ᵀ(a − a_c') − (α̃' + ω̃'²) x' − 2 ω̃' ẋ',
/// φ̇' = Q (ω + φ̇) − ω', φ̈' = Q (α + ω × φ̇ + φ̈) − α' − ω' × φ̇', with Q = R'ᵀ R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatesMap {
    /// Q = R'ᵀ R, and the affine maps below with Q, ω̃, α̃ (old frame) and ω̃', α̃' (new) folded in.
    pub q: Matrix3<f64>,
    /// ẋ' = cv + bx x + Q ẋ, with bx = Q ω̃ − ω̃' Q.
    pub cv: Vector3<f64>,
    pub bx: Matrix3<f64>,
    /// ẍ' = ca + cx x + 2 bx ẋ + Q ẍ.
    pub ca: Vector3<f64>,
    pub cx: Matrix3<f64>,
    /// φ̇' = cp + Q φ̇.
    pub cp: Vector3<f64>,
    /// φ̈' = cpp + bx φ̇ + Q φ̈.
    pub cpp: Vector3<f64>,
}

impl RatesMap {
    /// (ẋ', ẍ', φ̇', φ̈') in the new frame of a point with relative motion m in the old one.
    pub fn apply(&self, m: &NodeMotion) -> [Vector3<f64>; 4] {
        let xd2 = self.cv + self.bx * m.x + self.q * m.xd;
        let xdd2 = self.ca + self.cx * m.x + 2.0 * (self.bx * m.xd) + self.q * m.xdd;
        let phid2 = self.cp + self.q * m.phid;
        let phidd2 = self.cpp + self.bx * m.phid + self.q * m.phidd;
        [xd2, xdd2, phid2, phidd2]
    }

    /// `apply` at every node of a body, in place of a loop over nodes: node j's displacement at
    /// y[0][6j..6j + 3], its rates (u̇, φ̇) and accelerations (ü, φ̈) at 6j..6j + 6 of y[1] and y[2], its
    /// reference position s3[j] e3; (ẏ', ÿ') go to the same places of out[0] and out[1].
    ///
    /// # Panics
    /// If a column holds fewer than 6 s3.len() entries.
    pub fn apply_nodes(&self, s3: &[f64], y: [&[f64]; 3], out: [&mut [f64]; 2]) {
        let nf = 6 * s3.len();
        assert!(y.iter().all(|c| c.len() >= nf) && out.iter().all(|c| c.len() >= nf));
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has the features; the sizes are asserted.
            return unsafe { self.apply_nodes_avx(s3, y, out) };
        }
        let [o1, o2] = out;
        let v3 = |c: &[f64], i: usize| Vector3::new(c[i], c[i + 1], c[i + 2]);
        for (j, s) in s3.iter().enumerate() {
            let i = 6 * j;
            let m = NodeMotion { x: v3(y[0], i) + Vector3::new(0.0, 0.0, *s), xd: v3(y[1], i), xdd: v3(y[2], i), phi: Vector3::zeros(), phid: v3(y[1], i + 3), phidd: v3(y[2], i + 3) };
            let [xd, xdd, phid, phidd] = self.apply(&m);
            o1[i..i + 3].copy_from_slice(xd.as_slice());
            o1[i + 3..i + 6].copy_from_slice(phid.as_slice());
            o2[i..i + 3].copy_from_slice(xdd.as_slice());
            o2[i + 3..i + 6].copy_from_slice(phidd.as_slice());
        }
    }

    /// `apply_nodes` in AVX2 + FMA: each 3 × 3 matrix as three column registers (lane 3 zero), each
    /// product as three FMAs with the broadcast entries of the vector, three lanes stored masked.
    /// (The scalar loop took 245 instructions a node, 2.7 k a frame update of a reduced body.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn apply_nodes_avx(&self, s3: &[f64], y: [&[f64]; 3], out: [&mut [f64]; 2]) {
        use std::arch::x86_64::*;
        let vec = |v: &Vector3<f64>| _mm256_setr_pd(v[0], v[1], v[2], 0.0);
        let cols = |m: &Matrix3<f64>, f: f64| -> [__m256d; 3] { std::array::from_fn(|c| _mm256_setr_pd(f * m[(0, c)], f * m[(1, c)], f * m[(2, c)], 0.0)) };
        let (q, bx, bx2, cx) = (cols(&self.q, 1.0), cols(&self.bx, 1.0), cols(&self.bx, 2.0), cols(&self.cx, 1.0));
        let (cv, ca, cp, cpp) = (vec(&self.cv), vec(&self.ca), vec(&self.cp), vec(&self.cpp));
        let mask = _mm256_setr_epi64x(-1, -1, -1, 0);
        // acc + m v, v read at p (three entries), plus `add` to its third.
        let mv = |acc: __m256d, m: &[__m256d; 3], p: *const f64, add: f64| unsafe {
            let acc = _mm256_fmadd_pd(m[0], _mm256_broadcast_sd(&*p), acc);
            let acc = _mm256_fmadd_pd(m[1], _mm256_broadcast_sd(&*p.add(1)), acc);
            _mm256_fmadd_pd(m[2], _mm256_set1_pd(*p.add(2) + add), acc)
        };
        let [o1, o2] = out;
        for (j, s) in s3.iter().enumerate() {
            // SAFETY (all accesses): entries 6j .. 6j + 6 < 6 s3.len(), within every column (asserted).
            unsafe {
                let i = 6 * j;
                let (u, ud, udd) = (y[0].as_ptr().add(i), y[1].as_ptr().add(i), y[2].as_ptr().add(i));
                let xd = mv(mv(cv, &bx, u, *s), &q, ud, 0.0);
                let xdd = mv(mv(mv(ca, &cx, u, *s), &bx2, ud, 0.0), &q, udd, 0.0);
                let phid = mv(cp, &q, ud.add(3), 0.0);
                let phidd = mv(mv(cpp, &bx, ud.add(3), 0.0), &q, udd.add(3), 0.0);
                _mm256_maskstore_pd(o1.as_mut_ptr().add(i), mask, xd);
                _mm256_maskstore_pd(o1.as_mut_ptr().add(i + 3), mask, phid);
                _mm256_maskstore_pd(o2.as_mut_ptr().add(i), mask, xdd);
                _mm256_maskstore_pd(o2.as_mut_ptr().add(i + 3), mask, phidd);
            }
        }
    }
}

/// Where an updated frame takes its origin acceleration a_c and angular acceleration α from. The
/// frame's rates are a free choice (the body's motion is re-expressed exactly in any frame); they only
/// need to follow the body smoothly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrameRates {
    /// Eqs. 43 and 52-54, as in the paper: node A's acceleration and node B's relative acceleration.
    /// These nodes are constrained, and the trapezoidal rule leaves an undamped alternating mode in
    /// constrained accelerations; copied into the frame it feeds back through the inertia terms (one
    /// step's spectral radius 1.008 at α = 0, Δt = 1.25 ms; long runs at α = 0.08 fail after ~50 s).
    NodeAccelerations,
    /// The change over the step of length dt of the updated origin velocity (Eq. 42) and angular
    /// velocity (Eqs. 49-51): Newmark's mean (1 − γ) a_n + γ a_{n+1} of the nodal accelerations, in
    /// which the alternating mode cancels (α = 0) or is damped to 2α of its amplitude. The default.
    StepDifferences { dt: f64 },
    /// a_c and α carried over from the frame being updated (α in the new frame's components): for
    /// aligning the frames with an initial state, whose accelerations are solved for afterwards.
    Held,
    /// a_c node A's acceleration (Eq. 43), α carried over: for a steady initial state, whose nodes
    /// are at rest in their frames, so that an outer frame's origin takes the centripetal
    /// acceleration of where the deflection moved it.
    Steady,
}

impl Frame {
    /// A frame at rest with rotation R and origin xc.
    pub fn at_rest(xc: Vector3<f64>, r: Matrix3<f64>) -> Self {
        Frame { xc, vc: Vector3::zeros(), ac: Vector3::zeros(), r, omega: Vector3::zeros(), alpha: Vector3::zeros() }
    }

    /// Prediction over Δt (Eqs. 34-38): the rotation by the Taylor expansion of Eqs. 35-36; the origin
    /// with its velocity and acceleration held constant in *moving* components while the frame turns
    /// (ẇ = a − ω × w for w = Rᵀ v_c, held over the step; x_c by Simpson's rule).
    ///
    /// Eq. 34 holds a_c constant in fixed components instead. For a frame whose origin circles the
    /// rotor axis (every substructure but the innermost) that leaves the centripetal acceleration
    /// pointing where it pointed at the start of the step, a tangential error of ω Δt ω² r at the
    /// joined node that the numerically damped Newmark step then dissipates: a freely spinning blade
    /// of two substructures lost 5.6 % of its angular momentum in 30 s at α = 0.08, Δt = 0.02 s.
    /// Without rotation both are the same parabola.
    pub fn predict(&mut self, dt: f64) {
        let rt = self.r.transpose();
        let (w0, a0) = (rt * self.vc, rt * self.ac);
        let wdot = a0 - self.omega.cross(&w0);
        let rot = |tau: f64| self.r * rodrigues(&(self.omega * tau + self.alpha * (0.5 * tau * tau)));
        let (rm, r1) = (rot(0.5 * dt), rot(dt));
        let (wm, w1) = (w0 + wdot * (0.5 * dt), w0 + wdot * dt);
        let omega1 = self.omega + self.alpha * dt;
        self.xc += (self.vc + rm * wm * 4.0 + r1 * w1) * (dt / 6.0);
        self.vc = r1 * w1;
        self.ac = r1 * (omega1.cross(&w1) + wdot);
        self.omega = omega1;
        self.r = r1;
    }

    /// Origin acceleration in moving components (Eq. 37).
    pub fn ac_local(&self) -> Vector3<f64> {
        self.r.transpose() * self.ac
    }

    /// Fixed-frame position, velocity and acceleration of a body point with relative motion m (Eqs. 2, 5, 6).
    pub fn point_kinematics(&self, m: &NodeMotion) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let w = skew(&self.omega);
        let a = skew(&self.alpha);
        let p = self.xc + self.r * m.x;
        let v = self.vc + self.r * (w * m.x + m.xd);
        let acc = self.ac + self.r * ((a + w * w) * m.x + 2.0 * w * m.xd + m.xdd);
        (p, v, acc)
    }

    /// Fixed-frame orientation, angular velocity and angular acceleration of a body point's triad,
    /// with the node rotation R exp(φ̃) and angular velocity R(ω + φ̇) (small φ).
    pub fn point_rotation(&self, m: &NodeMotion) -> (Matrix3<f64>, Vector3<f64>, Vector3<f64>) {
        let q = self.r * rodrigues(&m.phi);
        let w = self.r * (self.omega + m.phid);
        let a = self.r * (self.alpha + self.omega.cross(&m.phid) + m.phidd);
        (q, w, a)
    }

    /// Relative motion, in this frame, of a point whose fixed-frame kinematics are given
    /// (the inverse of `point_kinematics` / `point_rotation`).
    pub fn relative_motion(&self, p: &Vector3<f64>, v: &Vector3<f64>, a: &Vector3<f64>, q: &Matrix3<f64>, wq: &Vector3<f64>, aq: &Vector3<f64>) -> NodeMotion {
        let rt = self.r.transpose();
        let w = skew(&self.omega);
        let al = skew(&self.alpha);
        let x = rt * (p - self.xc);
        let xd = rt * (v - self.vc) - w * x;
        let xdd = rt * (a - self.ac) - (al + w * w) * x - 2.0 * w * xd;
        let phi = spurrier(&(rt * q));
        let phid = rt * wq - self.omega;
        let phidd = rt * aq - self.alpha - self.omega.cross(&phid);
        NodeMotion { x, xd, xdd, phi, phid, phidd }
    }

    /// The map of relative rates from this frame to `new` (`relative_motion` of `point_kinematics` and
    /// `point_rotation`, without the orientations), formed once for all the nodes of a body.
    pub fn rates_map(&self, new: &Frame) -> RatesMap {
        // With x' = d0 + Q x, the relative motion seen from the new frame:
        //   ẋ' = dv + Q ω̃ x + Q ẋ − ω̃' x',
        //   ẍ' = da + Q (α̃ + ω̃ ω̃) x + 2 Q ω̃ ẋ + Q ẍ − (α̃' + ω̃' ω̃') x' − 2 ω̃' ẋ',
        //   φ̇' = Q (ω + φ̇) − ω',  φ̈' = Q (α + ω × φ̇ + φ̈) − α' − ω' × φ̇',
        // each collected into a constant, a part linear in x (or φ̇) and the rest; ẋ, φ̇ enter ẍ', φ̈'
        // through the same Q ω̃ − ω̃' Q as x enters ẋ'.
        // For a rotation Q, Q ω̃ = (Q ω)~ Q: with W = Q ω, A = Q α and c_p = W − ω',
        //   b_x = Q ω̃ − ω̃' Q = c̃_p Q,
        //   c_x = Q (α̃ + ω̃ ω̃) − (α̃' + ω̃' ω̃') Q − 2 ω̃' b_x = [(A − α')~ + W̃ W̃ − ω̃' ω̃' − 2 ω̃' c̃_p] Q,
        // with ã b̃ = b aᵀ − (a · b) I: two 3 × 3 products instead of eight.
        let rt = new.r.transpose();
        let q = rt * self.r;
        let (w, a) = (q * self.omega, q * self.alpha);
        let wn = new.omega;
        let cp = w - wn;
        let bx = Matrix3::from_columns(&[cp.cross(&q.column(0)), cp.cross(&q.column(1)), cp.cross(&q.column(2))]);
        let k = skew(&(a - new.alpha)) + w * w.transpose() - wn * wn.transpose() - 2.0 * cp * wn.transpose() + Matrix3::identity() * (wn.norm_squared() - w.norm_squared() + 2.0 * wn.dot(&cp));
        let (d0, dv, da) = (rt * (self.xc - new.xc), rt * (self.vc - new.vc), rt * (self.ac - new.ac));
        let cv = dv - wn.cross(&d0);
        RatesMap {
            q,
            cv,
            bx,
            ca: da - new.alpha.cross(&d0) - wn.cross(&wn.cross(&d0)) - 2.0 * wn.cross(&cv),
            cx: k * q,
            cp,
            cpp: a - new.alpha - wn.cross(&cp),
        }
    }

    /// The updated frame from the motion of boundary nodes A and B (Eqs. 41-54): origin at A, x3 along
    /// the chord A→B, twisted as predicted (with the paper's rates the nodes' mean twist, Eq. 44), ω from
    /// B's velocity; a_c and α as `rates` says. `self` is
    /// the frame predicted over the step (or already updated in it). Returns the new frame.
    pub fn updated(&self, a: &NodeMotion, b: &NodeMotion, rates: FrameRates, spin: &Vector3<f64>) -> Frame {
        let w = skew(&self.omega);
        let al = skew(&self.alpha);
        // Origin follows node A (Eqs. 41-43).
        let (xc, vc, ac) = self.point_kinematics(a);
        // The twist about the beam axis: the paper's mean of the nodes' (Eq. 44) with its rates (Eq. 51);
        // otherwise none, so that the frame keeps the twist it was predicted with, the blade root's rigid
        // rotation, as its twist rate does, and the elastic twist stays in the nodes' φ3. Following the
        // nodes' mean twist while the re-expression is first order, a blade whose first torsion mode lies
        // below the rotor speed (G J = 1e5, 1.5 rad/s at 12 rad/s) grew from a tip pulse without bound,
        // full FE model and reduced ones alike (flap 0.011 m -> 1.8 m in 20 s; 0.011-0.014 m so).
        let phi3 = match rates {
            FrameRates::NodeAccelerations => 0.5 * (a.phi[2] + b.phi[2]),
            _ => 0.0,
        };
        let (s, c) = phi3.sin_cos();
        let n1 = Vector3::new(c, s, 0.0);
        let n2 = Vector3::new(-s, c, 0.0);
        let n3 = Vector3::z();
        // Householder reflection bringing n3 onto the chord A→B (Eqs. 46-47).
        let chord = b.x - a.x;
        let len = chord.norm();
        let d = chord / len;
        let n = (n3 + d).normalize();
        let h = Matrix3::identity() - 2.0 * n * n.transpose();
        let dr = Matrix3::from_columns(&[h * n1, h * n2, -(h * n3)]);
        let r = self.r * dr; // Eq. 48
        // Angular velocity from node B's velocity (Eqs. 49-51): rows 1 and 2 of ω̃ (0, 0, ℓ).
        let vb = self.vc + self.r * (w * b.x + b.xd);
        let rel = r.transpose() * (vb - vc);
        let om_old = dr.transpose() * self.omega;
        // The twist rate: the paper's Eq. 51 follows the nodes' elastic twist; otherwise the frame
        // turns about its x3 with the blade root's rigid rotation `spin` (hub, azimuth, pitch).
        let twist = match rates {
            FrameRates::NodeAccelerations => om_old[2] + 0.5 * (a.phid[2] + b.phid[2]),
            _ => (r.transpose() * spin)[2],
        };
        let omega = Vector3::new(-rel[1] / len, rel[0] / len, twist);
        let al_old = dr.transpose() * self.alpha;
        match rates {
            FrameRates::NodeAccelerations => {
                // Angular acceleration from node B's acceleration (Eqs. 52-54).
                let ab = self.ac + self.r * ((al + w * w) * b.x + 2.0 * w * b.xd + b.xdd);
                let wn = skew(&omega);
                let rel = r.transpose() * (ab - ac) - wn * wn * Vector3::new(0.0, 0.0, len);
                let alpha = Vector3::new(-rel[1] / len, rel[0] / len, al_old[2] + 0.5 * (a.phidd[2] + b.phidd[2]));
                Frame { xc, vc, ac, r, omega, alpha }
            }
            FrameRates::StepDifferences { dt } => {
                // The prediction advanced vc and ω by a_c Δt and α Δt from the start of the step.
                let ac = self.ac + (vc - self.vc) / dt;
                let alpha = al_old + (omega - om_old) / dt;
                Frame { xc, vc, ac, r, omega, alpha }
            }
            FrameRates::Held => Frame { xc, vc, ac: self.ac, r, omega, alpha: al_old },
            FrameRates::Steady => Frame { xc, vc, ac, r, omega, alpha: al_old },
        }
    }
}
