"""The NREL 5-MW turbine as a co-simulation (`flexblade.turbine`): three flexblade FMU instances, the
blade-element momentum aerodynamics of `flexblade.aero` (CCBlade's equations) and ROSCO's compiled
controller (`flexblade.control`), on a rigid hub and drivetrain that this master integrates.

    python -m flexblade.turbine --wind 11.4 --t-end 180 --out DIR [--shear 0.2] [--wind-file F.csv]
                                [--fixed-speed RPM --fixed-pitch DEG] [--no-gravity] [--dt 0.02]
                                [--rigid | --rigid-torsion]
    python -m flexblade.turbine --power-curve 4:25:1 --out DIR [--t-end 180 --window 60]

Conventions (those of the FMU's coupling interface): x̄1 the shaft axis before tilt, pointing
downwind; x̄3 up; the rotor turns positively about the shaft axis; wind along +x̄1.

Every communication step h, in this order:
  1. aerodynamics from the stations' motion at the step's start: the free wind at each station's height
     (uniform or power-law shear) minus the station's velocity (the aerodynamic damping), resolved in
     the station's own frame (its axis gives the cone of the deflected blade, its chord reference
     direction the pitch and the elastic twist), through CCBlade's equations; force and pitching
     moment per unit length lumped into point loads (`aero.Rotor.lump`) and sent in the station's
     blade frame (`station_load_frame` = 1), held over the step. This runs compiled, in the FMU's own
     shared library (`aero.Compiled.station_loads`, src/aero/; checked against `aero.Rotor.solve`,
     which is checked against CCBlade);
  2. the controller (once a step, it cannot be rolled back): generator and rotor speed, pitch,
     hub-height wind in; generator torque and collective pitch out (ROSCO's pitch is positive to
     feather; the FMU's `pitch` is the opposite rotation about the blade axis, so FMU pitch = −ROSCO
     pitch, which lowers the angle of attack);
  3. the hub: (J_hub + N² J_gen + Σ I_b) Ω̇ = −N T_gen + Σ (τ_i + I_b Ω̇*), τ_i the blades' torques
     on the hub about the shaft axis from a trial step taken with Ω̇*, I_b the blades' rigid inertia
     (`blade.inertia_x1`) as the interface Jacobian, iterated with FMU-state rollback (secant) until
     |ΔΩ̇| < 1e-8 |Ω̇| + 1e-9 rad/s² (`flexblade.rotor.hub_step`'s scheme). No aerodynamic term: the air acts through
     the station loads alone.

The structure: `blade_file` "nrel5mw" (BeamDyn's blade, 16 845 kg; ElastoDyn's with AdjBlMs is 17 740 kg,
which DISCON.IN's WE_Jtot assumes: the runs use BeamDyn's), hub radius 1.5 m, precone −2.5°, the default
reduced model with its modes built at the run's initial rotor speed (`modes_omega`), stiffness-
proportional damping 0.0022 s (BeamDyn's flap and torsion coefficient; the FMU has one coefficient, so
edgewise, 0.0014 s in BeamDyn, is over-damped by 57 %), hub inertia 115 926 kg m², generator 534.116
kg m² through the gearbox ratio 97, generator efficiency 94.4 %; shaft tilt 5° (rotor end raised) through
the hub pose `hub.theta2` = +5°, hub height 90 m, gravity 9.81 m/s² down. Tower and nacelle rigid.
The aerodynamic centre lies off the pitch axis (the AeroDyn file's BlCrvAC, BlSwpAC, up to 0.57 m towards
the leading edge): the force's moment about the station, d × F, is added to the pitching moment, so that
the arm drives the elastic twist (`ac_transfer`).
"""

import argparse
import csv
import math
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np
from fmpy import extract, read_model_description

from . import aero, control, rotor
from .fmi import RealAccess

