//! The FMU variables of the aeroelastic coupling interface (issue 19): the load stations beyond
//! the first 16 forces, their moments and their motion. Value references follow the table of the
//! parent module (`BASE`) in this order: the two parameters, `F_station[17..32]`, `M_station[1..32]`,
//! then per station 18 outputs.

use super::*;

/// First value reference of this module's variables: right after the parent's table.
const FIRST: u32 = BASE.len() as u32;

pub(super) const PARAMS: [Variable; 2] = [
    var("station_load_frame", FIRST, NONE, Range::closed(0.0, 1.0), "Components of F_station and M_station: 0 fixed frame (dead loads; what AeroDyn's load mesh gives); 1 the station's blade frame (the root frame turned by the elastic rotation at the station, no pretwist): follower loads that turn with the section, as a blade-element code gives them, their load stiffness in the Newton matrix", Binding::Integer { get: |p| p.cfg.station_load_frame as i64, set: |p, v| if let Ok(f) = StationLoadFrame::from_code(v) { p.cfg.station_load_frame = f } }),
    var("precone", FIRST + 1, RAD, Range::closed(-MAX_PRECONE, MAX_PRECONE), "Precone beta of the blade, acting in the hub's frame before pitch: the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch), so positive precone moves the tip towards +x1 (downwind; the NREL 5-MW rotor has -2.5 deg = -0.0436 rad). hub_radius is measured along the coned blade axis (ElastoDyn's HubRad); the centrifugal terms and Kg follow from the coned geometry", real!(cfg.precone)),
];

macro_rules! forces {
    ($($n:literal $i:literal),*) => { [$(
        var(concat!("F_station[", $n, "].x1"), FIRST + 2 + 3 * ($i - 16), N, Range::ANY, concat!("Point force at load station ", $n, " (radius ", $n, " of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error"), input!(f_station[$i][0])),
        var(concat!("F_station[", $n, "].x2"), FIRST + 3 + 3 * ($i - 16), N, Range::ANY, concat!("Point force at load station ", $n, ", x2 component"), input!(f_station[$i][1])),
        var(concat!("F_station[", $n, "].x3"), FIRST + 4 + 3 * ($i - 16), N, Range::ANY, concat!("Point force at load station ", $n, ", x3 component"), input!(f_station[$i][2])),
    )*] };
}

/// The first value reference of the moments.
const MOMENTS: u32 = FIRST + 2 + 3 * 16;

macro_rules! moments {
    ($($n:literal $i:literal),*) => { [$(
        var(concat!("M_station[", $n, "].x1"), MOMENTS + 3 * $i, NM, Range::ANY, concat!("Point moment at load station ", $n, " (radius ", $n, " of load_stations), x1 component (fixed frame, or the station's blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error"), input!(m_station[$i][0])),
        var(concat!("M_station[", $n, "].x2"), MOMENTS + 3 * $i + 1, NM, Range::ANY, concat!("Point moment at load station ", $n, ", x2 component"), input!(m_station[$i][1])),
        var(concat!("M_station[", $n, "].x3"), MOMENTS + 3 * $i + 2, NM, Range::ANY, concat!("Point moment at load station ", $n, ", x3 component"), input!(m_station[$i][2])),
    )*] };
}

/// The first value reference of the station outputs.
const MOTION: u32 = MOMENTS + 3 * 32;

