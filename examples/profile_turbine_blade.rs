//! One blade of the turbine co-simulation (`flexblade.turbine`) stepped in process, for profilers:
//! the NREL 5-MW blade of the FMU's resources on the driven hub at 12.1 rpm with precone, tilt,
//! gravity and 19 blade-frame stations whose loads follow the station motion every step, 60 s at
//! Δt = 0.02 s. `profile_turbine_blade [reduction]`.
use flexblade::scene::{BladeSource, Inputs, Reduction, RootJoint, Scene, SceneConfig, StationLoadFrame};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let omega = 12.1 * std::f64::consts::PI / 30.0;
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat");
    // AeroDyn's 19 nodes less the hub radius, as the turbine sets them.
    let r_ad = [1.5, 2.8667, 5.6, 8.3333, 11.75, 15.85, 19.95, 24.05, 28.15, 32.25, 36.35, 40.45, 44.55, 48.65, 52.75, 56.1667, 58.9, 61.6333, 63.0];
    let radii: Vec<String> = r_ad.iter().map(|r| format!("{:.6}", (r - 1.5f64).max(0.0))).collect();
    let cfg = SceneConfig {
        blade: BladeSource::File(file),
        root_joint: RootJoint::PrescribedSpeed,
        scene_load: false,
        rotor_speed0: omega,
        modes_omega: Some(omega),
        hub_radius: 1.5,
        precone: -2.5f64.to_radians(),
        damping_ratio: 0.0011,
        damping_omega: 1.0,
        gravity: [0.0, 0.0, -9.81],
        load_stations: radii.join(","),
        station_load_frame: StationLoadFrame::Blade,
        reduction: Reduction::from_code(*a.first().unwrap_or(&1.0) as i64).unwrap(),
        ..SceneConfig::default()
    };
    let mut s = Scene::new(&cfg).unwrap();
    let mut inputs = Inputs { rotor_speed_in: omega, hub_theta: [0.0, 5f64.to_radians(), 0.0], hub_x: [0.0, 0.0, 90.0], pitch: 0.0, ..Inputs::default() };
    s.set_initial_inputs(&inputs).unwrap();
    let t = std::time::Instant::now();
    let (mut it, mut up) = (0, 0);
    for _ in 0..3000 {
        s.advance(0.02, &inputs).unwrap();
        let o = s.loads_and_motion();
        for (i, st) in o.stations.iter().enumerate() {
            // Flap load rising along the span with an aerodynamic damping term, edge and pitching moment.
            let vn: f64 = (0..3).map(|c| st.dcm[0][c] * st.v[c]).sum();
            let r = r_ad[i] / 63.0;
            inputs.f_station[i] = [12000.0 * r - 300.0 * vn, -1500.0 * r, 0.0];
            inputs.m_station[i] = [0.0, 0.0, -800.0 * r];
        }
        it += o.newton_iterations;
        up += o.frame_updates;
    }
    eprintln!("{:.3} s, {} iterations, {} frame updates, {} factorizations", t.elapsed().as_secs_f64(), it, up, s.system().factorizations);
}