ROOT = pathlib.Path(__file__).resolve().parents[2]
J_HUB, J_GEN, GEAR, GEN_EFF = 115926.0, 534.116, 97.0, 0.944
HUB_RADIUS, PRECONE, TILT, HUB_HEIGHT = 1.5, math.radians(-2.5), math.radians(5.0), 90.0
RATED_SPEED, RATED_POWER = 12.1 * math.pi / 30, 5e6
DAMPING = 0.0022
# The hub iteration's tolerance on Ω̇: relative, plus an absolute floor of 1e-9 rad/s² (Ω moves by 2e-11
# rad/s in a step of 0.02 s), far above the round-off of the blades' torques (~1e-12 rad/s² here).
HUB_TOL, HUB_TOL_ABS = 1e-8, 1e-9
BLADE_READS = ["root.F1", "root.F2", "root.F3", "root.M1", "root.M2", "root.M3", "root.M_flap", "root.M_edge",
               "rotor.speed", "rotor.azimuth", "blade.inertia_x1", "tip.x1", "tip.x2", "tip.x3"]
STATION = ["x1", "x2", "x3", "v1", "v2", "v3"] + [f"dcm{r}{c}" for r in (1, 2, 3) for c in (1, 2, 3)] + ["omega1", "omega2", "omega3"]
COLUMNS = ["time", "wind", "rotor_speed", "azimuth", "pitch", "gen_torque", "gen_power", "aero_power", "thrust"] + [
    f"{q}_{k}" for q in ("tip_oop", "tip_ip", "root_M_flap", "root_M_edge") for k in (1, 2, 3)] + ["aero_torque", "iterations"]


class TurbineError(RuntimeError):
    """A run that cannot go on: the message names the time and the cause."""


def rot(axis, angle):
    """The rotation by `angle` about x̄1, x̄2 or x̄3 (axis 0, 1, 2)."""
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


class Wind:
    """Free wind along +x̄1: steady `speed` or a time series (time, wind), power-law shear about the
    hub height."""

    def __init__(self, speed=None, shear=0.0, file=None):
        self.shear = shear
        if file is not None:
            data = np.genfromtxt(file, delimiter=",", names=True)
            if data.dtype.names is None or not {"time", "wind"} <= set(data.dtype.names):
                raise TurbineError(f"{file}: needs the columns time,wind")
            self.t, self.u = np.atleast_1d(data["time"]), np.atleast_1d(data["wind"])
        else:
            self.t, self.u = np.array([0.0]), np.array([float(speed)])

    def hub(self, t):
        """The wind at hub height at time t (m/s); at a height z it is that times (max(z, 1 mm) / hub
        height)^shear (`aero.Compiled.station_loads`)."""
        return float(np.interp(t, self.t, self.u))


class Blade(rotor.Blade):
    """One FMU instance reading its root loads and tip (`read_head`, every trial of the hub iteration)
    and every station's motion (`read`, at the accepted trial only: 342 of its 356 outputs)."""

    def __init__(self, md, unzipdir, name, params, n_stations):
        super().__init__(md, unzipdir, name, params, BLADE_READS)
        self.n = n_stations
        self.stations = RealAccess(self.fmu, [self.vars[f"station[{i + 1}].{q}"].valueReference
                                              for i in range(n_stations) for q in STATION])
        self.loads = RealAccess(self.fmu, [self.vars[f"{w}[{i + 1}].x{c}"].valueReference for w in ("F_station", "M_station")
                                           for i in range(n_stations) for c in (1, 2, 3)])
        self.pitch_in = RealAccess(self.fmu, [self.vars["pitch"].valueReference])
        self.speed_in = RealAccess(self.fmu, [self.vars["rotor_speed_in"].valueReference])

    def read_head(self):
        """The BLADE_READS outputs by name, as floats."""
        return dict(zip(BLADE_READS, self.reader.get().tolist()))

    def add_stations(self, head):
        """Adds the stations' motion now to a `read_head` dict: "stations" (n, 18) in the FMU's order,
        and its views "x", "v", "R" (= dcmᵀ), "w"; returns the dict."""
        st = self.stations.get().reshape(self.n, len(STATION))
        head["stations"] = st
        head["x"], head["v"], head["w"] = st[:, 0:3], st[:, 3:6], st[:, 15:18]
        head["R"] = st[:, 6:15].reshape(self.n, 3, 3).transpose(0, 2, 1)
        return head

    def read(self):
        return self.add_stations(self.read_head())


