"""What runs on a Dask worker: one case through fmpy's simulate_fmu.

The FMU reaches the workers as bytes (scattered once per batch), so a worker needs no access to the
client's file system; each worker process extracts it once per content hash. The case's FMU messages are
captured by a logger callback: fmpy's native logger proxy forwards every instance's messages to the
Python logger registered last in the process, so all instances register one process-wide router that
hands each message to the log of the instance it names (cases may share a process: several threads
per worker, or an in-process cluster).
"""

import atexit
import itertools
import os
import shutil
import tempfile
import threading
import time
from ..fmi import logger_callbacks

_LOCK = threading.Lock()
_EXTRACTED = {}  # fmu sha256 -> (unzipdir, model description)
_NAMES = itertools.count()


def _scratch():
    """The Dask worker's local directory: Dask removes it when the worker closes and purges those of dead
    (killed) workers when the next worker starts, so a killed batch leaves no extracted FMU behind."""
    try:
        from distributed import get_worker
        return get_worker().local_directory
    except (ImportError, ValueError):  # not in a Dask worker
        return None


def _extracted(fmu_sha256, fmu_bytes):
    from fmpy import extract, read_model_description
    with _LOCK:
        hit = _EXTRACTED.get(fmu_sha256)
        if hit is None:
            tmp = tempfile.mkdtemp(prefix="flexblade-batch-", dir=_scratch())
            atexit.register(shutil.rmtree, tmp, True)
            archive = os.path.join(tmp, "flexblade.fmu")
            with open(archive, "wb") as fh:
                fh.write(fmu_bytes)
            unzipdir = extract(archive, unzipdir=os.path.join(tmp, "fmu"))
            hit = (unzipdir, read_model_description(archive, validate=False))
            _EXTRACTED[fmu_sha256] = hit
        return hit


class _Router:
    def __init__(self):
        self.logs = {}

    def __call__(self, component, instance_name, status, category, message):
        log = self.logs.get(instance_name.decode(errors="replace"))
        if log is not None:
            log.append((status, category.decode(errors="replace"), message.decode(errors="replace")))


_ROUTER = _Router()
_CALLBACKS = []


def _callbacks():
    """The process's one set of callbacks, created once and never freed. fmpy's native logger proxy
    keeps the logger registered last in a process-wide pointer and calls it for every instance: with a
    set per case, a case that finished freed the logger that the proxy still called for the cases
    running beside it in other threads, and the worker process died of a segmentation fault (about one
    batch in ten with two threads per worker)."""
    with _LOCK:
        if not _CALLBACKS:
            _CALLBACKS.append(logger_callbacks(_ROUTER))
        return _CALLBACKS[0]


def _message(log, exc):
    """The FMU's own reason (its logStatusError messages) when it logged one, else the exception."""
    errors = [m for s, c, m in log if s >= 3]  # fmi2Error, fmi2Fatal
    if errors:
        return " | ".join(errors)
    return f"{type(exc).__name__}: {exc}"


def run_case(fmu_sha256, fmu_bytes, case, params, stop_time, output_interval, outputs):
    """Runs one case. Never raises for a failure of the case itself: returns a dict with status "ok"
    (and the result, a structured array of time and `outputs`) or "failed" (and the message)."""
    from fmpy import simulate_fmu
    from fmpy.fmi2 import FMU2Slave

    # The CPU-time window lies inside the wall-time window (started after it, stopped before it), so
    # that one thread's CPU time never exceeds the wall time even for a case of a few milliseconds.
    t0, c0 = time.perf_counter(), time.thread_time()

    def times():
        cpu = time.thread_time() - c0
        return {"cpu_time": cpu, "wall_time": time.perf_counter() - t0}

    log = []
    name = f"{case}#{os.getpid()}.{next(_NAMES)}"
    fmu = None
    try:
        unzipdir, md = _extracted(fmu_sha256, fmu_bytes)
        with _LOCK:
            _ROUTER.logs[name] = log
        callbacks = _callbacks()
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName=name)
        fmu.instantiate(callbacks=callbacks)
        result = simulate_fmu(unzipdir, model_description=md, fmu_instance=fmu, start_values=dict(params),
                              stop_time=stop_time, output_interval=output_interval, output=list(outputs))
        warnings = [m for s, c, m in log if s == 1]
        return {"status": "ok", "result": result, **times(), "message": " | ".join(warnings)[:2000]}
    except Exception as exc:  # the batch goes on: the case is recorded as failed
        return {"status": "failed", "message": _message(log, exc)[:2000], **times()}
    finally:
        if fmu is not None:
            try:
                fmu.freeInstance()
            except Exception:
                pass
        with _LOCK:
            _ROUTER.logs.pop(name, None)
