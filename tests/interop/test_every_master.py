"""Our FMUs and the shipped systems in other masters (issue 14): any communication step, the
shipped .ssp files unchanged, and how each master's results compare with mrsim's exact run.

Masters: libcosim 0.11.2 (libcosimpy 0.0.6) in a subprocess (libcosim_run.py), FMPy 0.3.32
(simulate_fmu on every FMU, simulate_ssp on the systems), OMSimulator where it is installed.

Bounds (derived in docs/compatibility.md, section "How results compare"):
- one rate (observers, everything at 1 ms): a master that exchanges as libcosim does (every FMU
  steps, then the connections transfer) is mrsim's `--algorithm jacobi` exactly; equality to
  1e-9 (round-off from libcosim's integer-nanosecond step sizes only);
- robotenis/paddle: the periodic FMUs tick on their own exact clocks whatever the master's step
  (each tick samples at the first communication point at or after it, at most one base step
  late). A master that exchanges as libcosim does delays every feedthrough link by one step,
  so the camera -> controller -> planner chain, resolved within one instant by mrsim, loses
  up to a frame per link: libcosim's camera-frame tracking error is bounded by mrsim's
  `--algorithm jacobi` run, and mrsim's exact run is printed beside it.
"""
import shutil
import subprocess
import sys
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest

from interop_util import copy_fmus, read_ssd, run_libcosim, run_mrsim, write_ssd, zip_ssp

J = ["[1]", "[2]", "[3]"]
TRACK = ["delta.P" + j for j in J] + ["ball.p" + j for j in J]
# physics.md §6.3: the ball's desired camera-frame position, the camera pose on the platform.
P_STAR = np.array([0.0, 0.0, 0.35])
R_CW = np.array([1.0, -1.0, -1.0])
CAMERA_OFFSET = np.array([0.0, 0.0, -0.05])


def libcosim(ssp, stop, signals, tmp_path, tag):
    return run_libcosim(ssp, stop, signals, tmp_path / f"{tag}-libcosim.json")


def error_lines(log):
    return [line for line in log.splitlines() if "error" in line.lower()]


def tracking_error(t, columns, after=0.5):
    """|e| = |p* - R_CW (p_ball - p_C)|, p_C = P + offset, at the samples after `after` s."""
    P = np.stack([columns["delta.P" + j] for j in J], axis=1)
    ball = np.stack([columns["ball.p" + j] for j in J], axis=1)
    e = P_STAR - R_CW * (ball - (P + CAMERA_OFFSET))
    keep = t > after
    return t[keep], np.linalg.norm(e[keep], axis=1)


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


# ---- every FMU, 1 s with defaults ----

def test_every_fmu_runs_1_s_in_libcosim(fmu, tmp_path):
    name = fmu.stem
    d = tmp_path / name
    copy_fmus(fmu.parent, [name], d)
    write_ssd(d / "SystemStructure.ssd", name, [(name, f"resources/{name}.fmu", {}, None)], [],
              F(1, 2000), stop=1.0)
    ssp = zip_ssp(d, tmp_path / f"{name}.ssp")
    res, log = libcosim(ssp, 1.0, [], tmp_path, name)
    assert res["ok"] is True, log[-3000:]
    assert abs(res["time"] - 1.0) < 1e-9
    assert error_lines(log) == [], log[-3000:]


@pytest.mark.parametrize("step", [0.0005, 0.001, 0.01])
def test_every_fmu_runs_1_s_in_fmpy_at_any_step(fmu, step):
    from fmpy import simulate_fmu

    messages = []
    res = simulate_fmu(str(fmu), stop_time=1.0, output_interval=step, debug_logging=False,
                       logger=lambda *args: messages.append(args))
    assert res["time"][0] == 0.0
    assert abs(res["time"][-1] - 1.0) < 1e-9
    assert len(res) >= round(1.0 / step)
    for name in res.dtype.names[1:]:
        assert np.all(np.isfinite(res[name].astype(float))), name
    assert not [m for m in messages if m[2] >= 3], messages  # fmi2Error or fmi2Fatal: none


# ---- the shipped systems in libcosim ----

def test_libcosim_runs_the_shipped_observers_ssp_equal_to_mrsim_jacobi(fmu_dir, mrsim, tmp_path):
    sigs = ["luenberger.e_R", "riemannian.e_R", "riemannian.omega_hat[1]"]
    lc, log = libcosim(fmu_dir / "observers.ssp", 40.0, sigs, tmp_path, "observers")
    assert lc["ok"] is True and abs(lc["time"] - 40.0) < 1e-9, log[-3000:]
    assert error_lines(log) == []
    mr, _ = run_mrsim(mrsim, fmu_dir / "observers.ssp", tmp_path / "obs.csv", "--stop", "40",
                      "--algorithm", "jacobi", "--output-interval", "1/1000", "--signals", ",".join(sigs))
    for s in sigs:
        t = np.array(lc["signals"][s]["t"])
        idx = np.rint(t * 1000).astype(int)
        np.testing.assert_array_equal(idx, np.arange(40000))
        np.testing.assert_allclose(lc["signals"][s]["v"], mr[s][idx], rtol=0, atol=1e-9, err_msg=s)
        print(f"libcosim vs mrsim jacobi, observers {s}: max |diff| "
              f"{np.max(np.abs(np.array(lc['signals'][s]['v']) - mr[s][idx])):.2e}")


