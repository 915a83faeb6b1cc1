"""ROSCO's compiled controller (`rosco/lib/libdiscon.so`) through the same avrSWAP calls as ROSCO's own
`ControllerInterface` (`flexblade.control`), with what a time loop needs that it leaves out: the fail flag
checked after every call (ControllerInterface checks it only after the first one and swallows that
error), a per-run copy of DISCON.IN with LoggingLevel 0 and an absolute PerfFileName, and a private
copy of the library per controller, since the library keeps its state in its own memory (two
controllers on one copy would share it)."""

import ctypes
import pathlib
import re
import shutil
import tempfile

import numpy as np


class ControllerError(RuntimeError):
    """The controller reported a failure (aviFAIL < 0); the message is its avcMSG."""


def rosco_paths():
    """(libdiscon.so, the NREL-5MW case folder) of the installed `rosco` package."""
    import importlib.util
    pkg = pathlib.Path(importlib.util.find_spec("rosco").origin).parent
    return pkg / "lib" / "libdiscon.so", pkg.parent / "Examples" / "Test_Cases" / "NREL-5MW"


def discon_value(text, key):
    """The value (first field) of the DISCON.IN line naming `key` after its '!'."""
    for line in text.splitlines():
        head, _, comment = line.partition("!")
        if comment.split() and comment.split()[0] == key:
            return head.split()[0]
    raise KeyError(key)


def run_copy_of_discon(src, folder, perf_file=None, logging_level=0):
    """Writes DISCON.IN into `folder` with LoggingLevel set and PerfFileName made absolute (against the
    source's folder); returns its path."""
    src = pathlib.Path(src)
    text = src.read_text()
    perf = pathlib.Path(perf_file) if perf_file else src.parent / discon_value(text, "PerfFileName").strip('"')
    out = []
    for line in text.splitlines():
        head, sep, comment = line.partition("!")
        key = comment.split()[0] if comment.split() else ""
        if key == "LoggingLevel":
            line = f"{logging_level:<20}{sep}{comment}"
        elif key == "PerfFileName":
            line = f'"{perf.resolve()}"    {sep}{comment}'
        out.append(line)
    dst = pathlib.Path(folder) / "DISCON.IN"
    dst.write_text("\n".join(out) + "\n")
    return dst


class Rosco:
    """One ROSCO controller. `step` takes the measurements of a communication step and returns the
    generator torque (N m, high-speed shaft) and collective pitch command (rad, positive to feather)."""

    def __init__(self, discon_in, dt, folder, lib=None, blades=3, pitch0=0.0, name="flexblade"):
        lib = pathlib.Path(lib or rosco_paths()[0])
        self.folder = pathlib.Path(folder)
        self._lib_copy = pathlib.Path(tempfile.mkdtemp(prefix="rosco-lib-")) / lib.name
        shutil.copy2(lib, self._lib_copy)
        # The wheel's vendored libraries (libgfortran, ...) are found through the original's RPATH
        # ($ORIGIN/../../rosco.libs), which the copy lacks: loaded first, globally, they satisfy it.
        vendored = lib.parents[2] / "rosco.libs"
        for dep in sorted(vendored.glob("*.so*"), key=lambda p: ("quadmath" not in p.name, p.name)):
            ctypes.CDLL(str(dep), mode=ctypes.RTLD_GLOBAL)
        self.lib = ctypes.cdll.LoadLibrary(str(self._lib_copy))
        self.lib.DISCON.argtypes = [ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_int32), ctypes.c_char_p,
                                    ctypes.c_char_p, ctypes.c_char_p]
        self.infile = str(discon_in).encode()
        self.outname = str(self.folder / name).encode()
        self.msg = ctypes.create_string_buffer(1000)
        self.fail = ctypes.c_int32(0)
        self.swap = np.zeros(500, dtype=np.float32)
        self.dt, self.blades = dt, blades
        self.swap[2], self.swap[60] = dt, blades
        self.swap[48], self.swap[49], self.swap[50], self.swap[51] = 1000, len(self.infile), len(self.outname), 1000
        self.swap[[3, 32, 33]] = pitch0
        self.started = False

    def _call(self, status, t):
        self.swap[0], self.swap[1] = status, t
        self.lib.DISCON(self.swap.ctypes.data_as(ctypes.POINTER(ctypes.c_float)), ctypes.byref(self.fail),
                        self.infile, self.outname, self.msg)
        if self.fail.value < 0:
            text = self.msg.value.decode(errors="replace").strip()
            raise ControllerError(f"ROSCO failed at t = {t:g} s (aviFAIL = {self.fail.value}): {text}")

    def step(self, t, gen_speed, rotor_speed, pitch, gen_torque, wind, gen_eff):
        """One controller call (iStatus 0 at the first, then 1). Measurements: generator and rotor
        speed (rad/s), blade pitch (rad, positive to feather), the last generator torque (N m), the hub
        height wind (m/s), generator efficiency (fraction, for the electrical power ROSCO reads)."""
        s = self.swap
        s[3] = s[32] = s[33] = pitch
        s[14] = gen_speed * gen_torque * gen_eff
        s[19], s[20], s[22], s[26] = gen_speed, rotor_speed, gen_torque, wind
        self._call(1 if self.started else 0, t)
        self.started = True
        return float(s[46]), float(s[41])

    def close(self):
        """Ends the run (iStatus −1) and drops the private library copy."""
        if self.started:
            try:
                self._call(-1, float(self.swap[1]))
            except ControllerError:
                pass
        shutil.rmtree(self._lib_copy.parent, ignore_errors=True)


def discon_params(path):
    """The DISCON.IN values the turbine master reads: VS_TSRopt, WE_BladeRadius, WE_GearboxRatio,
    VS_RtPwr, VS_GenEff (fraction), PC_RefSpd (rad/s, generator), WE_Jtot."""
    text = pathlib.Path(path).read_text()
    f = lambda k: float(re.sub(r"[dD]", "e", discon_value(text, k)))  # noqa: E731
    return {"VS_TSRopt": f("VS_TSRopt"), "WE_BladeRadius": f("WE_BladeRadius"), "WE_GearboxRatio": f("WE_GearboxRatio"),
            "VS_RtPwr": f("VS_RtPwr"), "VS_GenEff": f("VS_GenEff") / 100.0, "PC_RefSpd": f("PC_RefSpd"),
            "WE_Jtot": f("WE_Jtot")}
