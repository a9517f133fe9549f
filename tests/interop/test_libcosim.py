"""libcosim (0.11.2 through libcosimpy 0.0.6) as the master (issue 9, item 2).

libcosim runs in a subprocess (libcosim_run.py): it segfaults on some inputs, and its log, which
holds the quantisation warnings and the FMUs' messages, goes to the process's stdout/stderr.

Measured facts (fmi-notes.md §4 has the parser/algorithm references):
- a component's step is factor * base with factor = floor(hint / base): a 1/120 s hint with base
  0.0005 s becomes 16 * 0.5 ms = 0.008 s, i.e. 125 Hz instead of 120 Hz. The shipped .ssp files
  carry no hints (test_every_master.py runs them): libcosim steps every FMU at its base step and
  the periodic FMUs tick on their own exact clocks;
- a connection transfers only every lcm(f_src, f_dst) base steps;
- with the three at period = 8 ms (ssv ParameterBinding period = 0.008, which libcosim applies
  and mrsim schedules, osp:StepSizeHint 0.008) libcosim runs robotenis and transfers at the same
  instants as mrsim's jacobi (lcm(1, 16) = 16 base steps); the visual loop amplifies libcosim's
  ulp-level t/h differences from 1e-15 to ~1e-3 rad over 1 s (numbers in the test);
- with commensurate rates (the joint loop at 0.5 ms) libcosim equals mrsim --algorithm jacobi up to
  libcosim's step sizes: it passes h = t_(k+1) - t_k computed in doubles from integer-ns time
  points, which alternates 1 ulp around 0.0005 (0.0004999999999999996 at t = 4 ms).
"""
from fractions import Fraction as F
from pathlib import Path

import numpy as np

from interop_util import (copy_fmus, jacobi_fmpy, libcosim_clock, read_ssd, run_libcosim, run_mrsim, write_ssd,
                          zip_ssp)

J = ["[1]", "[2]", "[3]"]


def libcosim(ssp, stop, signals, tmp_path):
    return run_libcosim(ssp, stop, signals, tmp_path / f"{Path(ssp).stem}-libcosim.json")


def _first_order_pair(fmu_dir, tmp_path, name, hint_a, hint_b, base):
    """a -> b, two first_order FMUs (continuous: they accept any step) with libcosim step hints."""
    d = tmp_path / name
    copy_fmus(fmu_dir, ["first_order"], d)
    comps = [("a", "resources/first_order.fmu", {"y0": 1.0, "T_c": 0.01}, hint_a),
             ("b", "resources/first_order.fmu", {"T_c": 0.02}, hint_b)]
    write_ssd(d / "SystemStructure.ssd", name, comps, [("a", "y", "b", "u")], base, stop=0.04)
    return zip_ssp(d, tmp_path / f"{name}.ssp")


def test_libcosim_effective_period_of_a_1_120_hint_is_8_ms(fmu_dir, tmp_path):
    # A continuous FMU accepts any step, so here libcosim runs and its time-series observer
    # (which samples a slave at the end of each of its steps) shows when b stepped.
    ssp = _first_order_pair(fmu_dir, tmp_path, "hint120", F(1, 2000), F(1, 120), F(1, 2000))
    res, log = libcosim(ssp, 0.04, ["a.y", "b.y"], tmp_path)
    assert res["ok"] is True
    assert "Effective step size for b will be 0.008 s instead of configured value 0.00833333 s" in log
    tb = np.array(res["signals"]["b.y"]["t"])
    ta = np.array(res["signals"]["a.y"]["t"])
    # Sample times are integer ns, read back as doubles: 1e-12 s is far below one ns.
    np.testing.assert_allclose(np.diff(tb), 0.008, rtol=0, atol=1e-12)  # b: 125 Hz, not 120 Hz
    np.testing.assert_allclose(np.diff(ta), 0.0005, rtol=0, atol=1e-12)
    assert np.isclose(tb[1], 0.008, rtol=0, atol=1e-12)


