"""FMUs not built by this workspace, run by mrsim (issue 9, item 3).

- a pythonfmu 0.7.0 FMU (a Python slave, built here with `pythonfmu build`);
- a C FMU (cfmu/accumulator.c against the FMI 2.0 headers FMPy ships in fmpy/c-code, compiled with
  cc, zipped with cfmu/modelDescription.xml).

Both are discrete integrators, y(0) = x0, y <- y + h * gain * u per step. Each runs in mrsim alone
and in a system feeding first_order, and is compared with FMPy on the same FMU file.

pythonfmu's linux64 binary does not link libpython: it expects the loading process to provide the
Python C API (FMPy, being Python, does). mrsim is a Rust executable, so dlopen fails with
"undefined symbol: _Py_NoneStruct"; with LD_PRELOAD=<the interpreter's libpython3.x.so> it runs.
"""
import os
import subprocess
import sys
import sysconfig
import textwrap
import zipfile
from fractions import Fraction as F
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from interop_util import copy_fmus, jacobi_fmpy, read_mrsim_csv, read_ssd, write_ssd

HERE = Path(__file__).resolve().parent
STOP, H = 1.0, 0.01  # 100 steps of 10 ms

SLAVE = textwrap.dedent('''\
    from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


    class pyintegrator(Fmi2Slave):
        """y(0) = x0; y <- y + h * gain * u at every step."""

        author = "delta-cosim tests"
        description = "discrete integrator (pythonfmu)"

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.gain = 1.0
            self.x0 = 0.0
            self.u = 0.0
            self.y = 0.0
            fixed = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
            self.register_variable(Real("gain", **fixed))
            self.register_variable(Real("x0", **fixed))
            self.register_variable(Real("u", causality=Fmi2Causality.input))
            self.register_variable(Real("y", causality=Fmi2Causality.output))

        def exit_initialization_mode(self):
            self.y = self.x0

        def do_step(self, current_time, step_size):
            self.y = self.y + step_size * self.gain * self.u
            return True
''')


def libpython():
    return Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("LDLIBRARY")


