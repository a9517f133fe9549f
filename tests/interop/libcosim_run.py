"""Runs one .ssp in libcosim (libcosimpy) and writes the recorded samples as JSON to a file.

Run in a subprocess by test_libcosim.py, so that a libcosim crash (it segfaults on some inputs)
fails one test instead of the pytest process, and so that its log (written by the C++ library
to stderr) can be inspected.

usage: python libcosim_run.py OUT.json SSP STOP_SECONDS comp.var [comp.var ...]
(libcosim's log goes to stdout and stderr, hence the file.)
Output: {"ok": bool, "time": current_time_s, "signals": {"comp.var": {"t": [...], "v": [...]}}}
Every signal is a Real. libcosim's time-series observer samples a slave at the end of each of its
own steps, so "t" also shows when that slave stepped.
"""
import json
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver


def main():
    dest, ssp, stop, signals = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4:]
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    obs = CosimObserver.create_time_series(buffer_size=200_000)
    ex.add_observer(obs)
    wanted = []
    for sig in signals:
        comp, var = sig.split(".", 1)
        i = index[comp]
        vr = next(v.reference for v in ex.slave_variables(i) if v.name.decode() == var)
        obs.start_time_series(i, vr, CosimVariableType.REAL)
        wanted.append((sig, i, vr))
    ok = ex.simulate_until(int(round(stop * 1e9)))
    status = ex.status()
    out = {"ok": bool(ok), "time": status.current_time * 1e-9, "signals": {}}
    for sig, i, vr in wanted:
        # Returns (time points in ns, step numbers, values). libcosimpy trims its buffers by
        # counting zero step numbers, so a sample taken at step 0 costs the last sample.
        times, steps, values = obs.time_series_real_samples(i, vr, from_step=0, sample_count=200_000)
        out["signals"][sig] = {"t": [x * 1e-9 for x in times], "v": list(values), "step": list(steps)}
    with open(dest, "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