def test_libcosim_transfers_only_every_lcm_of_the_decimation_factors(fmu_dir, mrsim, tmp_path):
    # a every 2 ms (factor 4), b every 3 ms (factor 6) on a 0.5 ms base: lcm = 12 base steps, so
    # libcosim moves a.y to b.u only every 6 ms; mrsim's jacobi gives b, at each of its steps,
    # a's latest output (held since a's last step).
    ssp = _first_order_pair(fmu_dir, tmp_path, "lcm", F(1, 500), F(3, 1000), F(1, 2000))
    res, _ = libcosim(ssp, 0.03, ["b.u"], tmp_path)
    assert res["ok"] is True
    t = np.array(res["signals"]["b.u"]["t"])
    u = np.array(res["signals"]["b.u"]["v"])
    # b stepped every 3 ms (times are ns-exact; 1e-12 s tolerance is below 1 ns).
    np.testing.assert_allclose(np.diff(t), 0.003, rtol=0, atol=1e-12)
    # Its input changed only at the 6 ms lcm: the value used in the steps [6k, 6k+3) and
    # [6k+3, 6k+6) ms is the same (exact equality: the same double is held).
    k3 = np.rint(t / 0.003).astype(int)
    held = {}
    for k, v in zip(k3, u):
        held.setdefault((k - 1) // 2, set()).add(v)
    assert all(len(vs) == 1 for vs in held.values()), held
    mr, _ = run_mrsim(mrsim, ssp, tmp_path / "lcm.csv", "--stop", "3/100", "--algorithm", "jacobi",
                      "--output-interval", "1/1000", "--signals", "a.y,b.u")
    # mrsim: b.u at 3 ms is a.y(2 ms) (a's last step), not a.y(0) as in libcosim.
    i3, i2, i0 = (np.flatnonzero(np.isclose(mr["time"], x))[0] for x in (0.003, 0.002, 0.0))
    assert mr["b.u"][i3] == mr["a.y"][i2]
    assert mr["b.u"][i3] != mr["a.y"][i0]


def _joint_loop(fmu_dir, tmp_path):
    d = tmp_path / "joint_loop"
    copy_fmus(fmu_dir, ["delta_robot", "encoders", "joint_controller"], d)
    conns = ([("delta", "theta" + j, "encoders", "theta" + j) for j in J]
             + [("delta", "dtheta" + j, "encoders", "dtheta" + j) for j in J]
             + [("encoders", "theta_m" + j, "joint_controller", "theta_m" + j) for j in J]
             + [("encoders", "dtheta_m" + j, "joint_controller", "dtheta_m" + j) for j in J]
             + [("joint_controller", "tau" + j, "delta", "tau" + j) for j in J])
    # The platform starts 0.15 m off the controller's default set point (0, 0, -0.75), so the
    # loop moves (torques saturate at 40 N.m first) and settles.
    comps = [("delta", "resources/delta_robot.fmu", {"P0[1]": 0.15, "P0[2]": 0.0, "P0[3]": -0.75}, None),
             ("encoders", "resources/encoders.fmu", {}, F(1, 2000)),
             ("joint_controller", "resources/joint_controller.fmu", {}, F(1, 2000))]
    ssd = write_ssd(d / "SystemStructure.ssd", "joint_loop", comps, conns, F(1, 2000))
    return ssd, zip_ssp(d, tmp_path / "joint_loop.ssp")


def test_libcosim_equals_mrsim_jacobi_on_the_commensurate_joint_loop(fmu_dir, mrsim, tmp_path):
    ssd, ssp = _joint_loop(fmu_dir, tmp_path)
    sigs = ["delta.theta" + j for j in J] + ["joint_controller.tau" + j for j in J]
    lc, _ = libcosim(ssp, 1.0, sigs, tmp_path)
    assert lc["ok"] is True and abs(lc["time"] - 1.0) < 1e-12
    mr, _ = run_mrsim(mrsim, ssp, tmp_path / "jl.csv", "--stop", "1", "--algorithm", "jacobi",
                      "--output-interval", "1/2000", "--signals", ",".join(sigs))
    # The same loop on FMPy with libcosim's communication points and step sizes.
    fm = jacobi_fmpy(read_ssd(ssd), ssd.parent, F(1), F(1, 2000), sigs, tmp_path / "work",
                     clock=libcosim_clock, h_from_clock=True)
    for s in sigs:
        t = np.array(lc["signals"][s]["t"])
        v = np.array(lc["signals"][s]["v"])
        # libcosim samples at t = 0 (after initialisation) and after each 0.5 ms step;
        # libcosimpy's buffer trimming drops the last one, so 2000 of the 2001 points.
        assert len(t) == 2000
        idx = np.rint(t * 2000).astype(int)
        np.testing.assert_array_equal(idx, np.arange(2000))
        # Brief's bound: 1e-9 (rad, N.m). Measured: 1.7e-16 rad on theta, 9.2e-14 N.m on tau,
        # caused only by libcosim's step sizes (next assertion).
        np.testing.assert_allclose(v, mr[s][idx], rtol=0, atol=1e-9, err_msg=s)
        # With libcosim's doubles for t and h, FMPy reproduces libcosim bit for bit (stated
        # tolerance 0: same binaries, same call order, same doubles).
        np.testing.assert_array_equal(v, fm[s][idx], err_msg=s)
    # The loop really moved: theta[1] spans > 0.1 rad and tau[1] hit the 40 N.m limit.
    assert np.ptp(mr["delta.theta[1]"]) > 0.1
    assert np.max(np.abs(mr["joint_controller.tau[1]"])) == 40.0


def test_libcosim_runs_observers_ssp_as_packaged_and_agrees_with_mrsim(fmu_dir, mrsim, tmp_path):
    # observers.ssp is commensurate as packaged: all periodic components at 1 ms = the base step,
    # the continuous body at the base step.
    sigs = ["luenberger.e_R", "riemannian.e_R"]
    lc, log = libcosim(fmu_dir / "observers.ssp", 40.0, sigs, tmp_path)
    assert lc["ok"] is True and abs(lc["time"] - 40.0) < 1e-9
    assert "Effective step size" not in log
    mr, _ = run_mrsim(mrsim, fmu_dir / "observers.ssp", tmp_path / "obs.csv", "--stop", "40",
                      "--algorithm", "jacobi", "--output-interval", "1/1000", "--signals", ",".join(sigs))
    for s in sigs:
        t = np.array(lc["signals"][s]["t"])
        v = np.array(lc["signals"][s]["v"])
        idx = np.rint(t * 1000).astype(int)
        np.testing.assert_array_equal(idx, np.arange(40000))  # 0 .. 39.999 s (last one trimmed)
        # 1e-9 rad: measured 3.1e-12 (Luenberger, whose error grows, so round-off grows with it)
        # and 1.2e-14 (Riemannian); the only difference is libcosim's ulp-wobbling step sizes.
        np.testing.assert_allclose(v, mr[s][idx], rtol=0, atol=1e-9, err_msg=s)
    # Fig. 15 under libcosim too (threshold from the figure).
    assert lc["signals"]["riemannian.e_R"]["v"][-1] < 0.02


VISUAL = ("camera", "visual_controller", "planner")


def _robotenis_at(fmu_dir, tmp_path, period: F):
    """robotenis.ssp with camera, visual_controller and planner at `period` instead of 1/120 s:
    a `period` ParameterBinding (read by both masters; mrsim schedules the parameter the FMU's
    Rate annotation names) and, for libcosim, an osp:StepSizeHint so that it steps them at
    that period (the shipped file has none: libcosim steps every FMU at its base step)."""
    import xml.etree.ElementTree as ET

    from interop_util import NS, extract_ssp

    d = tmp_path / "robotenis_8ms"
    ssd = extract_ssp(fmu_dir / "robotenis.ssp", d)
    for prefix, uri in NS.items():
        ET.register_namespace(prefix, uri)  # libcosim matches the literal prefixes
    ET.register_namespace("oms", "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd")
    tree = ET.parse(ssd)
    q = lambda tag: "{%s}%s" % (NS[tag.split(":")[0]], tag.split(":")[1])  # noqa: E731
    for comp in tree.getroot().iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        name = comp.get("name")
        if name not in VISUAL:
            continue
        connectors = comp.find("ssd:Connectors", NS)
        c = ET.SubElement(connectors, q("ssd:Connector"), name="period", kind="parameter")
        ET.SubElement(c, q("ssc:Real"))
        params = comp.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/"
                           "ssv:ParameterSet/ssv:Parameters", NS)
        if params is None:  # camera and planner have none
            pb = ET.SubElement(comp, q("ssd:ParameterBindings"))
            vals = ET.SubElement(ET.SubElement(pb, q("ssd:ParameterBinding")), q("ssd:ParameterValues"))
            pset = ET.SubElement(vals, q("ssv:ParameterSet"), version="1.0", name=name)
            params = ET.SubElement(pset, q("ssv:Parameters"))
        p = ET.SubElement(params, q("ssv:Parameter"), name="period")
        ET.SubElement(p, q("ssv:Real"), value=repr(float(period)))
        ann = ET.SubElement(ET.SubElement(comp, q("ssd:Annotations")), q("ssc:Annotation"),
                            type="com.opensimulationplatform")
        ET.SubElement(ann, q("osp:StepSizeHint"), value=repr(float(period)))
    tree.write(ssd, xml_declaration=True, encoding="UTF-8")
    return zip_ssp(d, tmp_path / "robotenis_8ms.ssp")


