"""Test-only helpers for the interop tests: read an .ssd, run its FMUs with FMPy's FMU2Slave in a
Jacobi loop, run mrsim, read mrsim's CSV, write variant .ssd/.ssp files.

The Jacobi loop reproduces the call sequence of `mrsim run --algorithm jacobi` (master/src/runner.rs):
parameters, fmi2SetupExperiment(start, stop), fmi2EnterInitializationMode, every output read, then in
dependency order each component's connected inputs set and its outputs read, all connected inputs set,
fmi2ExitInitializationMode; then at every base step k: read all outputs, record, set all connected
inputs, fmi2DoStep(t_k, h) for every component (none at the stop time). Time is t_k = k/den exactly as
mrsim's rational clock rounds it, so the FMUs see the same doubles.
"""
from __future__ import annotations

import csv
import shutil
import subprocess
import zipfile
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


@dataclass
class Component:
    name: str
    source: str
    parameters: dict = field(default_factory=dict)  # name -> (type, value)


@dataclass
class System:
    components: list
    connections: list  # (from_comp, from_var, to_comp, to_var)

    def component(self, name):
        return next(c for c in self.components if c.name == name)


def read_ssd(path) -> System:
    root = ET.parse(path).getroot()
    comps = []
    for el in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        c = Component(el.get("name"), el.get("source"))
        for p in el.iterfind(".//ssv:Parameter", NS):
            (v,) = list(p)
            kind = v.tag.split("}")[1]
            text = v.get("value")
            value = {"Real": float, "Integer": int, "Boolean": lambda s: s in ("true", "1")}[kind](text)
            c.parameters[p.get("name")] = (kind, value)
        comps.append(c)
    conns = [
        (e.get("startElement"), e.get("startConnector"), e.get("endElement"), e.get("endConnector"))
        for e in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)
    ]
    return System(comps, conns)


