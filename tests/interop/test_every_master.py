"""Our FMUs and the shipped systems in other masters (issue 14): any communication step, the
shipped .ssp files unchanged, and how each master's results compare with mrsim's exact run.

Masters: libcosim 0.11.2 (libcosimpy 0.0.6) in a subprocess (libcosim_run.py), FMPy 0.3.32
(simulate_fmu on every FMU, simulate_ssp on the systems, in a subprocess), OMSimulator where
it is installed.

Bounds (derived in docs/compatibility.md, section "How results compare"):
- one rate (observers, everything at 1 ms): a master that exchanges as libcosim does (every FMU
  steps, then the connections transfer) is mrsim's `--algorithm jacobi` exactly; equality to
  1e-9 (round-off from libcosim's integer-nanosecond step sizes only);
- robotenis/paddle: the periodic FMUs tick on their own exact clocks whatever the master's step
  (each tick samples at the first communication point at or after it, at most one base step
  late). A master that exchanges as libcosim does delays every feedthrough link by one step,
  so the camera -> controller -> planner chain, resolved within one instant by mrsim, loses
  up to a frame per link: 17.6 mm RMS tracking error against mrsim's exact 3.0 mm. The matching
  algorithm is `mrsim --algorithm jacobi --communication-step 1/2000`; against it: the same
  trajectory to 1e-9 m until the loop's amplification of round-off takes over (libcosim), and
  the RMS tracking error after 0.5 s within 1 mm (issue 14).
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


MRSIM_RUNS = {
    "mrsim sample-hold": ["--algorithm", "sample-hold"],
    "mrsim jacobi": ["--algorithm", "jacobi"],
    "mrsim jacobi 0.5 ms": ["--algorithm", "jacobi", "--communication-step", "1/2000"],
}
# A single-rate Jacobi master at the systems' 0.5 ms base step (libcosim, simulate_ssp).
MATCHING = "mrsim jacobi 0.5 ms"


def libcosim(ssp, stop, signals, tmp_path, tag):
    return run_libcosim(ssp, stop, signals, tmp_path / f"{tag}-libcosim.json")


def error_lines(log):
    return [line for line in log.splitlines() if "error" in line.lower()]


def tracking_error(t, columns, after=0.5):
    """|e| = |p* - R_CW (p_ball - p_C)|, p_C = P + offset, at the samples after `after` s."""
    t, e = tracking_vectors(t, columns, after)
    return t, np.linalg.norm(e, axis=1)


def tracking_vectors(t, columns, after=0.5):
    """e = p* - R_CW (p_ball - p_C) (physics.md §6.3) at the samples after `after` s."""
    P = np.stack([columns["delta.P" + j] for j in J], axis=1)
    ball = np.stack([columns["ball.p" + j] for j in J], axis=1)
    e = P_STAR - R_CW * (ball - (P + CAMERA_OFFSET))
    keep = t > after
    return t[keep], e[keep]


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def matched(a, b, step=0.0005):
    """The error vectors of runs a and b at their common samples, matched on the grid of
    `step` (libcosim's times are integer nanoseconds, mrsim's exact)."""
    (ta, ea), (tb, eb) = a, b
    ka, kb = np.rint(ta / step).astype(np.int64), np.rint(tb / step).astype(np.int64)
    common, ia, ib = np.intersect1d(ka, kb, return_indices=True)
    assert len(common) >= 0.99 * min(len(ka), len(kb)), (len(common), len(ka), len(kb))
    return common * step, ea[ia], eb[ib]


def compare_tracking(other_name, other, mrsim_runs):
    """The camera-frame tracking error of `other` and of each mrsim run: its RMS, and the RMS
    of the difference of the error vectors; printed, returned as dicts in metres."""
    rms_of = {other_name: rms(np.linalg.norm(other[1], axis=1))}
    diff_of = {}
    for name, vectors in mrsim_runs.items():
        rms_of[name] = rms(np.linalg.norm(vectors[1], axis=1))
        _, ea, eb = matched(other, vectors)
        diff_of[name] = rms(np.linalg.norm(ea - eb, axis=1))
    print(f"camera-frame tracking error after 0.5 s, RMS [mm]: "
          + ", ".join(f"{k} {v * 1e3:.3f}" for k, v in rms_of.items()))
    print(f"RMS of |e_{other_name} - e_mrsim| after 0.5 s [mm]: "
          + ", ".join(f"{k} {v * 1e3:.2e}" for k, v in diff_of.items()))
    return rms_of, diff_of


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
    lc_cols = {s: np.array(lc["signals"][s]["v"]) for s in TRACK}
    lc_e = tracking_vectors(t_lc, lc_cols)
    runs, runs_early = {}, {}
    for name, args in MRSIM_RUNS.items():
        mr, _ = run_mrsim(mrsim, ssp, tmp_path / f"{system}-{name.replace(' ', '_')}.csv", "--stop", repr(stop),
                          *args, "--output-interval", "1/2000", "--signals", ",".join(TRACK))
        runs[name] = tracking_vectors(mr["time"], mr)
        runs_early[name] = tracking_vectors(mr["time"], mr, after=0.0)
    print(system)
    rms_of, diff_of = compare_tracking("libcosim", lc_e, runs)
    # mrsim's exact run: the few-mm lag of physics.md §6.6 (3.0 mm).
    assert rms_of["mrsim sample-hold"] < 3.5e-3
    # The matching algorithm: libcosim's exchange is Jacobi with every FMU at its 0.5 ms base
    # step, which is `mrsim --algorithm jacobi --communication-step 1/2000`; the periodic FMUs
    # tick on the same exact clocks in both. The trajectories then differ only by libcosim's
    # integer-nanosecond step sizes (an ulp per step), and the loop under this exchange
    # amplifies that about 40-fold per 0.1 s: bound 1e-9 m up to 0.4 s (measured 1.5e-11 m),
    # after which pointwise equality means nothing (0.65 mm RMS by 0.5-3 s) while the
    # statistic is stable. Bound on the statistic: the RMS tracking error after 0.5 s within
    # 1 mm of mrsim's (issue 14; measured 0.02 mm).
    t0, ea, eb = matched(tracking_vectors(t_lc, lc_cols, after=0.0), runs_early[MATCHING])
    early = np.linalg.norm(ea - eb, axis=1)[t0 <= 0.4]
    print(f"libcosim minus {MATCHING}, max |e diff| up to 0.4 s: {early.max():.2e} m")
    assert early.max() < 1e-9
    assert abs(rms_of["libcosim"] - rms_of[MATCHING]) < 1e-3
    # The exchange, not the FMUs, is what costs: each feedthrough link of camera ->
    # visual_controller -> planner is one step late, and at an off-grid tick that is a frame
    # (docs/compatibility.md). Measured: libcosim 17.55 mm, exact run 3.02 mm.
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
import numpy as np
from fmpy.ssp.simulation import simulate_ssp


class Name(str):
    # FMPy gives a component every parameter whose name starts with the component's name, so
    # `paddle` would take `paddle_sensor.seed`: match the name and its dot only.
    def startswith(self, prefix, *args):
        return str.startswith(self, prefix + ".", *args)


params = NS(parameters=[NS(name=Name(n), value=v) for n, v in eval(sys.argv[4])])
res = simulate_ssp(sys.argv[1], stop_time=float(sys.argv[2]), step_size=float(sys.argv[3]),
                   parameter_set=params)
np.save(sys.argv[5], res)
print("rows", len(res))
"""