def write_stiff_blade(src_folder, dst_folder, factor=1e4, torsion_only=False):
    """Copies the NREL 5-MW BeamDyn deck (primary and blade file) from `src_folder` into `dst_folder`
    with every station's 6x6 stiffness matrix multiplied by `factor` (the "rigid" blades of the
    checks), or with `torsion_only` its torsion row and column (BeamDyn's sixth) by √factor, so that
    G J is `factor` times the deck's and bending, extension and shear are as they are (blades that do
    not twist, as ElastoDyn's); returns the primary file's path."""
    src, dst = pathlib.Path(src_folder), pathlib.Path(dst_folder)
    dst.mkdir(parents=True, exist_ok=True)
    primary = "NRELOffshrBsline5MW_BeamDyn.dat"
    shutil.copy2(src / primary, dst / primary)
    lines = (src / "NRELOffshrBsline5MW_BeamDyn_Blade.dat").read_text().splitlines()
    start = next(i for i, ln in enumerate(lines) if "Distributed Properties" in ln) + 1
    out, stiffness_rows = lines[:start], 0
    for ln in lines[start:]:
        fields = ln.split()
        if len(fields) == 1:
            stiffness_rows = 6  # a station's eta: its stiffness matrix follows, then its mass matrix
        elif len(fields) == 6 and stiffness_rows > 0:
            row = 6 - stiffness_rows
            if torsion_only:
                # Row and column 6 times √factor: K66 times factor, its couplings times √factor.
                scale = [math.sqrt(factor) ** ((row == 5) + (j == 5)) for j in range(6)]
            else:
                scale = [factor] * 6
            ln = "   " + "  ".join(f"{float(v) * c:.6E}" for v, c in zip(fields, scale))
            stiffness_rows -= 1
        out.append(ln)
    (dst / "NRELOffshrBsline5MW_BeamDyn_Blade.dat").write_text("\n".join(out) + "\n")
    return dst / primary


def steady_start(rotor, wind, params):
    """Rotor speed (rad/s) and pitch (rad, ROSCO's sense) of the steady operating point for the wind at
    hub height: below rated λ_opt U / R capped at the rated speed, pitch 0; above, the pitch at which the
    rigid rotor's aerodynamic power is the rated electrical power / efficiency at the rated speed."""
    U = wind.hub(0.0)
    R = params["WE_BladeRadius"]
    om = min(params["VS_TSRopt"] * U / R, RATED_SPEED)
    geo = dict(precone=-PRECONE, tilt=TILT, shear=wind.shear, hub_height=HUB_HEIGHT)
    target = params["VS_RtPwr"] / params["VS_GenEff"]
    if om < RATED_SPEED or aero.evaluate(rotor, U, om, 0.0, **geo)[2] <= target:
        return om, 0.0
    lo, hi = 0.0, math.radians(30)
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if aero.evaluate(rotor, U, om, mid, **geo)[2] > target:
            lo = mid
        else:
            hi = mid
    return om, 0.5 * (lo + hi)


