"""An FMU's zip archive as cosim reads it (cosim.interface its modelDescription.xml, cosim.fmu what it
extracts): one sentence naming the file for an archive that is damaged, truncated or not a zip."""
from __future__ import annotations

import zipfile
import zlib
from pathlib import Path

# What zipfile raises on bad data: a bad CRC or header (BadZipFile), bad deflate data (zlib.error), a
# member that ends early (EOFError).
DAMAGE = (zipfile.BadZipFile, zlib.error, EOFError)
_LOCAL_HEADER = b"PK\x03\x04"   # how every zip archive, an FMU's too, begins


def unreadable(path: str | Path) -> str:
    """Why zipfile cannot open the file: a zip archive that ends early (a download cut short: its central
    directory, at the end, is missing), or not a zip archive at all."""
    try:
        with open(path, "rb") as file:
            head = file.read(len(_LOCAL_HEADER))
    except OSError:
        head = b""
    if head == _LOCAL_HEADER:
        return (f"{path}: damaged archive: truncated or damaged zip archive (its central directory is missing "
                f"or unreadable; an incomplete download?)")
    return f"{path}: not an FMU (not a zip archive)"


def damaged(path: str | Path, member: str, error: BaseException) -> str:
    """A member whose data do not decompress or whose CRC is wrong."""
    return f"{path}: damaged archive: {member}: {error}"