def fmpy_simulate_ssp(ssp, stop, step, tmp_path):
    """Runs FMPy's simulate_ssp on `ssp` with the .ssd's bindings as parameter set; returns
    (its result, the FMUs' log lines). In a subprocess: after an FMU error FMPy leaves the
    instances behind and the process later crashes in their destructors."""
    params = ssd_parameter_set(ssp, tmp_path).parameters
    out = tmp_path / f"{Path(ssp).stem}-fmpy.npy"
    run = subprocess.run([sys.executable, "-c", FMPY_SSP, str(ssp), repr(stop), repr(step),
                          repr([(p.name, p.value) for p in params]), str(out)],
                         capture_output=True, text=True, timeout=600)
    log = run.stdout + run.stderr
    assert run.returncode == 0, log[-3000:]
    # FMPy's default logger prints each FMU message as "[STATUS] message".
    assert not [line for line in log.splitlines()
                if line.startswith(("[ERROR]", "[FATAL]", "[DISCARD]"))], log[-3000:]
    return np.load(out), log


def held_start_warnings(log):
    return [line for line in log.splitlines()
            if line.startswith("[WARNING]") and "not yet propagated" in line]


def test_fmpy_simulate_ssp_runs_the_shipped_observers_ssp_as_mrsim_jacobi(fmu_dir, mrsim, tmp_path):
    """simulate_ssp at 1 ms (observers' one rate) against `mrsim --algorithm jacobi`.

    What simulate_ssp does (fmpy/ssp/simulation.py, 0.3.32): every connector starts at 0.0;
    each FMU is initialised with nothing set; then per step, in the .ssd's component order,
    each FMU gets its inputs from the connector values, steps from t by h and its outputs are
    read into the connectors; only after all have stepped are the connections applied. So every
    FMU sees the outputs of the previous step: a Jacobi exchange, which mrsim's jacobi
    reproduces (every component steps every base step here, all rates being 1 ms). Row k is
    stamped t_k (a float sum of h, within 1e-15 of k h) and holds the values after the step,
    mrsim's row t_(k+1).

    Bound. What differs is the start: mrsim propagates the initial outputs, simulate_ssp sets
    R = 0, so the sensor and both observers hold their t = 0 tick (fmu-kit's zero_is_unset
    rule, one warning each) and the observers' tick at 1 ms reads the sensor's held initial
    output R_m = 1 (its start value) where mrsim's jacobi gives R(0). Everything upstream of
    that is exact: the body (open loop: the observers' torque is 0 in mode 0) and the sensor
    from row 1 on equal mrsim's jacobi to 1e-9 (measured 0; sample-and-hold differs by 4.5e-4
    on R_m, so this also tells the exchange apart). The observers' estimates differ by the
    effect of their two start samples, under the observers' error dynamics: 0.43 rad on e_R
    at 1 and 2 ms (e_R is read against the held R_m = 1), then at most 1.2e-3 rad on e_R and
    8.5e-4 rad/s on omega_hat from 3 ms to 1 s (measured); asserted 2e-3.
    """
    ssp = fmu_dir / "observers.ssp"
    res, log = fmpy_simulate_ssp(ssp, 1.0, 0.001, tmp_path)
    warned = held_start_warnings(log)
    assert len(warned) == 3 and all("at the start time t = 0," in w for w in warned), log[-3000:]
    n = len(res)
    assert n == 1000
    np.testing.assert_allclose(res["time"], np.arange(n) / 1000, rtol=0, atol=1e-12)
    exact = [f"body.R[{i},{j}]" for i in (1, 2, 3) for j in (1, 2, 3)] + [
        f"body.omega[{i}]" for i in (1, 2, 3)] + [
        f"{c}.tau[{i}]" for c in ("luenberger", "riemannian") for i in (1, 2, 3)]
    sensor = [f"sensor.R_m[{i},{j}]" for i in (1, 2, 3) for j in (1, 2, 3)] + [
        f"sensor.omega_m[{i}]" for i in (1, 2, 3)]
    observers = [f"{c}.{v}" for c in ("luenberger", "riemannian")
                 for v in ("e_R", "omega_hat[1]", "omega_hat[2]", "omega_hat[3]")]
    mr, _ = run_mrsim(mrsim, ssp, tmp_path / "obs.csv", "--stop", "1", "--algorithm", "jacobi",
                      "--output-interval", "1/1000",
                      "--signals", ",".join(exact + sensor + observers))
    assert len(mr["time"]) == n + 1
    after = {s: mr[s][1:] for s in exact + sensor + observers}
    for s in exact:
        np.testing.assert_allclose(res[s], after[s], rtol=0, atol=1e-9, err_msg=s)
    for s in sensor:
        np.testing.assert_allclose(res[s][1:], after[s][1:], rtol=0, atol=1e-9, err_msg=s)
    # Row 0: the sensor's held tick, its initial outputs (R_m = 1, omega_m = 0).
    np.testing.assert_array_equal([res[s][0] for s in sensor], [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0])
    for s in observers:
        d = np.abs(res[s] - after[s])
        print(f"simulate_ssp vs mrsim jacobi, observers {s}: |diff| at 1 and 2 ms {d[0]:.2e} "
              f"{d[1]:.2e}, max from 3 ms {d[2:].max():.2e}, at 1 s {d[-1]:.2e}")
        assert d[2:].max() < 2e-3, s


