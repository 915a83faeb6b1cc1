"""The three-blade rotor master (`flexblade.rotor`): three instances of the flexblade FMU (fmpy's
low-level FMU2Slave) on a rigid hub and drivetrain that the master integrates; `examples/rotor3.py` is
its command line.

Each blade runs on root_joint = 3 (the rotor speed prescribed through rotor_speed_in) with azimuth0 = 0,
2π/3, 4π/3. Every communication step the master
  1. reads each blade's torque on the hub about x̄1, τ_i = root.M1 + (r_root × root.F)_1,
  2. solves the hub equation with the blades' rigid inertia I_b (output blade.inertia_x1) as the
     interface Jacobian: (J_hub + Σ I_b) Ω̇ = T_gen(Ω) + Σ (τ_i + I_b Ω̇_prev), T_gen = −k_gen Ω²
     (τ_i holds −I_b Ω̇_prev, the blade's inertial reaction to the last step's acceleration; the
     plain explicit exchange J_hub Ω̇ = T_gen + Σ τ_i is an unstable algebraic loop for small J_hub),
  3. sends Ω_{n+1} = Ω_n + h Ω̇ to all three blades (each interpolates it linearly over the step) and
     steps them.
"""

import math
import shutil
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .fmi import RealAccess, set_values

READ = ["root.F1", "root.F2", "root.F3", "root.M1", "root.M2", "root.M3", "root.M_flap", "root.M_edge",
        "rotor.speed", "rotor.azimuth", "rotor.angular_momentum", "blade.inertia_x1"]


class Blade:
    """One FMU instance: set/get by name; `read()` returns the outputs `reads` by name."""

    def __init__(self, md, unzipdir, name, params, reads=READ):
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(params)
        self.fmu.exitInitializationMode()
        self.reads = list(reads)
        self.vr = [self.vars[n].valueReference for n in self.reads]
        self.reader = RealAccess(self.fmu, self.vr)

    def set(self, values):
        set_values(self.fmu, self.vars, values)

    def read(self):
        return dict(zip(self.reads, self.reader.get().tolist()))

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def hub_torque(r, hub_radius):
    """The blade's torque on the hub about x̄1: root.M1 is taken at the root point, which sits at
    R_x(ψ)·(0, 0, h) on the hub."""
    psi = r["rotor.azimuth"]
    y, z = -hub_radius * math.sin(psi), hub_radius * math.cos(psi)
    return r["root.M1"] + y * r["root.F3"] - z * r["root.F2"]


def update(reads, inertia, j_hub, k_gen, om, dt, acc, h):
    """The interface-Jacobian update of the hub acceleration: the blades' torques τ_i(acc) from a step
    taken with hub acceleration acc give (J_hub + Σ I_b) acc' = T_gen(Ω_{n+1}) + Σ (τ_i + I_b acc)."""
    t_gen = -k_gen * (om + dt * acc) ** 2
    return (t_gen + sum(hub_torque(r, h) + ib * acc for r, ib in zip(reads, inertia))) / (j_hub + sum(inertia))


def hub_step(insts, t, dt, om, acc_prev, reads, inertia, j_hub, k_gen, h, iterate, tol, memo=None):
    """One communication step of the hub and the blades; returns (hub acceleration, blade reads,
    number of blade steps taken).

    Not iterated (`iterate` False): acc = update(τ_i(t_n), acc_prev), one exchange a step, the scheme
    as first specified. Iterated: the same update is the fixed-point map F of the step's hub
    equation; each blade's state is saved, the step is taken with a trial acc, F(acc) evaluated, the
    blades rolled back, and the secant method on F(acc) − acc (linear in acc up to the Newton
    tolerance of the blades) repeats until |F(acc) − acc| < tol (|acc| + 1e-4 rad/s²)."""
    def take(acc):
        for b in insts:
            b.set({"rotor_speed_in": om + dt * acc})
            b.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        return [b.read() for b in insts]

    acc = update(reads, inertia, j_hub, k_gen, om, dt, acc_prev, h)
    if not iterate:
        return acc, take(acc), 1
    return iterate_hub([b.fmu for b in insts], take, lambda r, a: update(r, inertia, j_hub, k_gen, om, dt, a, h), acc,
                       lambda res, a: abs(res) < tol * (abs(a) + 1e-4), t, memo)