macro_rules! motion {
    ($($n:literal $i:literal),*) => { [$(
        var(concat!("station[", $n, "].x1"), MOTION + 18 * $i, M, Range::ANY, concat!("Position of load station ", $n, " on the deformed blade axis, fixed-frame x1 component (the shape functions at the station's radius applied to the nodal values, the same that distribute its loads); 0 for an unused station"), output!(o => o.stations.get($i).map_or(0.0, |s| s.x[0]))),
        var(concat!("station[", $n, "].x2"), MOTION + 18 * $i + 1, M, Range::ANY, concat!("Position of load station ", $n, ", fixed-frame x2 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.x[1]))),
        var(concat!("station[", $n, "].x3"), MOTION + 18 * $i + 2, M, Range::ANY, concat!("Position of load station ", $n, ", fixed-frame x3 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.x[2]))),
        var(concat!("station[", $n, "].v1"), MOTION + 18 * $i + 3, MPS, Range::ANY, concat!("Velocity of load station ", $n, ", fixed-frame x1 component; 0 for an unused station"), output!(o => o.stations.get($i).map_or(0.0, |s| s.v[0]))),
        var(concat!("station[", $n, "].v2"), MOTION + 18 * $i + 4, MPS, Range::ANY, concat!("Velocity of load station ", $n, ", fixed-frame x2 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.v[1]))),
        var(concat!("station[", $n, "].v3"), MOTION + 18 * $i + 5, MPS, Range::ANY, concat!("Velocity of load station ", $n, ", fixed-frame x3 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.v[2]))),
        var(concat!("station[", $n, "].dcm11"), MOTION + 18 * $i + 6, NONE, Range::ANY, concat!("Orientation of load station ", $n, "'s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame's axis k in fixed-frame components (OpenFAST's mesh Orientation); entry (1,1). All 0 for an unused station"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[0][0]))),
        var(concat!("station[", $n, "].dcm12"), MOTION + 18 * $i + 7, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (1,2)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[0][1]))),
        var(concat!("station[", $n, "].dcm13"), MOTION + 18 * $i + 8, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (1,3)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[0][2]))),
        var(concat!("station[", $n, "].dcm21"), MOTION + 18 * $i + 9, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (2,1)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[1][0]))),
        var(concat!("station[", $n, "].dcm22"), MOTION + 18 * $i + 10, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (2,2)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[1][1]))),
        var(concat!("station[", $n, "].dcm23"), MOTION + 18 * $i + 11, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (2,3)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[1][2]))),
        var(concat!("station[", $n, "].dcm31"), MOTION + 18 * $i + 12, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (3,1)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[2][0]))),
        var(concat!("station[", $n, "].dcm32"), MOTION + 18 * $i + 13, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (3,2)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[2][1]))),
        var(concat!("station[", $n, "].dcm33"), MOTION + 18 * $i + 14, NONE, Range::ANY, concat!("Orientation of load station ", $n, ", dcm entry (3,3)"), output!(o => o.stations.get($i).map_or(0.0, |s| s.dcm[2][2]))),
        var(concat!("station[", $n, "].omega1"), MOTION + 18 * $i + 15, RADS, Range::ANY, concat!("Angular velocity of load station ", $n, "'s blade frame, fixed-frame x1 component; 0 for an unused station"), output!(o => o.stations.get($i).map_or(0.0, |s| s.omega[0]))),
        var(concat!("station[", $n, "].omega2"), MOTION + 18 * $i + 16, RADS, Range::ANY, concat!("Angular velocity of load station ", $n, ", fixed-frame x2 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.omega[1]))),
        var(concat!("station[", $n, "].omega3"), MOTION + 18 * $i + 17, RADS, Range::ANY, concat!("Angular velocity of load station ", $n, ", fixed-frame x3 component"), output!(o => o.stations.get($i).map_or(0.0, |s| s.omega[2]))),
    )*] };
}

#[rustfmt::skip]
pub(super) const FORCES: [Variable; 48] = forces!(17 16, 18 17, 19 18, 20 19, 21 20, 22 21, 23 22, 24 23, 25 24, 26 25, 27 26, 28 27, 29 28, 30 29, 31 30, 32 31);
#[rustfmt::skip]
pub(super) const MOMENT_INPUTS: [Variable; 96] = moments!(1 0, 2 1, 3 2, 4 3, 5 4, 6 5, 7 6, 8 7, 9 8, 10 9, 11 10, 12 11, 13 12, 14 13, 15 14, 16 15, 17 16, 18 17, 19 18, 20 19, 21 20, 22 21, 23 22, 24 23, 25 24, 26 25, 27 26, 28 27, 29 28, 30 29, 31 30, 32 31);
#[rustfmt::skip]
pub(super) const MOTION_OUTPUTS: [Variable; 576] = motion!(1 0, 2 1, 3 2, 4 3, 5 4, 6 5, 7 6, 8 7, 9 8, 10 9, 11 10, 12 11, 13 12, 14 13, 15 14, 16 15, 17 16, 18 17, 19 18, 20 19, 21 20, 22 21, 23 22, 24 23, 25 24, 26 25, 27 26, 28 27, 29 28, 30 29, 31 30, 32 31);
