"""The peers of `cargo xtask bench`: time a chain of first_order FMUs in FMPy and libcosim.

    python peers.py MODE FILE --n N --stop S --step H --reps R [--csv OUT --signal comp.var]

MODE: fmpy_ssp (fmpy.simulate_ssp on an .ssp: its loop includes extraction and
instantiation, which cannot be separated), fmpy_loop (a hand-written FMU2Slave loop over the
FMU FILE, chain c0 -> c1 -> ... of N instances; only the stepping loop is timed), libcosim
(CosimExecution.from_ssp_file on FILE, an .ssd; only simulate_until is timed).
Prints one JSON object {"run_s": [...], "load_s": [...], "note": "..."} on stdout; any failure is
one line on stderr and exit code 1.
"""
import argparse
import csv
import json
import os
import shutil
import sys
import tempfile
import time


def fmpy_ssp(args):
    from fmpy.ssp.simulation import simulate_ssp

    runs = []
    for _ in range(args.reps):
        t0 = time.perf_counter()
        result = simulate_ssp(args.file, stop_time=args.stop, step_size=args.step)
        runs.append(time.perf_counter() - t0)
        if args.csv:
            with open(args.csv, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time", args.signal])
                for t, v in zip(result["time"], result[args.signal]):
                    w.writerow([repr(float(t)), repr(float(v))])
    return {"run_s": runs, "note": "simulate_ssp: time includes extraction and instantiation"}


def fmpy_loop(args):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(args.file)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    vr_u, vr_y = [vr["u"]], [vr["y"]]
    steps = round(args.stop / args.step)
    watch = int(args.signal.split(".")[0][1:]) if args.csv else -1
    runs, loads = [], []
    for _ in range(args.reps):
        t0 = time.perf_counter()
        unzipdir = extract(args.file)
        slaves = []
        for i in range(args.n):
            s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"c{i}")
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
            slaves.append(s)
        out = open(args.csv, "w", newline="") if args.csv else None
        writer = csv.writer(out) if out else None
        if writer:
            writer.writerow(["time", args.signal])
        t1 = time.perf_counter()
        h = args.step
        for k in range(steps + 1):
            t = k * h
            # Sample and hold: every output at t feeds the next input, then everyone steps.
            ys = [s.getReal(vr_y)[0] for s in slaves]
            if writer:
                writer.writerow([repr(t), repr(ys[watch])])
            if k == steps:
                break
            for i in range(1, args.n):
                slaves[i].setReal(vr_u, [ys[i - 1]])
            for s in slaves:
                s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t2 = time.perf_counter()
        if out:
            out.close()
        for s in slaves:
            s.terminate()
            s.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
        loads.append(t1 - t0)
        runs.append(t2 - t1)
    return {"run_s": runs, "load_s": loads, "note": "FMU2Slave loop, getReal/setReal/doStep per step"}


def libcosim(args):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    runs, loads, note = [], [], "from_ssp_file + simulate_until"
    for _ in range(args.reps):
        t0 = time.perf_counter()
        ex = CosimExecution.from_ssp_file(args.file)
        logdir = None
        if args.csv:
            logdir = tempfile.mkdtemp(prefix="bench-libcosim-")
            comp, var = args.signal.split(".", 1)
            cfg = os.path.join(logdir, "LogConfig.xml")
            with open(cfg, "w") as f:
                f.write('<simulators><simulator name="%s" decimationFactor="1">'
                        '<variable name="%s"/></simulator></simulators>\n' % (comp, var))
            observer = file_observer_from_cfg(CosimObserver, logdir, cfg)
            if observer is None:
                observer = CosimObserver.create_to_dir(logdir)
                note = "file observer of every variable (no LogConfig support)"
            else:
                note = "file observer, LogConfig with one variable"
            ex.add_observer(observer)
        t1 = time.perf_counter()
        ok = ex.simulate_until(int(round(args.stop * 1e9)))
        t2 = time.perf_counter()
        if not ok:
            raise RuntimeError("libcosim simulate_until returned false")
        del ex
        if logdir:
            files = [f for f in os.listdir(logdir) if f.endswith(".csv")]
            if not files:
                raise RuntimeError("libcosim's file observer wrote no CSV")
            shutil.copy(os.path.join(logdir, files[0]), args.csv)
            shutil.rmtree(logdir, ignore_errors=True)
        loads.append(t1 - t0)
        runs.append(t2 - t1)
    return {"run_s": runs, "load_s": loads, "note": note}


def file_observer_from_cfg(cls, logdir, cfg):
    """cosim_file_observer_create_from_cfg, which libcosimpy 0.0.6 has commented out."""
    try:
        from ctypes import POINTER, c_char_p
        from libcosimpy._internal import libcosimc, wrap_function
        from libcosimpy.CosimObserver import CosimObserver

        create = wrap_function(lib=libcosimc(), funcname="cosim_file_observer_create_from_cfg",
                               argtypes=[c_char_p, c_char_p], restype=POINTER(CosimObserver))
        ptr = create(logdir.encode(), cfg.encode())
        if not ptr:
            return None
        return cls(cls._CosimObserver__create_key, ptr)
    except Exception:  # noqa: BLE001 - any failure means: fall back to every variable
        return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mode", choices=["fmpy_ssp", "fmpy_loop", "libcosim"])
    p.add_argument("file")
    p.add_argument("--n", type=int, default=2)
    p.add_argument("--stop", type=float, required=True)
    p.add_argument("--step", type=float, required=True)
    p.add_argument("--reps", type=int, default=1)
    p.add_argument("--csv")
    p.add_argument("--signal")
    args = p.parse_args()
    if args.csv and not args.signal:
        p.error("--csv needs --signal")
    try:
        result = {"fmpy_ssp": fmpy_ssp, "fmpy_loop": fmpy_loop, "libcosim": libcosim}[args.mode](args)
    except Exception as e:  # noqa: BLE001 - one line, non-zero exit
        print(f"peers.py {args.mode}: {type(e).__name__}: {e}", file=sys.stderr)
        sys.exit(1)
    sys.stdout.flush()
    print(json.dumps(result))


if __name__ == "__main__":
    main()
