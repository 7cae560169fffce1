"""What one Model.simulate() call costs from Python: the study's simulation 1 (10 s, the app's
default bs23-rosw at 1e-7, 10 ms outputs), best of several repetitions, beside the same run in C++
(build/bin/musclesim_simulation_benchmark --benchmark_filter='BM_StudySim1_Musclesim/70/0/5$').

    PYTHONPATH=build/python python3 python/benchmark_overhead.py
"""

import os
import sys
import time

import musclesim

models = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")
model = musclesim.Model(os.path.join(models, "study_arm.osim"))
best = float("inf")
for _ in range(int(sys.argv[1]) if len(sys.argv) > 1 else 50):
    start = time.perf_counter()
    result = model.simulate(t_end=10)
    best = min(best, time.perf_counter() - start)
print(f"Model.simulate(t_end=10), study simulation 1: best {best * 1000:.2f} ms "
      f"({len(result)} rows)")
