"""Where the packaged FMUs and the mrsim binary are, and the per-FMU parametrisation.

`cargo xtask test` sets FMU_DIR (target/fmus) and MRSIM (target/release/mrsim); run by hand,
the defaults below point at the same places.
"""
import os
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("FMU_DIR", ROOT / "target" / "fmus"))
MRSIM = Path(os.environ.get("MRSIM", ROOT / "target" / "release" / "mrsim"))


def scheduled_execution_only(fmu):
    """True for an FMI 3.0 archive without CoSimulation (robot_controller): no master here
    but mrsim runs Scheduled Execution, so the Co-Simulation tests skip it
    (test_scheduled_execution.py covers it)."""
    with zipfile.ZipFile(fmu) as z:
        xml = z.read("modelDescription.xml").decode()
    return "<ScheduledExecution " in xml and "<CoSimulation " not in xml


def pytest_generate_tests(metafunc):
    # A test taking `fmu` runs once per packaged Co-Simulation FMU, with its name as its id.
    if "fmu" in metafunc.fixturenames:
        fmus = sorted(FMU_DIR.glob("*.fmu")) if FMU_DIR.is_dir() else []
        fmus = [f for f in fmus if not scheduled_execution_only(f)]
        if not fmus:
            pytest.fail(f"no .fmu files in {FMU_DIR}: run `cargo xtask fmus` first", pytrace=False)
        metafunc.parametrize("fmu", fmus, ids=[p.stem for p in fmus])
    # A test taking `fmu3` runs once per FMI 3.0 archive, FMU_DIR/fmi3/<name>.fmu.
    if "fmu3" in metafunc.fixturenames:
        fmi3 = FMU_DIR / "fmi3"
        fmus = sorted(fmi3.glob("*.fmu")) if fmi3.is_dir() else []
        fmus = [f for f in fmus if not scheduled_execution_only(f)]
        if not fmus:
            pytest.fail(f"no .fmu files in {fmi3}: run `cargo xtask fmus` first", pytrace=False)
        metafunc.parametrize("fmu3", fmus, ids=[p.stem for p in fmus])


@pytest.fixture(scope="session")
def fmu_dir():
    if not FMU_DIR.is_dir() or not any(FMU_DIR.glob("*.fmu")):
        pytest.fail(f"no .fmu files in {FMU_DIR}: run `cargo xtask fmus` first")
    return FMU_DIR


@pytest.fixture(scope="session")
def mrsim():
    if not MRSIM.is_file():
        pytest.fail(f"mrsim binary not found at {MRSIM}: run `cargo xtask test` (it builds it)")
    return MRSIM
