"""FMI 3.0 Scheduled Execution (issue 22) in FMPy 0.3.32, which has the bindings
(`FMU3ScheduledExecution`) but no SE path in simulate_fmu: FMPy validates the SE FMUs' model
descriptions, reads robot_controller as Scheduled Execution only with two prioritised clocks,
and, as an SE master written here (activate each partition at its ticks, in priority order),
gives mrsim's `mrsim run robot_controller.fmu` results exactly; an activation off the clock's
grid is an error with the FMU's message; and a periodic FMU (joint_controller) driven as SE
gives its Co-Simulation torques bit for bit."""
import csv
import math
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy import extract
from fmpy.fmi3 import FMU3ScheduledExecution
from fmpy.model_description import read_model_description
from fmpy.validation import validate_fmu


@pytest.fixture(scope="module")
def controller(fmu_dir):
    return fmu_dir / "fmi3" / "robot_controller.fmu"


def test_fmpy_validates_the_scheduled_execution_fmus(fmu_dir, controller):
    # robot_controller offers SE only; a periodic FMU offers SE beside CS.
    for fmu in (controller, fmu_dir / "fmi3" / "encoders.fmu", fmu_dir / "fmi3" / "camera.fmu"):
        problems = validate_fmu(str(fmu))
        assert problems == [], f"{fmu.name}: " + "\n".join(problems)


def test_reads_as_scheduled_execution_with_prioritised_clocks(controller):
    md = read_model_description(str(controller))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is None and md.modelExchange is None
    assert md.scheduledExecution.modelIdentifier == "robot_controller"
    assert sorted(v.name for v in md.modelVariables if v.type == "Clock") == ["joint_clock", "visual_clock"]
    # FMPy 0.3.32 leaves intervalCounter, resolution and priority None: read them from the XML.
    with zipfile.ZipFile(controller) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    clocks = {c.get("name"): c for c in root.iter("Clock")}
    timing = {n: (c.get("intervalCounter"), c.get("resolution"), c.get("priority")) for n, c in clocks.items()}
    assert timing == {"visual_clock": ("1", "120", "0"), "joint_clock": ("1", "2000", "1")}
    tau = next(v for v in root.iter("Float64") if v.get("name") == "joint_controller.tau")
    assert tau.get("clocks") == clocks["joint_clock"].get("valueReference")


def run_fmpy(controller, stop_ticks, tmp_path):
    """FMPy as SE master: ticks of 1/6000 s; visual_clock every 50, joint_clock every 3, the
    visual partition first at a common instant (its priority 0); outputs read after each
    joint tick (every 1/2000 s), as mrsim records them."""
    md = read_model_description(str(controller))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=extract(str(controller), str(tmp_path / "x")),
                                 modelIdentifier="robot_controller", instanceName="controller")
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    rows = []
    for m in range(stop_ticks + 1):
        t = m / 6000
        if m % 50 == 0:
            fmu.activateModelPartition(vr["visual_clock"], m // 50 / 120)
        if m % 3 == 0:
            fmu.activateModelPartition(vr["joint_clock"], m // 3 / 2000)
            tau = fmu.getFloat64([vr["joint_controller.tau"]], 3)
            p_f = fmu.getFloat64([vr["visual_controller.p_f"]], 3)
            frame = fmu.getInt32([vr["camera.frame"]])
            rows.append((t, *tau, *p_f, float(frame[0])))
    fmu.terminate()
    fmu.freeInstance()
    return rows


def test_fmpy_as_scheduled_execution_master_equals_mrsim(controller, mrsim, tmp_path):
    rows = run_fmpy(controller, 600, tmp_path)  # 0.1 s
    out = tmp_path / "r.csv"
    run = subprocess.run([str(mrsim), "run", str(controller), "--stop", "0.1", "--output-interval", "1/2000",
                          "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(out) as f:
        table = list(csv.DictReader(f))
    names = [f"robot_controller.joint_controller.tau[{i}]" for i in (1, 2, 3)] + \
            [f"robot_controller.visual_controller.p_f[{i}]" for i in (1, 2, 3)] + ["robot_controller.camera.frame"]
    assert len(table) == len(rows) == 201
    worst = 0.0
    for mine, theirs in zip(rows, table):
        assert float(theirs["time"]) == pytest.approx(mine[0], abs=1e-15)
        for x, name in zip(mine[1:], names):
            worst = max(worst, abs(x - float(theirs[name])))
    print(f"FMPy SE master vs mrsim, 201 rows x {len(names)} columns: largest difference {worst:g}")
    assert worst <= 1e-12
    assert float(table[-1]["robot_controller.camera.frame"]) == 10.0  # frame 12 - 2 at t = 0.1 s


def test_an_activation_off_the_grid_is_refused(controller, tmp_path):
    md = read_model_description(str(controller))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    said = []
    fmu = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=extract(str(controller), str(tmp_path / "x")),
                                 modelIdentifier="robot_controller", instanceName="controller")
    fmu.instantiate(logMessage=lambda env, status, category, message: said.append(message.decode()))
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    fmu.activateModelPartition(vr["joint_clock"], 0.0)
    with pytest.raises(Exception):
        fmu.activateModelPartition(vr["joint_clock"], 0.0003)
    assert any("is not a tick of clock joint_clock" in s for s in said), said
    fmu.terminate()
    fmu.freeInstance()


def test_a_periodic_fmu_as_scheduled_execution_equals_its_co_simulation(fmu_dir, tmp_path):
    """joint_controller offers SE beside CS (its clock is one partition): FMPy activating it
    at k/2000 s gives the torques FMPy's Co-Simulation run (eventModeUsed = false, a step of
    one period from each tick) gives, bit for bit, for the same inputs."""
    from fmpy.fmi3 import FMU3Slave
    fmu_path = fmu_dir / "fmi3" / "joint_controller.fmu"
    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu_path), str(tmp_path / "jc"))
    home = 0.27373707754004495

    def drive(fmu, tick):
        fmu.enterInitializationMode(startTime=0.0)
        fmu.setFloat64([vr["a_m"]], [1.0, -0.5, 0.2])
        fmu.exitInitializationMode()
        out = []
        for k in range(200):
            t = k / 2000
            theta = [home + 1e-3 * math.sin(k / 7 + i) for i in range(3)]
            fmu.setFloat64([vr["theta_m"]], theta)
            tick(fmu, t)
            out.append(fmu.getFloat64([vr["tau"]], 3))
            if isinstance(fmu, FMU3Slave):
                fmu.doStep(t, 1 / 2000)
        fmu.terminate()
        fmu.freeInstance()
        return out

    se = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="joint_controller",
                                instanceName="se")
    se.instantiate()
    by_se = drive(se, lambda f, t: f.activateModelPartition(vr["clock"], t))
    cs = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="joint_controller", instanceName="cs")
    cs.instantiate(eventModeUsed=False)
    by_cs = drive(cs, lambda f, t: None)
    assert by_se == by_cs
    assert len({tuple(x) for x in by_se}) > 100, "the torques change"
