"""The `cosim` command (python -m cosim, and the console script): cosim.cli.main in a process of its own.

What belongs to the process and not to the library: NumPy's OpenBLAS is asked for one thread
(unless the user chose otherwise) before anything imports it, as no command does linear algebra
that threads would speed up and its idle threads spin at start-up, on the other core; and the
interpreter's teardown is skipped once the command is done and no other thread is left (its
atexit handlers still run, its output is flushed; every file the command writes is closed before
main() returns): see _leave.
"""
import os
import sys
import threading


def command() -> None:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    try:
        from . import phases
        with phases.span("import"):
            from .cli import main
        code = main()
        phases.mark("exit")   # what follows is the interpreter's teardown
    except KeyboardInterrupt:   # Ctrl-C while Python imports the package, before main() can say it
        print("interrupted (Ctrl-C)", file=sys.stderr)
        code = 130
    if code == 130 and threading.active_count() > 1:
        # Interrupted with a Dask cluster that a second Ctrl-C left running: what was computed is written;
        # leave without waiting for (or hearing the complaints of) its threads, our extracted FMUs removed.
        fmu = sys.modules.get("cosim.fmu")
        if fmu is not None:
            fmu.remove_extracted()
        _flushed()
        os._exit(code)
    _leave(code)


def _flushed() -> bool:
    """Python's stdout and stderr (those still open) and every C stdio stream (an FMU's printf) flushed:
    os._exit flushes none of them. False if one could not be (a closed pipe, a full disk)."""
    try:
        for stream in (sys.stdout, sys.stderr):
            if stream is not None:   # None: the command was started with that descriptor closed (>&-)
                stream.flush()
    except (OSError, ValueError):
        return False
    if os.name == "posix":
        import ctypes
        ctypes.CDLL(None).fflush(None)   # fflush(NULL): every output stream of the C library
    return True


def _leave(code: int) -> None:
    """Exit with `code` without the interpreter's teardown when nothing but this thread is left: output
    flushed (_flushed) and the atexit handlers run here (the extracted FMUs removed, a library's own
    clean-up), then os._exit, which skips only the freeing of every module's objects (0.008-0.014 s).
    With other threads alive (a Dask cluster's, a user's), or a stream that cannot be flushed (a closed
    pipe), the usual exit: it joins the threads and reports the stream as Python does."""
    if threading.active_count() == 1 and _flushed():
        import atexit
        atexit._run_exitfuncs()   # what sys.exit would run, in the same order (the last registered first)
        try:
            _flushed()   # what the handlers printed
        finally:
            os._exit(code)
    import gc
    gc.freeze()   # the teardown's garbage-collector passes over every module's objects were most of its time
    sys.exit(code)


if __name__ == "__main__":
    command()
