"""Where cosim finds the built FMUs and its native stepping loop, from any working directory.

The first of these that holds fmus/ is used:

1. the folder named by the environment variable COSIM_BUILD_DIR (fmus/*.fmu, lib/libcosimloop.so),
2. the installed package's own copy, cosim/_build/ (``pip install .`` builds and ships it),
3. build/ of the source tree this package sits in (``make setup`` or ``python build.py``).

When none has fmus/, the source tree's build/ is named in the error that says to build it.
"""
from __future__ import annotations

import os
from pathlib import Path

ENVIRONMENT_VARIABLE = "COSIM_BUILD_DIR"
PACKAGE_BUILD = Path(__file__).resolve().parent / "_build"
SOURCE_BUILD = Path(__file__).resolve().parent.parent / "build"
HOW_TO_BUILD = "run `make setup` in the repository (or `.venv/bin/python build.py`), or point COSIM_BUILD_DIR at a build folder"


def build_dir() -> Path:
    """The build folder in use (see the module's docstring for the order)."""
    given = os.environ.get(ENVIRONMENT_VARIABLE)
    if given:
        return Path(given).expanduser().resolve()
    for candidate in (PACKAGE_BUILD, SOURCE_BUILD):
        if (candidate / "fmus").is_dir():
            return candidate
    return SOURCE_BUILD