class Turbine:
    """A configured run; `run()` steps it to `t_end`, writing rows through `on_row`."""

    def __init__(self, fmu, wind, t_end, dt=0.02, fixed_speed=None, fixed_pitch=None, gravity=True, tilt=True,
                 motion_in_inflow=True, rigid=False, rigid_torsion=False, ac_transfer=True, folder=None, extra=None,
                 examples=None):
        lib, ex = control.rosco_paths()
        self.examples = pathlib.Path(examples or ex)
        self.rotor = aero.Rotor.nrel5mw(self.examples, hub_radius=HUB_RADIUS)
        self.wind, self.t_end, self.dt = wind, t_end, dt
        self.fixed_speed, self.fixed_pitch = fixed_speed, fixed_pitch
        self.tilt = TILT if tilt else 0.0
        self.motion_in_inflow = motion_in_inflow
        self.ac_transfer = ac_transfer
        self.folder = pathlib.Path(folder or tempfile.mkdtemp(prefix="turbine-"))
        self.folder.mkdir(parents=True, exist_ok=True)
        self.discon = control.run_copy_of_discon(self.examples / "DISCON.IN", self.folder)
        self.params = control.discon_params(self.discon)
        om0, pitch0 = steady_start(self.rotor, wind, self.params)
        self.omega = fixed_speed if fixed_speed is not None else om0
        self.pitch = fixed_pitch if fixed_pitch is not None else pitch0
        self.controller = None if fixed_speed is not None else control.Rosco(self.discon, dt, self.folder, pitch0=self.pitch)
        self.gen_torque = aero.evaluate(self.rotor, wind.hub(0.0), self.omega, self.pitch, precone=-PRECONE, tilt=self.tilt,
                                        shear=wind.shear, hub_height=HUB_HEIGHT)[1] / GEAR
        md = read_model_description(fmu, validate=False)
        self.unzipdir = tempfile.mkdtemp(prefix="turbine-fmu-")
        extract(fmu, unzipdir=self.unzipdir)
        # The BEM of the time loop: `aero.Rotor.solve` compiled, from the FMU's own shared library.
        self.bem = aero.Compiled(self.rotor, pathlib.Path(self.unzipdir) / "binaries" / "linux64" /
                                 f"{md.coSimulation.modelIdentifier}.so")
        radii = self.rotor.r - HUB_RADIUS
        blade_file = "nrel5mw"
        if rigid or rigid_torsion:
            blade_file = str(write_stiff_blade(pathlib.Path(self.unzipdir) / "resources" / "nrel5mw", self.folder / "stiff_blade",
                                               torsion_only=not rigid))
        self.hub_r = rot(1, self.tilt)
        self.axis = self.hub_r @ np.array([1.0, 0.0, 0.0])
        self.blades = []
        for k in range(3):
            p = {"blade_file": blade_file, "root_joint": 3, "scene_load": False, "azimuth0": 2 * math.pi * k / 3,
                 "rotor_speed0": self.omega, "rotor_speed_in": self.omega, "modes_omega": self.omega,
                 "hub_radius": HUB_RADIUS, "precone": PRECONE, "damping_ratio": DAMPING / 2, "damping_omega": 1.0,
                 "gravity.x3": -9.81 if gravity else 0.0, "load_stations": ", ".join(f"{r:.6f}" for r in radii),
                 "station_load_frame": 1, "hub.theta2": self.tilt, "hub.x3": HUB_HEIGHT, "pitch": -self.pitch,
                 "dt": dt}
            p.update(extra or {})
            self.blades.append(Blade(md, self.unzipdir, f"blade{k + 1}", p, len(radii)))
        self.reads = [b.read() for b in self.blades]
        self.phi = self.phi_prev = None
        self.hub_memo = {}
        self.t = 0.0
        self.acc = 0.0
        self.length = 61.5

    def close(self):
        for b in self.blades:
            b.free()
        self.bem.close()
        if self.controller:
            self.controller.close()
        shutil.rmtree(self.unzipdir, ignore_errors=True)

    def aerodynamics(self, t):
        """Point loads of every station from its motion now (`aero.Compiled.station_loads`: the free wind
        at the station's height minus its velocity, resolved about its deformed axis, its chord
        direction giving the elastic twist; CCBlade's equations; the loads lumped and, with
        `ac_transfer`, the force's moment about the station added), in blade-frame and fixed-frame
        components: (F_blade, M_blade, F_fixed, M_fixed), each (3 blades, n, 3), views that the next
        call overwrites. Keeps (Vx, Vy, elastic twist) in `last_inflow`."""
        motion = self.bem.motion_buffer(len(self.blades))
        for k, r in enumerate(self.reads):
            motion[k] = r["stations"]
        # The inflow angles extrapolated from the last two steps: the inner stations' angles swing by up
        # to 2e-3 rad a step once a revolution (tilt, gravity), the extrapolation's error is 5e-5 rad.
        guess = self.phi if self.phi_prev is None else 2.0 * self.phi - self.phi_prev
        lb, lf, inflow, loads = self.bem.station_loads(self.wind.hub(t), self.wind.shear, HUB_HEIGHT, self.axis, self.omega,
                                                       rigid_motion=not self.motion_in_inflow,
                                                       ac_transfer=self.ac_transfer, phi0=guess)
        self.phi_prev, self.phi = self.phi, loads["phi"].copy()
        self.last_inflow = tuple(inflow)
        self.loads_blade = lb
        return lb[:, 0], lb[:, 1], lf[:, 0], lf[:, 1]

    def hub_torque(self, r):
        """The blade's torque on the hub about the shaft axis a = H ē1 (H = R_x2(tilt)): a·(M + d × F)
        with the root at d = H R_x1(ψ) R_x2(precone) (0, 0, h), i.e. F·(H (ē1 × R_x1(ψ) (h sin β, 0,
        h cos β))) = F·H (0, −z cos ψ, −z sin ψ), z = h cos β, in plain floats (called 9 times a step)."""
        z = HUB_RADIUS * math.cos(PRECONE)
        p, q = -z * math.cos(r["rotor.azimuth"]), -z * math.sin(r["rotor.azimuth"])
        ct, st = math.cos(self.tilt), math.sin(self.tilt)
        return (ct * r["root.M1"] - st * r["root.M3"]) + (st * q * r["root.F1"] + p * r["root.F2"] + ct * q * r["root.F3"])

    def _take(self, acc):
        for b in self.blades:
            b.speed_in.set([self.omega + self.dt * acc])
            b.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=self.dt)
        return [b.read_head() for b in self.blades]

    def _update(self, reads, acc):
        inertia = [r["blade.inertia_x1"] for r in reads]
        j = J_HUB + GEAR ** 2 * J_GEN + sum(inertia)
        return (-GEAR * self.gen_torque + sum(self.hub_torque(r) + ib * acc for r, ib in zip(reads, inertia))) / j

    def step(self):
        """One communication step; returns the row of outputs at its end."""
        t, h = self.t, self.dt
        self.aerodynamics(t)
        for b, loads in zip(self.blades, self.loads_blade):
            b.loads.set(loads.ravel())
        if self.controller:
            self.gen_torque, cmd = self.controller.step(t, GEAR * self.omega, self.omega, self.pitch, self.gen_torque,
                                                        self.wind.hub(t), GEN_EFF)
            self.pitch = cmd
        for b in self.blades:
            b.pitch_in.set([-self.pitch])
        iterations = 1
        if self.fixed_speed is not None:
            acc = 0.0
            reads = self._take(0.0)
        else:
            try:
                acc, reads, iterations = rotor.iterate_hub([b.fmu for b in self.blades], self._take, self._update,
                                                           self._update(self.reads, self.acc),
                                                           lambda res, a: abs(res) < HUB_TOL * abs(a) + HUB_TOL_ABS, t + h,
                                                           memo=self.hub_memo)
            except RuntimeError as e:
                raise TurbineError(f"t = {t + h:g} s: {e}") from e
        # The accepted trial is the blades' state now: its stations' motion.
        self.reads = [b.add_stations(r) for b, r in zip(self.blades, reads)]
        self.t, self.omega, self.acc = t + h, self.omega + h * acc, acc
        # Power and thrust of the loads held over the step, at its end; the torque is the station forces'
        # moment about the shaft axis (CCBlade's Q; the pitching moments left out).
        motion = self.bem.motion_buffer(len(self.blades))
        for k, r in enumerate(self.reads):
            motion[k] = r["stations"]
        power, thrust, torque = self.bem.power(self.loads_blade, self.axis, HUB_HEIGHT)
        row = {"time": self.t, "wind": self.wind.hub(self.t), "rotor_speed": self.omega,
               "azimuth": self.reads[0]["rotor.azimuth"], "pitch": self.pitch, "gen_torque": self.gen_torque,
               "gen_power": GEN_EFF * self.gen_torque * GEAR * self.omega,
               "aero_power": power, "thrust": thrust, "aero_torque": torque, "iterations": iterations}
        # The undeformed coned tip in the hub frame (Hᵀ, H = R_x2(tilt)): H R_x1(ψ) (X, 0, Z) with
        # X = ρ sin β, Z = ρ cos β, ρ = h + L; out of plane is along ē1, in plane along
        # ē1 × R_x1(ψ)(X, 0, Z) / Z = (0, −cos ψ, −sin ψ).
        rho = HUB_RADIUS + self.length
        X, Z = rho * math.sin(PRECONE), rho * math.cos(PRECONE)
        ct, st = math.cos(self.tilt), math.sin(self.tilt)
        for k, r in enumerate(self.reads):
            # e = Hᵀ (tip − hub), H = R_x2(tilt), in plain floats.
            x1, x2, x3 = r["tip.x1"], r["tip.x2"], r["tip.x3"] - HUB_HEIGHT
            e = (ct * x1 - st * x3, x2, st * x1 + ct * x3)
            sp, cp = math.sin(r["rotor.azimuth"]), math.cos(r["rotor.azimuth"])
            d1, d2, d3 = e[0] - X, e[1] + sp * Z, e[2] - cp * Z
            row[f"tip_oop_{k + 1}"] = float(d1)
            row[f"tip_ip_{k + 1}"] = float(-cp * d2 - sp * d3)
            row[f"root_M_flap_{k + 1}"] = r["root.M_flap"]
            row[f"root_M_edge_{k + 1}"] = r["root.M_edge"]
        return row

    def run(self, on_row, progress=False):
        n = int(round(self.t_end / self.dt))
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=n, unit="step", desc="turbine")
        try:
            for _ in range(n):
                try:
                    row = self.step()
                except control.ControllerError as e:
                    raise TurbineError(f"t = {self.t + self.dt:g} s: controller: {e}") from e
                except Exception as e:  # an FMU refusing a step (fmpy raises on fmi2Error/fmi2Discard)
                    if isinstance(e, TurbineError):
                        raise
                    raise TurbineError(f"t = {self.t + self.dt:g} s: FMU step failed: {e}") from e
                on_row(row)
                if bar:
                    bar.update()
        finally:
            if bar:
                bar.close()