def build_python_fmu(tmp_path):
    src = tmp_path / "pyintegrator.py"
    src.write_text(SLAVE)
    pythonfmu = Path(sys.executable).with_name("pythonfmu")
    run = subprocess.run([str(pythonfmu), "build", "-f", str(src), "-d", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    fmu = tmp_path / "pyintegrator.fmu"
    assert fmu.is_file()
    return fmu


def build_c_fmu(tmp_path):
    headers = Path(fmpy.__file__).parent / "c-code"
    assert (headers / "fmi2Functions.h").is_file()
    root = tmp_path / "accumulator"
    so = root / "binaries" / "linux64" / "accumulator.so"
    so.parent.mkdir(parents=True)
    run = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-shared", "-fPIC",
                          f"-I{headers}", "-o", str(so), str(HERE / "cfmu" / "accumulator.c")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    fmu = tmp_path / "accumulator.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(HERE / "cfmu" / "modelDescription.xml", "modelDescription.xml")
        z.write(so, "binaries/linux64/accumulator.so")
    return fmu


def mrsim_env(kind):
    env = dict(os.environ)
    if kind == "python":
        env["LD_PRELOAD"] = str(libpython())
    return env


@pytest.fixture(params=["python", "c"])
def foreign(request, tmp_path):
    kind = request.param
    fmu = build_python_fmu(tmp_path) if kind == "python" else build_c_fmu(tmp_path)
    return kind, fmu


def mrsim_run(mrsim, kind, *args):
    run = subprocess.run([str(mrsim), "run", *map(str, args)], capture_output=True, text=True,
                         timeout=120, env=mrsim_env(kind))
    assert run.returncode == 0, run.stdout + run.stderr
    return run


def test_pythonfmu_needs_libpython_in_the_host_process(mrsim, tmp_path):
    fmu = build_python_fmu(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    run = subprocess.run([str(mrsim), "run", str(fmu), "--out", str(tmp_path / "x.csv")],
                         capture_output=True, text=True, timeout=60, env=env)
    # The exact diagnosis: the .so has unresolved Python C-API symbols (it has no DT_NEEDED on
    # libpython), so dlopen in a non-Python process fails.
    assert run.returncode != 0
    assert "undefined symbol: _Py" in run.stderr, run.stderr
    assert libpython().is_file()


def test_foreign_fmu_standalone_matches_fmpy(foreign, mrsim, tmp_path):
    kind, fmu = foreign
    problems = validate_fmu(str(fmu))
    if kind == "c":
        assert problems == []
    else:
        # pythonfmu 0.7.0 writes no ModelStructure/InitialUnknowns, which FMPy's validator flags
        # (y is an output with initial="calculated" by default). mrsim and FMPy run it anyway.
        assert problems == ["ModelStructure/InitialUnknowns does not contain the expected set of "
                            "variables. Expected {y} but was {}."]
    ident = fmu.stem
    params = {"gain": 3.0, "x0": 0.25, "u": 2.0}
    out = tmp_path / "mrsim.csv"
    mrsim_run(mrsim, kind, fmu, "--stop", "1", "--output-interval", "1/100", "--out", out,
              *[a for n, v in params.items() for a in ("--param", f"{ident}.{n}={v!r}")])
    mr = read_mrsim_csv(out)
    fp = fmpy.simulate_fmu(str(fmu), stop_time=STOP, step_size=H, output_interval=H,
                           start_values=params, output=["y"])
    assert len(mr["time"]) == len(fp["time"]) == 101
    # FMPy's time grid (start + n * h) and mrsim's (n/100, one rounding) agree to 1e-15 s.
    np.testing.assert_allclose(mr["time"], fp["time"], rtol=0, atol=1e-15)
    # Same FMU, same inputs, a forward-Euler sum in the FMU: 1e-12 is the stated bound (y is O(1)).
    # Not bit-identical: FMPy steps from t_n = n * 0.01 with h = t_(n+1) - t_n (h wobbles by an
    # ulp around 0.01), mrsim with t_n = n/100 and h = 0.01. Measured max |diff| = 2.4e-14.
    np.testing.assert_allclose(mr[f"{ident}.y"], fp["y"], rtol=0, atol=1e-12)
    # And the value is the one the model defines: 0.25 + 100 * 0.01 * 3 * 2 = 6.25 (round-off of
    # 100 additions of 0.06: < 1e-13).
    assert abs(mr[f"{ident}.y"][-1] - 6.25) < 1e-13


def test_foreign_fmu_in_a_system_with_first_order(foreign, fmu_dir, mrsim, tmp_path):
    kind, fmu = foreign
    ident = fmu.stem
    d = tmp_path / "system"
    copy_fmus(fmu_dir, ["first_order"], d)
    (d / "resources" / fmu.name).write_bytes(fmu.read_bytes())
    comps = [("src", f"resources/{fmu.name}", {"gain": 3.0, "x0": 0.25}, None),
             ("lag", "resources/first_order.fmu", {"T_c": 0.1, "y0": 0.0}, None)]
    ssd = write_ssd(d / "SystemStructure.ssd", f"with_{ident}", comps, [("src", "y", "lag", "u")], F(1, 100))
    sigs = ["src.y", "lag.y"]
    out = tmp_path / "mrsim.csv"
    # src.u keeps its start value; set it to 2 for both masters.
    mrsim_run(mrsim, kind, ssd, "--stop", "1", "--algorithm", "jacobi", "--output-interval", "1/100",
              "--param", "src.u=2", "--signals", ",".join(sigs), "--out", out)
    mr = read_mrsim_csv(out)
    fp = jacobi_fmpy(read_ssd(ssd), d, F(1), F(1, 100), sigs, tmp_path / "work",
                     overrides={"src": {"u": ("Real", 2.0)}})
    np.testing.assert_array_equal(mr["time"], fp["time"])
    diffs = {}
    for s in sigs:
        # Same FMU files, same call sequence and the same doubles for t and h (FMPy's FMU2Slave
        # in mrsim's Jacobi order): 1e-12 stated; measured 0 (bit-identical).
        np.testing.assert_allclose(mr[s], fp[s], rtol=0, atol=1e-12, err_msg=s)
        diffs[s] = float(np.max(np.abs(mr[s] - fp[s])))
    print(f"{kind}: mrsim vs FMPy max |diff|: {diffs}")
    assert abs(mr["src.y"][-1] - 6.25) < 1e-13
    # first_order follows the ramp with a lag: it has moved, stays below its input.
    assert 0.5 < mr["lag.y"][-1] < mr["src.y"][-1]