@pytest.mark.parametrize("system,stop", [("robotenis", 3.0), ("paddle", 3.0)])
def test_libcosim_runs_the_shipped_multirate_systems_and_tracks(fmu_dir, mrsim, tmp_path, system, stop):
    ssp = fmu_dir / f"{system}.ssp"
    lc, log = libcosim(ssp, stop, TRACK, tmp_path, system)
    assert lc["ok"] is True and abs(lc["time"] - stop) < 1e-9, log[-3000:]
    assert error_lines(log) == [], log[-3000:]
    assert "Effective step size" not in log  # no hints: every FMU at the 0.5 ms base step
    t_lc = np.array(lc["signals"][TRACK[0]]["t"])
    assert all(np.array_equal(np.array(lc["signals"][s]["t"]), t_lc) for s in TRACK)
    _, e_lc = tracking_error(t_lc, {s: np.array(lc["signals"][s]["v"]) for s in TRACK})
    rms_of = {"libcosim": rms(e_lc)}
    for algorithm in ("sample-hold", "jacobi"):
        mr, _ = run_mrsim(mrsim, ssp, tmp_path / f"{system}-{algorithm}.csv", "--stop", repr(stop),
                          "--algorithm", algorithm, "--output-interval", "1/2000",
                          "--signals", ",".join(TRACK))
        rms_of[f"mrsim {algorithm}"] = rms(tracking_error(mr["time"], mr)[1])
    print(f"{system}: camera-frame tracking error after 0.5 s, RMS [mm]: "
          + ", ".join(f"{k} {v * 1e3:.2f}" for k, v in rms_of.items()))
    # mrsim's exact run: the few-mm lag of physics.md §6.6 (3.0 mm).
    assert rms_of["mrsim sample-hold"] < 3.5e-3
    # libcosim exchanges as mrsim's jacobi does: every feedthrough link is one of its steps
    # late. mrsim's jacobi steps the visual FMUs by their period, so each link of the chain
    # camera -> visual_controller -> planner costs a frame; libcosim steps every FMU by
    # 0.5 ms and each tick samples at most 0.5 ms late, so at most the vc -> planner link
    # costs a frame. Bound: libcosim lags no more than mrsim's jacobi (0.5 mm margin) and
    # keeps the ball (RMS below 25 mm). Measured: 17.6 mm, jacobi 27.7 mm, exact run 3.0 mm.
    assert rms_of["libcosim"] <= rms_of["mrsim jacobi"] + 0.5e-3
    assert rms_of["libcosim"] < 25e-3


# ---- the shipped systems in FMPy's simulate_ssp ----

def ssd_parameter_set(ssp, tmp_path):
    """The .ssp's ParameterBindings as FMPy's parameter set (`.parameters`, each `.name` =
    'comp.var' and `.value`): FMPy 0.3.32's simulate_ssp parses
    the bindings but never applies them (fmpy/ssp/simulation.py), so a user passes them."""
    import zipfile

    ssd = tmp_path / f"{Path(ssp).stem}-bindings.ssd"
    with zipfile.ZipFile(ssp) as z:
        ssd.write_bytes(z.read("SystemStructure.ssd"))
    from types import SimpleNamespace as NS_

    system = read_ssd(ssd)
    return NS_(parameters=[NS_(name=f"{c.name}.{n}", value=v)
                           for c in system.components for n, (_, v) in c.parameters.items()])


def test_fmpy_reads_every_shipped_ssd(fmu_dir):
    from fmpy.ssp.ssd import read_ssd as fmpy_read_ssd

    for system in ("robotenis", "observers", "paddle"):
        ssd = fmpy_read_ssd(str(fmu_dir / f"{system}.ssp"))  # validates against the SSP 1.0 schema
        assert ssd.system is not None


FMPY_SSP = """
import sys
from types import SimpleNamespace as NS
from fmpy.ssp.simulation import simulate_ssp
params = NS(parameters=[NS(name=n, value=v) for n, v in eval(sys.argv[3])])
res = simulate_ssp(sys.argv[1], stop_time=float(sys.argv[2]), step_size=0.001, parameter_set=params)
print("rows", len(res))
"""


@pytest.mark.xfail(strict=True,
                   reason="FMPy 0.3.32's simulate_ssp sets every input connector to 0.0 before the "
                          "first step (fmpy/ssp/simulation.py: `connector.value = 0.0`) instead of "
                          "the connected outputs' initial values: the attitude sensor receives "
                          "R = 0, the planner a platform at the origin (docs/compatibility.md)")
@pytest.mark.parametrize("system,stop", [("observers", 1.0), ("robotenis", 1.0)])
def test_fmpy_simulate_ssp_runs_the_shipped_systems(fmu_dir, tmp_path, system, stop):
    # In a subprocess: after an FMU error FMPy leaves the instances behind and the process
    # later crashes in their destructors.
    ssp = fmu_dir / f"{system}.ssp"
    params = ssd_parameter_set(ssp, tmp_path).parameters
    run = subprocess.run([sys.executable, "-c", FMPY_SSP, str(ssp), repr(stop),
                          repr([(p.name, p.value) for p in params])],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, (run.stdout + run.stderr)[-2000:]


# ---- OMSimulator, where it can be had ----

def _omsimulator():
    exe = shutil.which("OMSimulator")
    if exe is None:
        pytest.skip("OMSimulator is not installed: its PyPI package downloads its binaries from "
                    "outside PyPI while installing, which these machines cannot reach")
    return exe


@pytest.mark.parametrize("system", ["robotenis", "observers", "paddle"])
def test_omsimulator_runs_the_shipped_systems(fmu_dir, tmp_path, system):
    exe = _omsimulator()
    out = tmp_path / f"{system}_res.csv"
    run = subprocess.run([exe, f"--resultFile={out}", "--stopTime=1", str(fmu_dir / f"{system}.ssp")],
                         capture_output=True, text=True, timeout=600, cwd=tmp_path)
    log = run.stdout + run.stderr
    assert run.returncode == 0, log[-3000:]
    assert [line for line in log.splitlines() if line.startswith("error")] == [], log[-3000:]
    assert out.is_file()