def simulate(fmu, wind, t_end, out=None, progress=False, **kw):
    """Runs a turbine; returns the rows (dicts). With `out`, writes out/turbine.csv row by row (complete
    up to a failure, which is raised as TurbineError afterwards)."""
    rows = []
    tur = Turbine(fmu, wind, t_end, folder=kw.pop("folder", out), **kw)
    writer, fh = None, None
    if out is not None:
        fh = open(pathlib.Path(out) / "turbine.csv", "w", newline="")
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        writer.writeheader()

    def on_row(row):
        rows.append(row)
        if writer:
            writer.writerow(row)
    try:
        tur.run(on_row, progress=progress)
    finally:
        tur.close()
        if fh:
            fh.close()
    return rows


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = np.array([r["time"] for r in rows])
    col = lambda k: np.array([r[k] for r in rows])  # noqa: E731
    fig, ax = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    ax[0].plot(t, col("wind")); ax[0].set_ylabel("wind, m/s")
    ax[1].plot(t, col("rotor_speed") * 30 / math.pi); ax[1].set_ylabel("rotor speed, rpm")
    ax[2].plot(t, np.degrees(col("pitch"))); ax[2].set_ylabel("pitch, deg")
    ax[3].plot(t, col("gen_power") / 1e6, label="generator"); ax[3].plot(t, col("aero_power") / 1e6, label="aerodynamic")
    ax[3].set_ylabel("power, MW"); ax[3].legend()
    for k in (1, 2, 3):
        ax[4].plot(t, col(f"tip_oop_{k}"), label=f"blade {k}")
    ax[4].set_ylabel("tip out of plane, m"); ax[4].set_xlabel("t, s"); ax[4].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m flexblade.turbine", description=__doc__.split("\n\n")[0])
    ap.add_argument("--wind", type=float, default=11.4, help="steady hub-height wind, m/s (default 11.4)")
    ap.add_argument("--wind-file", help="CSV with columns time,wind (m/s) instead of --wind")
    ap.add_argument("--shear", type=float, default=0.0, help="power-law shear exponent (default 0)")
    ap.add_argument("--t-end", type=float, default=180.0, help="end time, s (default 180)")
    ap.add_argument("--dt", type=float, default=0.02, help="communication step, s (default 0.02)")
    ap.add_argument("--out", required=True, help="output folder: turbine.csv, turbine.png")
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "flexblade.fmu"))
    ap.add_argument("--fixed-speed", type=float, help="rotor speed, rpm (controller off)")
    ap.add_argument("--fixed-pitch", type=float, default=0.0, help="pitch, deg, ROSCO's sense (with --fixed-speed)")
    ap.add_argument("--no-gravity", action="store_true")
    ap.add_argument("--rigid", action="store_true", help="blades 1e4 times stiffer (the checks' rigid rotor)")
    ap.add_argument("--rigid-torsion", action="store_true",
                    help="blades 1e4 times stiffer in torsion only: they bend but do not twist, as ElastoDyn's")
    ap.add_argument("--set", nargs="*", default=[], metavar="name=value", help="more FMU parameters of every blade")
    ap.add_argument("--power-curve", metavar="START:STOP:STEP",
                    help="one closed-loop run per wind speed (m/s, STOP included) in parallel, resumable: "
                         "DIR/power_curve.csv and .png, the runs in DIR/runs (flexblade.power_curve)")
    ap.add_argument("--window", type=float, default=60.0, help="--power-curve: the means are over the last "
                                                                "WINDOW seconds of each run (default 60)")
    ap.add_argument("--workers", type=int, help="--power-curve: worker processes (default: 2 or fewer)")
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    wind = Wind(a.wind, a.shear, a.wind_file)
    kw = {"dt": a.dt, "gravity": not a.no_gravity, "rigid": a.rigid, "rigid_torsion": a.rigid_torsion, "progress": sys.stderr.isatty()}
    extra = {}
    for item in a.set:
        name, _, value = item.partition("=")
        for conv in (int, float):
            try:
                value = conv(value)
                break
            except ValueError:
                pass
        extra[name] = value
    kw["extra"] = extra
    if a.fixed_speed is not None:
        kw.update(fixed_speed=a.fixed_speed * math.pi / 30, fixed_pitch=math.radians(a.fixed_pitch))
    start = time.time()
    if a.power_curve:
        from . import power_curve
        try:
            winds = power_curve.parse_range(a.power_curve)
        except ValueError as e:
            ap.error(str(e))
        kw.pop("progress")
        summary, failed, ran = power_curve.power_curve(a.fmu, winds, a.t_end, out, window=a.window, workers=a.workers,
                                                       progress=sys.stderr.isatty(), **kw)
        for w, msg in failed.items():
            print(f"flexblade.turbine: {w:g} m/s failed: {msg}", file=sys.stderr)
        print(f"{len(summary)} of {len(winds)} wind speeds ({ran} run now) in {time.time() - start:.1f} s; "
              f"{out / 'power_curve.csv'}")
        return 1 if failed else 0
    rows = []
    try:
        rows = simulate(a.fmu, wind, a.t_end, out=out, **kw)
    except (TurbineError, aero.InputError, control.ControllerError) as e:
        print(f"flexblade.turbine: {e}; {out / 'turbine.csv'} holds the run up to there", file=sys.stderr)
        return 1
    finally:
        if rows:
            plot(rows, out / "turbine.png")
    last = rows[-1]
    print(f"{a.t_end:g} s in {time.time() - start:.1f} s: rotor {last['rotor_speed'] * 30 / math.pi:.3f} rpm, pitch "
          f"{math.degrees(last['pitch']):.2f} deg, generator {last['gen_power'] / 1e6:.3f} MW; {out / 'turbine.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
