"""Every packaged FMU must pass FMPy's validation and fmutool's -check, and simulate in FMPy
(Modelica Reference-FMUs' test_targets.py does the same for theirs)."""
import subprocess
import sys
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.model_description import read_model_description
from fmpy.validation import validate_fmu

# Tests taking `fmu` run once per target/fmus/*.fmu (conftest.py); none there fails collection.


def test_fmu_dir_is_not_empty(fmu_dir):
    assert any(fmu_dir.glob("*.fmu"))


def test_fmpy_validates(fmu):
    problems = validate_fmu(str(fmu))
    assert problems == [], "\n".join(problems)


def test_fmutool_check(fmu):
    # fmutool exits 7 when -check logs an error, 0 when the FMU is compliant.
    fmutool = Path(sys.executable).with_name("fmutool")
    run = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    log = run.stdout + run.stderr
    assert run.returncode == 0, log
    assert "does not validate" not in log, log
    assert "compliant with FMI-2.0" in log, log


def communication_step(md):
    """The DefaultExperiment stepSize for fixed-step FMUs, a fine grid for the others."""
    if md.coSimulation.canHandleVariableCommunicationStepSize:
        return 0.01
    assert md.defaultExperiment is not None and md.defaultExperiment.stepSize, (
        "a fixed-step FMU must give its period as DefaultExperiment stepSize")
    return float(md.defaultExperiment.stepSize)


def test_fmpy_simulates(fmu):
    md = read_model_description(str(fmu))
    h = communication_step(md)
    result = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=h)
    assert result["time"][0] == 0.0
    assert result["time"][-1] == pytest.approx(1.0, abs=h)
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), f"{name} is not finite"


def test_first_order_matches_closed_form(fmu_dir):
    fmu = fmu_dir / "first_order.fmu"
    assert fmu.is_file(), f"{fmu} missing"
    # y' = (u - y)/T_c with u = 2, T_c = 0.5, y(0) = 1: y(t) = 2 + (1 - 2) exp(-t/0.5).
    u = np.array([(0.0, 2.0), (1.0, 2.0)], dtype=[("time", np.float64), ("u", np.float64)])
    result = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.01,
                               start_values={"T_c": 0.5, "y0": 1.0}, input=u, output=["y"])
    t = result["time"]
    exact = 2.0 + (1.0 - 2.0) * np.exp(-t / 0.5)
    assert len(t) == 101 and t[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(result["y"], exact, rtol=0, atol=1e-9)


def test_summing_lag_matches_closed_form(fmu_dir):
    fmu = fmu_dir / "summing_lag.fmu"
    assert fmu.is_file(), f"{fmu} missing"
    # y' = (S - y)/T_c with ten constant inputs u[k] = k/10 (S = 5.5), T_c = 0.25, y(0) = -1:
    # y(t) = S + (y0 - S) exp(-t/T_c).
    names = [f"u[{k}]" for k in range(1, 11)]
    values = [k / 10 for k in range(1, 11)]
    u = np.array([(0.0, *values), (1.0, *values)],
                 dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    result = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.01,
                               start_values={"T_c": 0.25, "y0": -1.0}, input=u, output=["y"])
    t = result["time"]
    s = sum(values)
    exact = s + (-1.0 - s) * np.exp(-t / 0.25)
    assert len(t) == 101 and t[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(result["y"], exact, rtol=0, atol=1e-9)
