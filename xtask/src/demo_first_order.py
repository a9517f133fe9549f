"""Runs first_order.fmu in FMPy and compares y with the closed form (cargo xtask demo)."""
import math
import sys

import fmpy
import numpy as np

fmu = sys.argv[1]
T_c, y0, u, stop = 0.5, 1.0, 2.0, 2.0
inputs = np.array([(0.0, u), (stop, u)], dtype=[("time", np.float64), ("u", np.float64)])
result = fmpy.simulate_fmu(fmu, stop_time=stop, output_interval=0.01, start_values={"T_c": T_c, "y0": y0},
                           input=inputs, output=["y"])
t, y = result["time"], result["y"]
exact = u + (y0 - u) * np.exp(-t / T_c)
error = float(np.max(np.abs(y - exact)))
print(f"first_order.fmu in FMPy {fmpy.__version__}: y' = (u - y)/T_c, T_c = {T_c}, y0 = {y0}, u = {u}")
print(f"  {len(t)} samples to t = {t[-1]:g} s; final y = {y[-1]:.12f}, "
      f"closed form {u + (y0 - u) * math.exp(-t[-1] / T_c):.12f}; max |error| = {error:.2e}")
sys.exit(0 if error < 1e-9 else 1)
