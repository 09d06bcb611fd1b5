"""VDMCheck2, the INTO-CPS FMI 2 checker, fetched through Maven and run with java.

    python tools/vdmcheck.py FMU...      # prints each verdict; exit 1 if any FMU has errors

setup() runs `mvn dependency:copy-dependencies` on tools/vdmcheck/pom.xml into
build/vdmcheck/ (versions stripped: VDMCheck calls xsd2vdm.jar and vdmj.jar by
those names) and unpacks the schema (fmi2schema/) and the static and rule VDM
models (fmi2-static-model/, fmi2-rule-model/) that its jars carry, since it
reads them from the folder it runs in. check() returns the printed verdict:
VDMCheck exits 0 whatever it finds, so the verdict is read from its output.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
POM = ROOT / "tools" / "vdmcheck" / "pom.xml"
HOME = ROOT / "build" / "vdmcheck"
UNPACK = {"vdmcheck2.jar": "fmi2schema/", "static-model.jar": "fmi2-static-model/", "rule-model.jar": "fmi2-rule-model/"}


def setup(home: Path = HOME) -> Path:
    if all((home / folder).is_dir() for folder in UNPACK.values()):
        return home
    for tool in ("mvn", "java"):
        if shutil.which(tool) is None:
            raise RuntimeError(f"VDMCheck needs {tool} on PATH (Java 17 and Maven 3.8 are the project's)")
    result = subprocess.run(["mvn", "-q", "-B", "-f", str(POM), "dependency:copy-dependencies",
                             "-Dmdep.stripVersion=true", f"-DoutputDirectory={home}"],
                            capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"mvn could not fetch VDMCheck2:\n{result.stdout[-2000:]}{result.stderr[-2000:]}")
    for jar, folder in UNPACK.items():
        with zipfile.ZipFile(home / jar) as archive:
            archive.extractall(home, [n for n in archive.namelist() if n.startswith(folder)])
    return home


def check(fmu: Path, home: Path = HOME) -> tuple[bool, str]:
    """(no errors, VDMCheck's output) for one .fmu."""
    result = subprocess.run(["java", "-cp", "*", "VDMCheck", str(Path(fmu).resolve())], cwd=home,
                            capture_output=True, text=True, timeout=300)
    output = result.stdout + result.stderr
    ok = result.returncode == 0 and "No errors found." in output and "Errors found" not in output \
        and "Cannot find" not in output and "Exception" not in output
    return ok, output


def main(argv: list[str]) -> int:
    home = setup()
    failed = 0
    for fmu in argv:
        ok, output = check(Path(fmu), home)
        print(f"== {fmu}: {'no errors' if ok else 'ERRORS'}\n{output.strip()}")
        failed += not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
