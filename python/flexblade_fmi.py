"""Small fmpy helpers shared by the fmpy tests, the examples and the batch runner (python/ on the path)."""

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


def logger_callbacks(logger):
    """fmi2 callback functions with fmpy's allocator and `logger(component, instance_name, status,
    category, message)` as the logger (kept alive by fmpy's logger proxy)."""
    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks
