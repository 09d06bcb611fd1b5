"""An output folder is checked before anything is computed: a run, a verification or a campaign
that could not write its results is refused at once (exit 2), not after minutes of work.

The check creates nothing: it finds the deepest folder of the path that exists, refuses a file
in the way or a name the file system cannot hold, and writes and removes a small probe file
there (a read-only file system, no permission or a full disk fail that write).
"""
from __future__ import annotations

import errno
import os
import tempfile
from pathlib import Path

from .errors import OutputError

PROBE_BYTES = 4096   # one page: a full disk refuses it


def _exists(path: Path) -> bool:
    try:
        os.stat(path)
    except (FileNotFoundError, NotADirectoryError):
        return False
    except OSError as error:
        if error.errno == errno.ENAMETOOLONG:
            return False
        raise
    return True


def _name_max(folder: Path) -> int:
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def _probe(folder: Path) -> None:
    with tempfile.NamedTemporaryFile(dir=folder, prefix=".cosim-write-probe-") as f:
        f.write(b"\0" * PROBE_BYTES)
        f.flush()
        os.fsync(f.fileno())


def check_writable(path: Path, option: str = "--out") -> None:
    """OutputError naming the option and the path when results could not be written to `path`."""
    path = Path(path)
    where = f"{option} {path}"
    existing, missing = path, []
    try:
        while not _exists(existing):
            missing.append(existing.name)
            existing = existing.parent
        if not existing.is_dir():
            what = "is a file" if existing == path else f"goes through {existing}, which is a file"
            raise OutputError(f"{where}: {what}, not a folder")
        limit = _name_max(existing)
        for name in missing:
            if len(os.fsencode(name)) > limit:
                raise OutputError(f"{where}: the name {name[:16]}... is {len(os.fsencode(name))} bytes long; "
                                  f"this file system allows at most {limit}")
        _probe(existing)
    except OutputError:
        raise
    except OSError as error:
        raise OutputError(f"{where}: cannot write in {existing}: {error.strerror or error}") from None
