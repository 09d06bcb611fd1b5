"""Tools outside Python that some tests need (mingw-w64, Wine): present, or the test
says which Debian package to install. Skipped on a developer's machine without
them; under CI (CI=true) a missing tool is a failure, since .ci/run installs
every one of them (`make toolchains`)."""
from __future__ import annotations

import os
import shutil

import pytest


def require(command: str, package: str, path: str | None = None) -> str:
    found = shutil.which(command, path=path) if path else shutil.which(command)
    if found:
        return found
    message = f"{command} not found: install the Debian package {package} (`make toolchains`)"
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(message, pytrace=False)
    pytest.skip(message)


def require_wine() -> str:
    return (shutil.which("wine64") or shutil.which("wine64", path="/usr/lib/wine")
            or require("wine", "wine64"))
