"""A user's FMU whose archive is damaged (a download cut short, a bit flipped on the way): one line naming
the .fmu and what is wrong with it, exit 2, in FMI 2.0 and 3.0, whichever part of cosim reads it."""
from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

from cli_support import assert_clean, cosim
from cosim.fmu import DEFAULT_FMU_DIR

BINARY = {"2.0": "binaries/linux64/RiseController.so", "3.0": "binaries/x86_64-linux/RiseController.so"}


def built(version: str) -> Path:
    return DEFAULT_FMU_DIR / ("fmi3" if version == "3.0" else "") / "RiseController.fmu"


def flipped(source: Path, target: Path, member: str, data_only: bool = True) -> Path:
    """A copy of source with 64 bytes of member's compressed data flipped (bad deflate data), or with only
    its CRC-32 in the central directory changed (data_only False: the data decompress, the CRC is wrong)."""
    data = bytearray(source.read_bytes())
    info = zipfile.ZipFile(source).getinfo(member)
    assert info.compress_type == zipfile.ZIP_DEFLATED and info.compress_size > 300
    if data_only:
        start = info.header_offset + 30 + len(info.filename) + len(info.extra) + 200
        for k in range(start, start + 64):
            data[k] ^= 0x5A
    else:   # the central directory's entry of member: its CRC-32 at offset 16
        name, entry = member.encode(), data.index(b"PK\x01\x02")
        while data[entry + 46:entry + 46 + len(name)] != name:
            entry = data.index(b"PK\x01\x02", entry + 4)
        data[entry + 16] ^= 0xFF
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(bytes(data))
    return target


def scenario(tmp_path: Path, fmu: Path, version: str = "2.0") -> Path:
    path = tmp_path / f"{fmu.stem}.toml"
    path.write_text(f'[simulation]\nstop_time = 1.0\nfmi_version = "{version}"\n[metrics]\nafter = 0.5\n'
                    f'[system]\ncomponents = {{ controller = "my/{fmu.name}" }}\n')
    return path


def placed(tmp_path: Path, version: str, name: str) -> Path:
    """Where a user's FMU of this version goes: my/NAME, its FMI 3.0 twin my/fmi3/NAME (cosim.versions),
    beside an intact FMI 2.0 build."""
    intact = tmp_path / "my" / name
    intact.parent.mkdir(parents=True, exist_ok=True)
    intact.write_bytes(built("2.0").read_bytes())
    return intact if version == "2.0" else tmp_path / "my" / "fmi3" / name


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_bad_deflate_data_in_the_binary_names_the_fmu_and_the_member(tmp_path: Path, version: str):
    target = flipped(built(version), placed(tmp_path, version, "Crc.fmu"), BINARY[version])
    out = cosim("run", str(scenario(tmp_path, tmp_path / "my" / "Crc.fmu", version)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"{target}: damaged archive: {BINARY[version]}:")
    assert "status" not in out.stdout   # nothing ran


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_wrong_crc_names_the_fmu_and_the_member(tmp_path: Path, version: str):
    target = flipped(built(version), placed(tmp_path, version, "Crc.fmu"), BINARY[version], data_only=False)
    out = cosim("run", str(scenario(tmp_path, tmp_path / "my" / "Crc.fmu", version)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"{target}: damaged archive: {BINARY[version]}:", "Bad CRC-32")


def test_a_damaged_model_description_is_named_by_the_interface_reader(tmp_path: Path):
    fmu = flipped(built("2.0"), tmp_path / "my" / "Md.fmu", "modelDescription.xml")
    out = cosim("run", str(scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"{fmu}: damaged archive: modelDescription.xml:")


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_truncated_fmu_says_truncated_not_not_an_fmu(tmp_path: Path, version: str):
    target = placed(tmp_path, version, "Cut.fmu")
    whole = built(version).read_bytes()
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(whole[:len(whole) // 2])   # a download cut short: no central directory
    out = cosim("run", str(scenario(tmp_path, tmp_path / "my" / "Cut.fmu", version)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"{target}: damaged archive: truncated or damaged zip archive")
    assert "not an FMU" not in out.stderr


def test_a_file_that_is_no_zip_archive_says_so(tmp_path: Path):
    fmu = tmp_path / "my" / "Text.fmu"
    fmu.parent.mkdir()
    fmu.write_text("hello")
    out = cosim("run", str(scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"{fmu}: not an FMU (not a zip archive)")
