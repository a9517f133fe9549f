"""The Python package (python/, `import mrsim`) against the CLI: same rows bit for bit, step-wise
runs with inputs set between steps, structured info, errors as exceptions, the GIL released.

`cargo xtask test` builds the wheel and installs it into .venv before pytest runs.
"""
import re
import threading
import time
from fractions import Fraction

import numpy as np
import pytest

from interop_util import extract_ssp, read_mrsim_csv, run_mrsim

try:
    import mrsim as mr  # the package; `mrsim` is the fixture with the CLI binary's path
except ImportError as e:  # never a silent skip: xtask installs the wheel before pytest
    pytest.fail(f"cannot import the mrsim package ({e}): `cargo xtask test` builds and installs "
                "its wheel into .venv", pytrace=False)


def bits(a):
    """The float64s' bit patterns: equality of these is equality bit for bit (-0.0, NaN too)."""
    return np.ascontiguousarray(a, dtype="<f8").view("<u8")


def test_observers_through_python_equal_the_cli_csv_bit_for_bit(fmu_dir, mrsim, tmp_path):
    ssp = fmu_dir / "observers.ssp"
    cli, _ = run_mrsim(mrsim, ssp, tmp_path / "observers.csv")
    res = mr.simulate(ssp)
    assert ["time", *res.names] == list(cli), "same columns in the same order"
    assert len(res) == len(cli["time"]) == 40001
    for name, column in cli.items():
        assert np.array_equal(bits(res[name]), bits(column)), name
    assert res.units["body.omega[1]"] == "rad/s"
    df = res.to_pandas()
    assert df.shape == (40001, len(res.names)) and df.index.name == "time"
    assert df.attrs["units"]["body.omega[1]"] == "rad/s"


def test_exact_times_as_strings_and_fractions(fmu_dir, mrsim, tmp_path):
    ssp = fmu_dir / "robotenis.ssp"
    cli, _ = run_mrsim(mrsim, ssp, tmp_path / "r.csv", "--stop", "1/2", "--output-interval", "1/120",
                       "--signals", "camera.*")
    for stop, interval in [("1/2", Fraction(1, 120)), (Fraction(1, 2), "1/120"), (0.5, "1/120")]:
        res = mr.simulate(ssp, stop=stop, output_interval=interval, signals="camera.*")
        assert np.array_equal(bits(res.time), bits(cli["time"]))
        assert len(res) == 61 and res.time[1] == 1 / 120
        for name in res:
            assert np.array_equal(bits(res[name]), bits(cli[name])), name


def no_ball_variant(fmu_dir, tmp_path):
    """robotenis without its ball component: the camera's p_ball inputs are then unconnected, so a
    Python script (or a --param) sets the ball's position."""
    ssd = extract_ssp(fmu_dir / "robotenis.ssp", tmp_path / "no_ball")
    text = ssd.read_text()
    start = text.index('<ssd:Component name="ball"')
    end = text.index("</ssd:Component>", start) + len("</ssd:Component>")
    text = text[:start] + text[end:]
    text, n = re.subn(r'\s*<ssd:Connection startElement="ball"[^>]*/>', "", text)
    assert n == 3
    ssd.write_text(text)
    return ssd


def test_robotenis_in_10ms_chunks_with_the_ball_set_between_steps_equals_the_cli_param(fmu_dir, mrsim,
                                                                                        tmp_path):
    """The ball's position set from Python before every 10 ms chunk equals the same position given
    once as --param (an unconnected input's start value): every column, bit for bit."""
    ssd = no_ball_variant(fmu_dir, tmp_path)
    ball = (0.02, -0.01, -1.15)
    cli, _ = run_mrsim(mrsim, ssd, tmp_path / "cli.csv", "--stop", "1",
                       *[a for i, x in enumerate(ball) for a in ("--param", f"camera.p_ball[{i + 1}]={x!r}")])
    with mr.Simulation(ssd, stop=1) as sim:
        assert sim.tick == Fraction(1, 6000) and sim.stop == 1
        for k in range(101):
            for i, x in enumerate(ball):
                sim.set(f"camera.p_ball[{i + 1}]", x)
            ended = sim.step_until(Fraction(k, 100))
            assert sim.time == pytest.approx(k / 100, abs=1e-12)
            assert ended == (k == 100)
        assert sim.get("camera.p_ball[1]") == ball[0]
        res = sim.result()
    assert list(cli) == ["time", *res.names]
    for name, column in cli.items():
        assert np.array_equal(bits(res[name]), bits(column)), name


def test_a_ball_moved_between_steps_is_followed(fmu_dir, tmp_path):
    """The expected effect of an input set mid-run: the ball, under the platform, moves 2 cm in y
    at 0.5 s and the visual servo brings the platform after it (physics.md §6: it keeps the ball
    at p* in the camera frame); a ball left where it was leaves the platform where it was."""
    ssd = no_ball_variant(fmu_dir, tmp_path)

    def run(dy):
        with mr.Simulation(ssd, stop=2, signals=["delta.P[2]", "visual_controller.e_hat[*]"]) as sim:
            for k in range(201):
                for i, x in enumerate((0.15, dy if k >= 50 else 0.0, -1.15)):
                    sim.set(f"camera.p_ball[{i + 1}]", x)
                sim.step_until(Fraction(k, 100))
            return sim.result()

    moved, still = run(0.02), run(0.0)

    def at(res, name, t):
        return res[name][int(np.searchsorted(res.time, t))]

    def e_hat(t):
        return np.linalg.norm([at(moved, f"visual_controller.e_hat[{i}]", t) for i in (1, 2, 3)])

    assert abs(at(moved, "delta.P[2]", 0.5)) < 1e-9
    assert e_hat(0.55) > 0.01, "the camera sees the ball 2 cm off"
    for t in (1.5, 2.0):
        assert at(moved, "delta.P[2]", t) == pytest.approx(0.02, abs=1e-4), t
        assert abs(at(still, "delta.P[2]", t)) < 1e-9, t
    assert e_hat(2.0) < 1e-6


