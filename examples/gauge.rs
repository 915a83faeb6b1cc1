//! Diagnostics: is one step invariant under a re-expression of the state in another frame?
//! `gauge dt t0`
use flexblade::dynamics::State;
use flexblade::frame::{rodrigues, Frame};
use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
use flexblade::substructure::Observer;
use nalgebra::Vector3;

fn absolute(s: &Scene, st: &State) -> Vec<[Vector3<f64>; 6]> {
    let sys = s.system();
    let mut out = vec![];
    for (k, b) in sys.model.bodies.iter().enumerate() {
        for node in 0..b.mesh.nodes() {
            let m = sys.motion(k, &Observer::fe_node(node), b.mesh.node_s3(node), st);
            let (p, v, a) = st.frames[k].point_kinematics(&m);
            let (q, w, al) = st.frames[k].point_rotation(&m);
            let th = flexblade::frame::spurrier(&q);
            out.push([p, v, a, th, w, al]);
        }
    }
    out
}

fn reexpress(s: &Scene, st: &State, k: usize, new: Frame) -> State {
    let sys = s.system();
    let b = &sys.model.bodies[k];
    let old = st.frames[k];
    let mut t = st.clone();
    let off = sys.model.offsets[k];
    for node in 0..b.mesh.nodes() {
        let s3 = b.mesh.node_s3(node);
        let m = sys.motion(k, &Observer::fe_node(node), s3, st);
        let (p, v, a) = old.point_kinematics(&m);
        let (q, wq, aq) = old.point_rotation(&m);
        let m2 = new.relative_motion(&p, &v, &a, &q, &wq, &aq);
        let i = off + 6 * node;
        let first = std::env::var_os("GAUGE_FIRST").is_some();
        let dth = flexblade::frame::spurrier(&(old.r.transpose() * new.r));
        let d = old.r.transpose() * (new.xc - old.xc);
        let sv = Vector3::new(0.0, 0.0, s3);
        let u1 = m.x - sv - d - dth.cross(&sv);
        let p1 = m.phi - dth;
        for c in 0..3 {
            if first {
                t.z[i + c] = u1[c];
                t.z[i + 3 + c] = p1[c];
                t.zd[i + c] = m2.xd[c];
                t.zdd[i + c] = m2.xdd[c];
                t.zd[i + 3 + c] = m2.phid[c];
                t.zdd[i + 3 + c] = m2.phidd[c];
                continue;
            }
            t.z[i + c] = m2.x[c] - if c == 2 { s3 } else { 0.0 };
            t.zd[i + c] = m2.xd[c];
            t.zdd[i + c] = m2.xdd[c];
            t.z[i + 3 + c] = m2.phi[c];
            t.zd[i + 3 + c] = m2.phid[c];
            t.zdd[i + 3 + c] = m2.phidd[c];
        }
    }
    t.frames[k] = new;
    t
}

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let (dt, t0) = (a[0], a[1]);
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, alpha: 0.0, dt, newton_tol: 1e-12, update_frames: true, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    s.start_in_fixed_base_mode(0, 0.1).unwrap();
    for _ in 0..(t0 / dt).round() as usize {
        s.advance(dt, &Inputs::default()).unwrap();
    }
    let st0 = s.state().clone();
    let v0 = s.state_vector();
    s.advance(dt, &Inputs::default()).unwrap();
    let base = absolute(&s, s.state());
    let tests: Vec<(&str, Box<dyn Fn(&mut Frame)>)> = vec![
        ("alpha1+=1", Box::new(|f: &mut Frame| f.alpha[0] += 1.0)),
        ("alpha1+=1e-2", Box::new(|f: &mut Frame| f.alpha[0] += 1e-2)),
        ("omega1+=1e-5", Box::new(|f: &mut Frame| f.omega[0] += 1e-5)),
        ("alpha3+=1", Box::new(|f: &mut Frame| f.alpha[2] += 1.0)),
        ("omega1+=1e-3", Box::new(|f: &mut Frame| f.omega[0] += 1e-3)),
        ("theta1+=1e-5", Box::new(|f: &mut Frame| f.r *= rodrigues(&Vector3::new(1e-5, 0.0, 0.0)))),
        ("ac1+=1", Box::new(|f: &mut Frame| f.ac[0] += 1.0)),
        ("vc1+=1e-3", Box::new(|f: &mut Frame| f.vc[0] += 1e-3)),
    ];
    for k in 0..2 {
        for (name, tf) in &tests {
            let mut nf = st0.frames[k];
            tf(&mut nf);
            let st1 = reexpress(&s, &st0, k, nf);
            let before = absolute(&s, &st1);
            let orig = {
                s.set_state_vector(&v0).unwrap();
                absolute(&s, s.state())
            };
            let mut pre = [0.0f64; 6];
            for (x, y) in before.iter().zip(&orig) {
                for c in 0..6 {
                    pre[c] = pre[c].max((x[c] - y[c]).norm());
                }
            }
            s.set_state_vector(&st1.to_vec()).unwrap();
            s.advance(dt, &Inputs::default()).unwrap();
            let after = absolute(&s, s.state());
            let mut d = [0.0f64; 6];
            for (x, y) in after.iter().zip(&base) {
                for c in 0..6 {
                    d[c] = d[c].max((x[c] - y[c]).norm());
                }
            }
            println!("body{k} {name:14} before: {}  after: {}", pre.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>().join(" "), d.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>().join(" "));
        }
    }
}
