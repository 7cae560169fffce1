"""What one Model.simulate() call costs over the same run in C++: the study's simulation 1 (10 s,
the app's default bs23-rosw at 1e-7, 10 ms outputs), the median CPU time of 100 calls from Python (CPU time: this machine's wall clock is shared) beside
the median of Google Benchmark's repetitions of BM_StudySim1_Musclesim/70/0/5 (the model built
once, as a Python Model is), measured in one run, alternating.

    PYTHONPATH=build/python python3 python/benchmark_overhead.py [BUILD_DIR]
"""

import json
import os
import statistics
import subprocess
import sys
import time

import musclesim

here = os.path.dirname(os.path.abspath(__file__))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build")
model = musclesim.Model(os.path.join(here, "..", "models", "study_arm.osim"))


def python_median_ms():
    times = []
    for _ in range(100):
        start = time.process_time()
        model.simulate(t_end=10)
        times.append(time.process_time() - start)
    return statistics.median(times) * 1e3


def cpp_median_ms():
    output = subprocess.run(
        [os.path.join(build, "bin", "musclesim_simulation_benchmark"),
         "--benchmark_filter=BM_StudySim1_Musclesim/70/0/5$", "--benchmark_repetitions=10",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(output)["benchmarks"] if b.get("run_type") == "iteration"]
    return statistics.median(b["cpu_time"] for b in runs)  # milliseconds (the benchmark's unit)


python_ms, cpp_ms = [], []
for _ in range(3):
    python_ms.append(python_median_ms())
    cpp_ms.append(cpp_median_ms())
p, c = statistics.median(python_ms), statistics.median(cpp_ms)
print(f"study simulation 1: Python Model.simulate {p:.2f} ms, C++ simulate {c:.2f} ms, "
      f"overhead {100 * (p / c - 1):.1f}%")
