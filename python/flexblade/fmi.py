"""Small fmpy helpers shared by the fmpy tests, the examples, the rotor and turbine masters and the batch
runner (`flexblade.fmi`)."""

import ctypes


def set_values(fmu, variables, values):
    """Sets `values` ({name: value}) on an fmpy FMU2Slave with the setter of each variable's type in the
    model description; `variables` maps names to fmpy's ModelVariable."""
    for name, value in values.items():
        v = variables[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setString([v.valueReference], [value])


# Every logger registered with fmpy's native logger proxy, kept for the life of the process: the proxy
# (fmpy/logging, one per process) holds the C pointer of the last logger registered, not a reference to
# it, and fmpy's default callbacks forward through that pointer too. Once the callbacks of a finished
# instance were collected, the next FMU that logged through the proxy called freed memory: the
# fmucontainer runtime, which logs while it instantiates, crashed the test process (segfault in
# fmi2Instantiate after test_guid_mismatch).
_REGISTERED = []


def logger_callbacks(logger):
    """fmi2 callback functions with fmpy's allocator and `logger(component, instance_name, status,
    category, message)` as the logger, registered with fmpy's logger proxy and kept alive for the
    process (see _REGISTERED)."""
    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(callbacks))
    _REGISTERED.append(callbacks)
    return callbacks


class RealAccess:
    """fmi2GetReal and fmi2SetReal of one fixed list of value references, with the arrays allocated once,
    through the library's own functions as fmpy declares them (its argument types), checking the status
    as fmpy does: FMICallException past a warning. fmpy's `getReal` and `setReal` build both ctypes
    arrays from Python objects on every call (177 µs to read the turbine blade's 356 outputs, 10 µs
    this way), and even its plain `fmi2GetReal` wrapper adds 1.7 µs a call (4.1 against 2.3 µs for
    14 values), and a turbine step makes some 21 such calls. With an `fmiCallLogger` on the FMU, fmpy's
    wrappers are used, so that the calls are logged."""

    def __init__(self, fmu, vrs):
        import numpy as np
        from fmpy.fmi2 import fmi2Real, fmi2ValueReference
        self.fmu, self.n = fmu, len(vrs)
        self.vr = (fmi2ValueReference * self.n)(*vrs)
        self.buf = (fmi2Real * self.n)()
        self.view = np.frombuffer(self.buf, dtype=np.float64)
        # fmpy gave these function objects their argtypes when it loaded the library (ctypes keeps one
        # object per name on the CDLL).
        self._raw = fmu.fmiCallLogger is None
        self._get, self._set = fmu.dll.fmi2GetReal, fmu.dll.fmi2SetReal

    def get(self):
        """The values now, a new numpy array."""
        self._call(self._get, "fmi2GetReal")
        return self.view.copy()

    def set(self, values):
        """Sets the values (a sequence of n numbers)."""
        self.view[:] = values
        self._call(self._set, "fmi2SetReal")

    def _call(self, raw, name):
        if self._raw:
            status = raw(self.fmu.component, self.vr, self.n, self.buf)
            if status > 1:
                from fmpy.fmi1 import FMICallException
                raise FMICallException(function=name, status=status)
        else:
            getattr(self.fmu, name)(self.fmu.component, self.vr, self.n, self.buf)
