"""Running `python -m cosim` as a user does, and what every failure of it must look like."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from cosim.exits import EXIT_CODES

ROOT = Path(__file__).resolve().parent.parent
PYTHON = sys.executable


def cosim(*args: str, timeout: float = 300, prefix: tuple[str, ...] = ()) -> subprocess.CompletedProcess:
    """The command line, in the repository; `prefix` wraps it (e.g. a namespace with its own mounts)."""
    return subprocess.run([*prefix, PYTHON, "-m", "cosim", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def assert_clean(out: subprocess.CompletedProcess, code: int | None = None, *words: str) -> None:
    """No traceback reached the user, the exit status is one the README lists (or `code`), and an error
    is one line that holds every word."""
    said = out.stdout + out.stderr
    assert "Traceback" not in said and "internal error" not in said, said[-3000:]
    assert out.returncode in EXIT_CODES and out.returncode != 3, (out.returncode, said[-3000:])
    if code is not None:
        assert out.returncode == code, (out.returncode, said[-3000:])
    if out.returncode in (1, 2) and out.stderr.strip():
        assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    for word in words:
        assert word in out.stderr, (word, out.stderr)


def namespace(script: str) -> list[str] | None:
    """sh -c SCRIPT in a private mount namespace (unshare -rm: no privilege needed), to mount a small or
    read-only tmpfs; None where the kernel does not allow it."""
    if shutil.which("unshare") is None:
        return None
    probe = subprocess.run(["unshare", "-rm", "sh", "-c", "mount -t tmpfs -o size=4k tmpfs /mnt"],
                           capture_output=True)
    return ["unshare", "-rm", "sh", "-c", script] if probe.returncode == 0 else None
