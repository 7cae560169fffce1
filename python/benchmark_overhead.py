"""What one Model.simulate() call costs over the same run in C++: the study's simulation 1 (10 s,
the app's defaults, 10 ms outputs; python/benchmark_overhead.txt was made when they were
bs23-rosw at tolerance 1e-7) from models/study_arm.osim.

The C++ run is BM_StudySim1_FromOsim (benchmarks/SimulationBenchmark.cpp): the file read once,
then per run what Model.simulate does without Python, the model built from a copy of its
description and simulated. Two measures, in one run:

- instructions (valgrind's callgrind, when valgrind is installed): per call, the difference
  between a process making 3 calls and one making 1, in Python and in C++. Repeatable to the
  instruction, so it is the figure quoted; it does not see cache or branch effects.
- CPU time: medians of Python's calls and of Google Benchmark's repetitions, alternating for a
  few rounds (CPU time: this machine's wall clock is shared; timings on a shared VM swing).

    PYTHONPATH=build/python python3 python/benchmark_overhead.py [BUILD_DIR]
"""

import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import musclesim

here = os.path.dirname(os.path.abspath(__file__))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build")
model_path = os.path.join(here, "..", "models", "study_arm.osim")
benchmark = os.path.join(build, "bin", "musclesim_simulation_benchmark")


def python_median_ms(model, calls=30):
    times = []
    for _ in range(calls):
        start = time.process_time()
        model.simulate(t_end=10)
        times.append(time.process_time() - start)
    return statistics.median(times) * 1e3


def cpp_median_ms():
    output = subprocess.run(
        [benchmark, "--benchmark_filter=BM_StudySim1_FromOsim$", "--benchmark_repetitions=10",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(output)["benchmarks"] if b.get("run_type") == "iteration"]
    return statistics.median(b["cpu_time"] for b in runs)  # milliseconds (the benchmark's unit)


def instructions(command):
    """Instructions a process executes, counted by callgrind."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "callgrind.out")
        log = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]
                             + command, check=True, capture_output=True, text=True).stderr
    return int(re.search(r"Collected : (\d+)", log).group(1))


def instructions_per_call():
    python = [sys.executable, "-c",
              "import sys, musclesim\n"
              f"m = musclesim.Model({model_path!r})\n"
              "for _ in range(int(sys.argv[1])): m.simulate(t_end=10)"]
    cpp = [benchmark, "--benchmark_filter=BM_StudySim1_FromOsim/iterations:1"]
    per_python = (instructions(python + ["3"]) - instructions(python + ["1"])) / 2
    per_cpp = (instructions(cpp + ["--benchmark_repetitions=3"])
               - instructions(cpp + ["--benchmark_repetitions=1"])) / 2
    return per_python, per_cpp


if shutil.which("valgrind"):
    p, c = instructions_per_call()
    print(f"instructions per call: Python Model.simulate {p / 1e6:.2f} M, "
          f"C++ {c / 1e6:.2f} M, overhead {100 * (p / c - 1):+.2f}%")
else:
    print("instructions: not counted (valgrind is not installed)")

model = musclesim.Model(model_path)
python_ms, cpp_ms = [], []
for _ in range(5):
    python_ms.append(python_median_ms(model))
    cpp_ms.append(cpp_median_ms())
p, c = statistics.median(python_ms), statistics.median(cpp_ms)
print(f"CPU time per call (median of 5 rounds' medians): Python Model.simulate {p:.2f} ms, "
      f"C++ {c:.2f} ms, overhead {100 * (p / c - 1):+.1f}%")