ROBOTENIS_SIGNALS = ["delta.theta" + j for j in J] + ["joint_controller.tau" + j for j in J]


def test_libcosim_runs_the_commensurate_8_ms_robotenis_and_agrees_with_mrsim_jacobi(fmu_dir, mrsim, tmp_path):
    ssp = _robotenis_at(fmu_dir, tmp_path, F(1, 125))
    sigs = ROBOTENIS_SIGNALS + ["camera.t_capture", "planner.t0"]
    lc, log = libcosim(ssp, 1.0, sigs, tmp_path)
    assert lc["ok"] is True and abs(lc["time"] - 1.0) < 1e-12, log[-3000:]
    assert "Effective step size" not in log  # 8 ms = 16 x 0.5 ms exactly
    mr, _ = run_mrsim(mrsim, ssp, tmp_path / "rt8.csv", "--stop", "1", "--algorithm", "jacobi",
                      "--output-interval", "1/2000", "--signals", ",".join(sigs))
    # The period parameter reached the FMUs in both masters: they step every 8 ms (libcosim's
    # observer samples a slave after each of its steps) and frames are captured 8 ms apart.
    for comp_sig in ("camera.t_capture", "planner.t0"):
        t = np.array(lc["signals"][comp_sig]["t"])
        np.testing.assert_allclose(np.diff(t), 0.008, rtol=0, atol=1e-12)
    tc = np.unique(mr["camera.t_capture"])
    np.testing.assert_allclose(np.diff(tc), 0.008, rtol=0, atol=1e-15)
    # Both masters transfer at the same instants here: every connection joins a 0.5 ms side and
    # an 8 ms side, lcm(1, 16) = 16 base steps = every step of the 8 ms side, which is when mrsim's
    # jacobi transfers too. The frames (capture times) are identical, bit for bit.
    lt = np.array(lc["signals"]["camera.t_capture"]["v"])
    li = np.rint(np.array(lc["signals"]["camera.t_capture"]["t"]) * 2000).astype(int)
    np.testing.assert_array_equal(lt, mr["camera.t_capture"][li])
    diffs = {}
    for s in ROBOTENIS_SIGNALS:
        t = np.array(lc["signals"][s]["t"])
        v = np.array(lc["signals"][s]["v"])
        assert len(t) == 2000  # 0 .. 0.9995 s (libcosimpy drops the last sample)
        idx = np.rint(t * 2000).astype(int)
        np.testing.assert_array_equal(idx, np.arange(2000))
        d = np.abs(v - mr[s][idx])
        diffs[s] = (float(d[t <= 0.2].max()), float(d[t <= 0.3].max()), float(d.max()))
        # The only difference is libcosim's ulp-wobbling t and h (as on the joint loop), and the
        # visual loop amplifies it about tenfold every 35 ms: measured on tau[1] 4.4e-15 N.m by
        # 0.1 s, 2.2e-10 by 0.3 s, 2.7e-9 by 0.4 s, 3.5e-5 by 0.6 s, 9.3 N.m by 1 s; on theta[1]
        # 3.7e-14 rad by 0.3 s, 1.3e-3 by 1 s (2026-12-14). Since the FMUs tick on their own
        # clocks (a tick within 1e-6 T of libcosim's t takes libcosim's t), tau[1] differs by
        # 4e-8 N.m at 0.25 s: the 1e-9 bound holds up to 0.2 s.
        np.testing.assert_allclose(v[t <= 0.2], mr[s][idx][t <= 0.2], rtol=0, atol=1e-9, err_msg=s)
    print("libcosim vs mrsim jacobi, robotenis at 8 ms, max |diff| (t <= 0.2, 0.3, 1 s):", diffs)
    # Over the whole second: the same trajectory to 1e-2 rad (measured 2.8e-3 on theta[3]).
    for j in J:
        s = "delta.theta" + j
        t = np.array(lc["signals"][s]["t"])
        np.testing.assert_allclose(lc["signals"][s]["v"], mr[s][np.rint(t * 2000).astype(int)],
                                   rtol=0, atol=1e-2)
    # The loop really moved (the robot follows the ball on its 0.15 m circle).
    assert np.ptp(mr["delta.theta[1]"]) > 0.5
    # Contrast: the packaged 1/120 s robotenis under mrsim's default sample-and-hold.
    sh, _ = run_mrsim(mrsim, fmu_dir / "robotenis.ssp", tmp_path / "rt120.csv", "--stop", "1",
                      "--output-interval", "1/2000", "--signals", ",".join(ROBOTENIS_SIGNALS))
    contrast = {s: float(np.max(np.abs(sh[s] - mr[s]))) for s in ROBOTENIS_SIGNALS}
    print("mrsim sample-and-hold 1/120 s vs mrsim jacobi 8 ms, max |diff|:", contrast)
    assert all(contrast["delta.theta" + j] > 1e-3 for j in J)  # a different system, not round-off