def test_info_and_validate_return_structured_data(fmu_dir):
    info = mr.info(fmu_dir / "robotenis.ssp")
    assert (info.name, info.tick, info.hyperperiod, info.stop) == ("robotenis", Fraction(1, 6000), Fraction(1, 40), 3)
    assert info.component("camera").period == Fraction(1, 120)
    assert info.component("encoders").period == Fraction(1, 2000)
    assert info.component("delta").period is None
    assert ("delta.P[1]", "camera.P[1]") in info.connections and len(info.connections) == 52
    assert info.component("delta").outputs[0] == mr.Port("theta[1]", "Real", "rad")
    v = mr.validate(fmu_dir / "robotenis.ssp")
    assert (v.components, v.connections, v.tick) == (7, 52, Fraction(1, 6000))
    # Unconnected inputs only, one line per component: the platform's external force, and the
    # ball's paddle inputs (no paddle here).
    assert len(v.warnings) == 2 and all("are not connected; they keep their start values" in w for w in v.warnings), v.warnings
    assert any("`delta`: inputs `F_ext[*]` (3 values)" in w for w in v.warnings), v.warnings
    assert any("`ball`: inputs `P[*]`, `dP[*]`, `R[*]`, `omega[*]` (18 values)" in w for w in v.warnings), v.warnings
    faster = mr.info(fmu_dir / "robotenis.ssp", params={"camera.period": Fraction(1, 125)})
    assert (faster.component("camera").period, faster.hyperperiod) == (Fraction(1, 125), Fraction(1, 5))


def cli_error(mrsim_bin, *args):
    import subprocess

    run = subprocess.run([str(mrsim_bin), *map(str, args)], capture_output=True, text=True, timeout=120)
    line = [l for l in run.stderr.splitlines() if l.startswith("mrsim: error: ")][-1]
    return run.returncode, line[len("mrsim: error: "):]


def test_errors_are_exceptions_with_the_cli_message_and_exit_class(fmu_dir, mrsim, tmp_path):
    missing = tmp_path / "missing.ssd"
    with pytest.raises(mr.BadInputError) as bad:
        mr.simulate(missing)
    assert (bad.value.exit_code, str(bad.value)) == cli_error(mrsim, "run", missing, "--out", tmp_path / "x.csv")
    assert isinstance(bad.value, mr.MrsimError)
    with pytest.raises(mr.BadInputError, match=r"camera.nothing"):
        mr.simulate(fmu_dir / "robotenis.ssp", params={"camera.nothing": 1})
    with mr.Simulation(fmu_dir / "robotenis.ssp", stop=0.1) as sim:
        with pytest.raises(mr.BadInputError, match="is connected to `ball.p"):
            sim.set("camera.p_ball[1]", 0.0)
        with pytest.raises(mr.BadInputError, match="a Real input must be finite"):
            sim.set("delta.F_ext[1]", float("nan"))
        with pytest.raises(mr.BadInputError, match="no input or output"):
            sim.get("delta.nothing")
        assert not sim.ended
    # A run that fails: a planner period that the FMU refuses at initialisation.
    args = ["--param", "planner.v_max=-1"]
    code, message = cli_error(mrsim, "run", fmu_dir / "robotenis.ssp", "--stop", "0.1", *args,
                              "--out", tmp_path / "failed.csv")
    with pytest.raises(mr.MrsimError) as failed:
        mr.simulate(fmu_dir / "robotenis.ssp", stop=0.1, params={"planner.v_max": -1})
    assert (failed.value.exit_code, str(failed.value)) == (code, message.split(" (results so far")[0])
    assert code == 1 and isinstance(failed.value, mr.SimulationError)


def test_the_gil_is_released_during_a_run(fmu_dir):
    """While one thread runs robotenis, another Python thread keeps running."""
    done = threading.Event()
    spans = []

    def worker():
        t0 = time.perf_counter()
        # 20 s: long enough (over 1 s on a quiet machine) that the count below means something.
        mr.simulate(fmu_dir / "robotenis.ssp", stop=20, signals=[])
        spans.append(time.perf_counter() - t0)
        done.set()

    thread = threading.Thread(target=worker)
    thread.start()
    count = 0
    while not done.is_set():
        count += 1
    thread.join()
    # Held, the GIL would let this loop run only between the worker's bytecodes (a few
    # iterations per 5 ms switch interval); released, it runs all the time (millions).
    print(f"GIL released: {count} iterations of the other thread during a {spans[0]:.2f} s run")
    assert spans[0] > 0.2 and count > 10_000 * spans[0], (count, spans)


def test_simulations_in_parallel_threads_equal_one_alone(fmu_dir):
    """Each simulation has its own FMU instances and thread: three at once give the rows of one."""
    ssp = fmu_dir / "observers.ssp"
    alone = mr.simulate(ssp, stop=5)
    results = [None] * 3

    def worker(i):
        results[i] = mr.simulate(ssp, stop=5)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for res in results:
        assert res is not None and res.names == alone.names
        for name in alone:
            assert np.array_equal(bits(res[name]), bits(alone[name])), name
