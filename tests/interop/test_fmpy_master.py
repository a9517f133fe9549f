"""FMPy as the master (issue 9, items 1 and 4).

1. observers.ssp's four components run in a Jacobi loop written on FMPy's FMU2Slave (FMPy's own
   simulate_ssp 0.3.32 raises `UnboundLocalError: start_p` when an input is unconnected, and
   body.tau[*] is), compared with `mrsim run observers.ssp --algorithm jacobi`.
4. Two delta_robot instances in one process stay independent.
"""
import math
from fractions import Fraction

import numpy as np
from fmpy import extract
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import read_model_description

from interop_util import extract_ssp, jacobi_fmpy, read_ssd, run_mrsim

E_R = ["luenberger.e_R", "riemannian.e_R"]


def test_fmpy_jacobi_loop_equals_mrsim_jacobi_on_observers(fmu_dir, mrsim, tmp_path):
    ssp = fmu_dir / "observers.ssp"
    ssd = extract_ssp(ssp, tmp_path / "ssp")
    system = read_ssd(ssd)
    assert sorted(c.name for c in system.components) == ["body", "luenberger", "riemannian", "sensor"]
    fmpy_run = jacobi_fmpy(system, ssd.parent, Fraction(40), Fraction(1, 1000), E_R, tmp_path / "work")
    mr, _ = run_mrsim(mrsim, ssp, tmp_path / "mrsim.csv", "--stop", "40", "--algorithm", "jacobi",
                      "--output-interval", "1/1000", "--signals", ",".join(E_R))
    assert len(mr["time"]) == 40001
    # The time grids are the same doubles: both are k/1000 rounded once.
    np.testing.assert_array_equal(fmpy_run["time"], mr["time"])
    for name in E_R:
        # Same FMU binaries, same parameters, same call sequence and exchange order (read all,
        # set all, step all) and mrsim prints round-trip doubles: the results should be
        # bit-identical. 1e-12 absolute (e_R is O(1) rad) is the stated bound; measured 0.
        np.testing.assert_allclose(fmpy_run[name], mr[name], rtol=0, atol=1e-12, err_msg=name)
    # Fig. 15: the Riemannian observer converges, the Luenberger one does not. Threshold
    # 0.02 rad from the figure; measured e_R(40) = 9.8e-4 (Riemannian), 1.23 (Luenberger).
    assert fmpy_run["riemannian.e_R"][-1] < 0.02
    assert fmpy_run["luenberger.e_R"][-1] > 0.5


# --- 4. two instances of one FMU in one process -------------------------------------------------

H = 0.0005
N = 600  # 0.3 s
THETA = ["theta[1]", "theta[2]", "theta[3]", "P[3]"]


def torque(t):
    # The same joint torques (N.m) for both robots; gravity does most of the moving.
    return [0.3 * math.sin(5 * t), 0.2 * math.cos(3 * t), -0.1 + 0.2 * t]


def _instance(unzipdir, md, name, m_p):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setReal([vr["m_p"]], [m_p])
    fmu.setupExperiment(startTime=0.0, stopTime=N * H)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


def _record(fmu, vr, out):
    out.append(fmu.getReal([vr[n] for n in THETA]))


def _drive(fmus_vrs):
    """Steps every (fmu, vr) in turn, same input each step; returns one (N+1) x 4 array per FMU."""
    rec = [[] for _ in fmus_vrs]
    for k in range(N + 1):
        t = k * H
        for (fmu, vr), out in zip(fmus_vrs, rec):
            _record(fmu, vr, out)
            fmu.setReal([vr["tau[1]"], vr["tau[2]"], vr["tau[3]"]], torque(t))
        if k < N:
            for fmu, _ in fmus_vrs:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
    for fmu, _ in fmus_vrs:
        fmu.terminate()
        fmu.freeInstance()
    return [np.array(r) for r in rec]


def test_two_delta_robot_instances_in_one_process_are_independent(fmu_dir, tmp_path):
    path = fmu_dir / "delta_robot.fmu"
    md = read_model_description(str(path))
    # Both instances use the same extracted shared library, so they share its process image:
    # any global state in the FMU would couple them.
    unzipdir = extract(str(path), unzipdir=str(tmp_path / "delta"))
    a = _instance(unzipdir, md, "robot_light", 1.0)
    b = _instance(unzipdir, md, "robot_heavy", 2.0)
    together = _drive([a, b])
    alone_light = _drive([_instance(unzipdir, md, "light_alone", 1.0)])[0]
    alone_heavy = _drive([_instance(unzipdir, md, "heavy_alone", 2.0)])[0]
    # Same binary, same inputs, same step sequence: an independent instance reproduces its solo run
    # exactly; 1e-12 rad/m is the stated bound (angles are O(1)), measured 0.
    np.testing.assert_allclose(together[0], alone_light, rtol=0, atol=1e-12)
    np.testing.assert_allclose(together[1], alone_heavy, rtol=0, atol=1e-12)
    # The payloads differ by 1 kg, so the trajectories must differ by far more than round-off:
    # > 1e-3 (rad or m) after 0.3 s. Measured: theta differ by 0.086-0.103 rad, P[3] by 2.4e-3 m
    # (with these small torques both robots mostly fall under gravity, hard stops off).
    diff = np.max(np.abs(together[0][-1] - together[1][-1]))
    assert diff > 1e-3, diff