def extract_ssp(ssp, dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(dest)
    return dest / "SystemStructure.ssd"


def zip_ssp(directory: Path, ssp: Path) -> Path:
    """Zips `directory` (SystemStructure.ssd and resources/) into an .ssp."""
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(directory.rglob("*")):
            if f.is_file():
                z.write(f, f.relative_to(directory).as_posix())
    return ssp


def read_mrsim_csv(path):
    """mrsim's CSV as {column: np.array}; values are printed round-trip exact."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(header)}


def run_libcosim(ssp, stop, signals, out: Path, timeout=300):
    """Runs `ssp` in libcosim in a subprocess (libcosim_run.py: a libcosim crash fails one
    test, and its log is captured); returns (the recorded samples, the log)."""
    import json
    import sys

    runner = Path(__file__).with_name("libcosim_run.py")
    run = subprocess.run([sys.executable, str(runner), str(out), str(ssp), repr(stop), *signals],
                         capture_output=True, text=True, timeout=timeout)
    log = run.stdout + run.stderr
    assert run.returncode == 0, f"libcosim_run exited {run.returncode}:\n{log[-3000:]}"
    return json.loads(Path(out).read_text()), log


def run_mrsim(mrsim, file, out, *args):
    run = subprocess.run([str(mrsim), "run", str(file), "--out", str(out), *map(str, args)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    return read_mrsim_csv(out), run.stderr


class _Slave:
    """One FMU2Slave with its value references by name."""

    def __init__(self, fmu_path: Path, instance_name: str, unzipdir: Path):
        from fmpy import extract
        from fmpy.fmi2 import FMU2Slave
        from fmpy.model_description import read_model_description

        self.md = read_model_description(str(fmu_path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        unzipdir.mkdir(parents=True, exist_ok=True)
        d = extract(str(fmu_path), unzipdir=str(unzipdir))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=d,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate()
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        self.real_out = [v for v in self.outputs if v.type == "Real"]
        self.real_out_vrs = [v.valueReference for v in self.real_out]
        self.other_out = [v for v in self.outputs if v.type != "Real"]
        # Output name -> names of the inputs it depends on (ModelStructure).
        self.deps = {o.variable.name: [d.name for d in (o.dependencies or [])] for o in self.md.outputs}

    def set(self, name, value):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            raise ValueError(f"{name}: type {v.type} not handled")

    def get(self, name):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type == "Real":
            return self.fmu.getReal(vr)[0]
        if v.type in ("Integer", "Enumeration"):
            return float(self.fmu.getInteger(vr)[0])
        if v.type == "Boolean":
            return float(self.fmu.getBoolean(vr)[0])
        raise ValueError(f"{name}: type {v.type} not handled")


def mrsim_clock(tk: Fraction) -> float:
    """mrsim's clock: the exact rational time rounded once (master/src/schedule.rs, time())."""
    return tk.numerator / tk.denominator


def libcosim_clock(tk: Fraction) -> float:
    """libcosim's clock: a time point is integer nanoseconds, converted as ns / 1e9."""
    ns = tk * 1_000_000_000
    assert ns.denominator == 1
    return ns.numerator / 1e9


def jacobi_fmpy(system: System, base_dir: Path, stop: Fraction, step: Fraction, record, workdir: Path,
                overrides=None, clock=mrsim_clock, h_from_clock=False):
    """Runs `system` (FMU sources relative to base_dir) with FMPy, Jacobi at `step`, all components
    stepping every base step (as mrsim does when all rates equal the base step or are continuous).
    `record` is a list of "comp.var"; returns {"time": ..., "comp.var": ...}.
    clock(t_k as a Fraction) gives the communication point; the step size is float(step) (mrsim),
    or with h_from_clock clock(t_k+1) - clock(t_k) (libcosim: its to_double_duration(d, t) is
    the difference of the two double time points)."""
    overrides = overrides or {}
    slaves = {c.name: _Slave(base_dir / c.source, c.name, workdir / c.name) for c in system.components}
    store = {}
    inputs_of = {c.name: [] for c in system.components}  # to_comp -> [(to_var, (from_comp, from_var))]
    for fc, fv, tc, tv in system.connections:
        inputs_of[tc].append((tv, (fc, fv)))
    t0, t_stop = 0.0, float(stop)

    def read_all(name):
        s = slaves[name]
        if s.real_out_vrs:
            for v, x in zip(s.real_out, s.fmu.getReal(s.real_out_vrs)):
                store[(name, v.name)] = x
        for v in s.other_out:
            store[(name, v.name)] = s.get(v.name)

    def set_inputs(name):
        for tv, src in inputs_of[name]:
            slaves[name].set(tv, store[src])

    for c in system.components:
        s = slaves[c.name]
        params = dict(c.parameters)
        params.update(overrides.get(c.name, {}))
        for pname, (kind, value) in params.items():
            s.set(pname, value)
        s.fmu.setupExperiment(startTime=t0, stopTime=t_stop)
        s.fmu.enterInitializationMode()
    for c in system.components:
        read_all(c.name)
    # Dependency order for the initial propagation: sources before their destinations.
    order, seen = [], set()

    def visit(n):
        if n in seen:
            return
        seen.add(n)
        for _, (fc, _) in inputs_of[n]:
            visit(fc)
        order.append(n)

    for c in system.components:
        visit(c.name)
    for n in order:
        set_inputs(n)
        read_all(n)
    for c in system.components:
        set_inputs(c.name)
    for c in system.components:
        slaves[c.name].fmu.exitInitializationMode()

    n_steps = stop / step
    assert n_steps.denominator == 1
    n_steps = int(n_steps)
    out = {"time": np.empty(n_steps + 1)}
    for r in record:
        out[r] = np.empty(n_steps + 1)
    h = float(step)
    for k in range(n_steps + 1):
        t = clock(k * step)
        for c in system.components:
            read_all(c.name)
        out["time"][k] = t
        for r in record:
            comp, var = r.split(".", 1)
            out[r][k] = store[(comp, var)]
        for c in system.components:
            set_inputs(c.name)
        if k < n_steps:
            for c in system.components:
                hk = clock((k + 1) * step) - t if h_from_clock else h
                slaves[c.name].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=hk)
    for s in slaves.values():
        s.fmu.terminate()
        s.fmu.freeInstance()
    return out