def iterate_hub(fmus, take, fixed_point, acc, converged, t, memo=None):
    """The hub iteration with rollback: the FMUs' states are saved, `take(acc)` steps them with a trial
    hub acceleration and returns their reads, `fixed_point(reads, acc)` is the update F(acc), the FMUs
    are rolled back, and the secant method on F(acc) − acc repeats until `converged(residual, acc)`.
    Returns (acc, reads, iterations); RuntimeError after 30.

    `memo`, a dict the caller keeps from step to step, carries the last secant slope d(F − acc)/d acc:
    the second trial then takes the secant step with it instead of the fixed-point step. F − acc is
    linear in acc up to the blades' Newton tolerance and its slope a property of the blades and the
    step, so that step lands on the root, and the check at it usually ends the iteration after two
    blade steps instead of three. (The fixed-point map is not a contraction to lean on: the blades'
    rigid inertia, its interface Jacobian, overstates their torque's response within one step, and
    the NREL 5-MW blades' F' is about 0.8.)"""
    states = [f.getFMUstate() for f in fmus]
    try:
        prev = None
        slope = memo.get("slope") if memo is not None else None
        for k in range(1, 31):
            reads = take(acc)
            res = fixed_point(reads, acc) - acc
            if prev is not None and res != prev[1] and acc != prev[0] and memo is not None:
                memo["slope"] = (res - prev[1]) / (acc - prev[0])
            if converged(res, acc):
                return acc, reads, k
            for f, st in zip(fmus, states):
                f.setFMUstate(st)
            if prev is not None and res != prev[1]:
                nxt = acc - res * (acc - prev[0]) / (res - prev[1])  # the secant
            elif prev is None and slope is not None and math.isfinite(slope) and slope != 0.0:
                nxt = acc - res / slope  # the secant with the last step's slope
            else:
                nxt = acc + res  # the fixed-point step
            prev, acc = (acc, res), nxt
        raise RuntimeError(f"the hub equation did not converge in 30 iterations at t = {t:g} s (residual {res:.3e} rad/s²)")
    finally:
        for f, st in zip(fmus, states):
            f.freeFMUstate(st)


def run_rotor(fmu, stop, dt, j_hub=0.0, k_gen=0.0, omega0=0.0, params=None, blades=3, prescribed=None,
              iterate=True, tol=1e-8):
    """Runs the rotor; returns a dict of arrays: t, omega, and per blade k the READ values as 'name#k',
    plus the hub force 'hub.F1..3' (the sum of the root forces). `prescribed(t)` replaces the hub
    equation by a prescribed rotor speed."""
    params = dict(params or {})
    md = read_model_description(fmu, validate=False)
    unzipdir = tempfile.mkdtemp(prefix="rotor3-")
    extract(fmu, unzipdir=unzipdir)
    h = float(params.get("hub_radius", 0.0))
    om = prescribed(0.0) if prescribed else omega0
    insts = []
    try:
        for k in range(blades):
            p = {"root_joint": 3, "azimuth0": 2 * math.pi * k / blades, "rotor_speed0": om, "rotor_speed_in": om}
            p.update(params)
            insts.append(Blade(md, unzipdir, f"blade{k + 1}", p))
        rows = []
        reads = [b.read() for b in insts]
        inertia = [r["blade.inertia_x1"] for r in reads]
        jac = j_hub + sum(inertia)
        t, acc_prev = 0.0, 0.0
        iterations = []
        memo = {}  # the hub iteration's last secant slope (`iterate_hub`)
        n = int(round(stop / dt))

        def record():
            row = {"t": t, "omega": om}
            for k, r in enumerate(reads):
                row.update({f"{name}#{k + 1}": v for name, v in r.items()})
            for c in (1, 2, 3):
                row[f"hub.F{c}"] = sum(r[f"root.F{c}"] for r in reads)
            rows.append(row)

        record()
        for i in range(n):
            if prescribed:
                om_next = prescribed((i + 1) * dt)
                for b in insts:
                    b.set({"rotor_speed_in": om_next})
                    b.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
                acc = (om_next - om) / dt
                reads = [b.read() for b in insts]
            else:
                acc, reads, k = hub_step(insts, t, dt, om, acc_prev, reads, inertia, j_hub, k_gen, h, iterate, tol, memo)
                iterations.append(k)
            t, om, acc_prev = (i + 1) * dt, om + dt * acc, acc
            record()
    finally:
        for b in insts:
            b.free()
        shutil.rmtree(unzipdir, ignore_errors=True)
    res = {key: np.array([r[key] for r in rows]) for key in rows[0]}
    res["iterations"] = np.array([0] + iterations) if iterations else np.zeros(len(rows), dtype=int)
    return res


def single_blade(fmu, stop, dt, params=None, what="rotor.speed"):
    """One blade on the hinge (root_joint = 1): output `what` at each communication point."""
    md = read_model_description(fmu, validate=False)
    unzipdir = tempfile.mkdtemp(prefix="rotor1-")
    extract(fmu, unzipdir=unzipdir)
    b = Blade(md, unzipdir, "single", {"root_joint": 1, **(params or {})})
    try:
        t, out = 0.0, [b.read()[what]]
        for i in range(int(round(stop / dt))):
            b.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            t = (i + 1) * dt
            out.append(b.read()[what])
    finally:
        b.free()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return np.array(out)