@pytest.mark.parametrize("system", ["robotenis", "paddle"])
def test_fmpy_simulate_ssp_runs_the_shipped_multirate_systems_and_tracks(fmu_dir, mrsim, tmp_path, system):
    """simulate_ssp at 0.5 ms (the systems' base step), 1 s, against mrsim's exact run and its
    jacobi.

    simulate_ssp exchanges as libcosim does (Jacobi, every FMU stepped by the one step size;
    each periodic FMU ticks on its own clock), so the bound is libcosim's (test above): each
    feedthrough link of camera -> visual_controller -> planner is one step late, and the
    camera-frame tracking error after 0.5 s is no worse than mrsim's jacobi (0.5 mm margin) and
    below 25 mm. Its start differs: the planner and the joint controller hold their t = 0 tick
    (p_f, P_meas and duration are 0; one warning each) and start on the next tick from the
    propagated values, so the transient is gone by 0.5 s. Measured on 0.5-1 s: simulate_ssp
    17.7 mm RMS (17.7 mm at 1 ms steps), mrsim jacobi 18.7 mm, mrsim exact 3.0 mm
    (libcosim over 0.5-3 s: 17.6 mm).
    paddle's attitude loop (body, sensor, controller at 1 ms) starts from held ticks too (R and
    R_m are 0); after 0.5 s its tracking error e_track_R is within 2.5e-4 rad of mrsim's exact
    run and of its jacobi (measured 1.2e-4 against both).
    """
    ssp = fmu_dir / f"{system}.ssp"
    step = 0.0005
    attitude = ["paddle_controller.e_track_R"] if system == "paddle" else []
    res, log = fmpy_simulate_ssp(ssp, 1.0, step, tmp_path)
    warned = held_start_warnings(log)
    assert any("input p_f is 0" in w for w in warned) and any("input duration is 0" in w for w in warned), log[-3000:]
    # Row k holds the values after the step from t_k; the float sum of the steps can fall
    # short of 1 s by an ulp, and simulate_ssp then takes one step more.
    t = res["time"] + step
    keep = t <= 1.0 + 1e-9
    res, t = res[keep], t[keep]
    assert len(res) == 2000 and abs(t[-1] - 1.0) < 1e-9
    ssp_e = tracking_vectors(t, {s: res[s] for s in TRACK})
    runs = {}
    for name, args in MRSIM_RUNS.items():
        mr, _ = run_mrsim(mrsim, ssp, tmp_path / f"{system}-{name.replace(' ', '_')}.csv", "--stop", "1",
                          *args, "--output-interval", "1/2000", "--signals", ",".join(TRACK + attitude))
        runs[name] = tracking_vectors(mr["time"], mr)
        for s in attitude:
            d = np.abs(res[s] - mr[s][1:])[t > 0.5]
            print(f"paddle {s} after 0.5 s: simulate_ssp vs {name} max |diff| {d.max():.2e}")
            assert d.max() < (1e-6 if name == MATCHING else 2.5e-4), (s, name)
    print(system)
    rms_of, diff_of = compare_tracking("simulate_ssp", ssp_e, runs)
    assert rms_of["mrsim sample-hold"] < 3.5e-3
    # The matching algorithm (as libcosim's, above). What remains is simulate_ssp's start,
    # whose held first ticks (inputs 0) the loop, amplifying differences as above, has not
    # forgotten: the trajectories differ pointwise (0.9 mm RMS), the statistic does not.
    # Bound: the RMS tracking error after 0.5 s within 1 mm of mrsim's (issue 14; measured
    # 0.17 mm); paddle's attitude loop, which is stable, within 1e-6 rad of it (above).
    assert abs(rms_of["simulate_ssp"] - rms_of[MATCHING]) < 1e-3
    assert rms_of["simulate_ssp"] < 25e-3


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