def copy_fmus(fmu_dir: Path, names, dest: Path):
    (dest / "resources").mkdir(parents=True, exist_ok=True)
    for n in names:
        shutil.copy(fmu_dir / f"{n}.fmu", dest / "resources" / f"{n}.fmu")


def write_ssd(path: Path, name, components, connections, base_step, stop=1.0):
    """Writes an SSP 1.0 .ssd that both mrsim and libcosim read.

    components: [(name, source, {param: value}, period or None)], period a Fraction; a periodic
    component gets mrsim's dc:Rate and libcosim's osp:StepSizeHint (libcosim matches the literal
    prefixes ssd/ssc/osp, fmi-notes.md §4). connections: [(from, var, to, var)].
    base_step: libcosim's osp:FixedStepAlgorithm baseStepSize (without one libcosimpy segfaults).
    """
    def param(n, v):
        if isinstance(v, bool):
            return f'<ssv:Parameter name="{n}"><ssv:Boolean value="{str(v).lower()}"/></ssv:Parameter>'
        if isinstance(v, int):
            return f'<ssv:Parameter name="{n}"><ssv:Integer value="{v}"/></ssv:Parameter>'
        return f'<ssv:Parameter name="{n}"><ssv:Real value="{v!r}"/></ssv:Parameter>'

    def kind(v):
        return "Boolean" if isinstance(v, bool) else "Integer" if isinstance(v, int) else "Real"

    used = {}
    for fc, fv, tc, tv in connections:
        used.setdefault(fc, {})[fv] = "output"
        used.setdefault(tc, {})[tv] = "input"
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssd:SystemStructureDescription version="1.0" name="{name}"',
        f'    xmlns:ssd="{NS["ssd"]}"', f'    xmlns:ssc="{NS["ssc"]}"', f'    xmlns:ssv="{NS["ssv"]}"',
        f'    xmlns:osp="{NS["osp"]}"', '    xmlns:dc="urn:delta-cosim:ssp:rate">',
        f'  <ssd:System name="{name}">', '    <ssd:Elements>',
    ]
    for cname, source, params, period in components:
        lines.append(f'      <ssd:Component name="{cname}" source="{source}" type="application/x-fmu-sharedlibrary">')
        conns = used.get(cname, {})
        if conns or params:
            lines.append('        <ssd:Connectors>')
            for var, k in conns.items():
                lines.append(f'          <ssd:Connector name="{var}" kind="{k}"><ssc:Real/></ssd:Connector>')
            for var, v in params.items():
                lines.append(f'          <ssd:Connector name="{var}" kind="parameter"><ssc:{kind(v)}/></ssd:Connector>')
            lines.append('        </ssd:Connectors>')
        if params:
            lines += ['        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>',
                      f'          <ssv:ParameterSet version="1.0" name="{cname}"><ssv:Parameters>']
            lines += ['            ' + param(n, v) for n, v in params.items()]
            lines += ['          </ssv:Parameters></ssv:ParameterSet>',
                      '        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>']
        if period is not None:
            lines += [
                '        <ssd:Annotations>',
                f'          <ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="{period.numerator}/{period.denominator}"/></ssc:Annotation>',
                f'          <ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="{float(period)!r}"/></ssc:Annotation>',
                '        </ssd:Annotations>']
        lines.append('      </ssd:Component>')
    lines += ['    </ssd:Elements>', '    <ssd:Connections>']
    lines += [f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
              for a, b, c, d in connections]
    lines += ['    </ssd:Connections>', '  </ssd:System>',
              f'  <ssd:DefaultExperiment startTime="0" stopTime="{stop!r}">',
              '    <ssd:Annotations>', '      <ssc:Annotation type="com.opensimulationplatform">',
              f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{float(base_step)!r}"/></osp:Algorithm>',
              '      </ssc:Annotation>', '    </ssd:Annotations>', '  </ssd:DefaultExperiment>',
              '</ssd:SystemStructureDescription>', '']
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines))
    return path
