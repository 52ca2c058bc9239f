"""Every FMU the build ships, FMI 2.0 and FMI 3.0 alike, is under 2 MB
(10^6 bytes each), all its platforms' binaries included, so that it
travels by mail and through partners' upload limits."""

import pathlib

import pytest

FMU_DIR = pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu"
FMUS = ["TrackSubgrade", "TrackSubgradeContact", "VehicleCRH2C", "VehicleCRH2CForceIn"]
LIMIT = 2_000_000


@pytest.mark.parametrize("folder", [".", "fmi3"])
@pytest.mark.parametrize("name", FMUS)
def test_fmu_is_under_2_mb(folder, name):
    path = FMU_DIR / folder / f"{name}.fmu"
    size = path.stat().st_size
    print(f"{path}: {size} bytes")
    assert size < LIMIT, f"{path} is {size} bytes, limit {LIMIT}"
