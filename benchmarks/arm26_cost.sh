#!/usr/bin/env bash
# How a run's cost grows from one muscle to OpenSim's arm26: arm26's 10 s run (two joints, six
# Thelen muscles on multi-point paths, two limits) against the study arm's (one joint, one Millard
# muscle), with the same integrator and accuracy, timed alternately in one process
# (BM_Arm26OverStudyArm, SimulationBenchmark.cpp). Writes benchmarks/arm26_cost.md.
#
#   bash benchmarks/arm26_cost.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${repo_dir}/build}"
source "${repo_dir}/benchmarks/machine_stamp.sh"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
"${build_dir}/bin/musclesim_simulation_benchmark" --benchmark_filter='Arm26OverStudyArm' \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=csv \
    > "${work}/out.csv" 2> "${work}/log.txt"
{
    echo "# arm26 against the study arm: cost of a 10 s run"
    echo
    echo "$(machine_stamp "${repo_dir}")"
    echo
    echo "\`bash benchmarks/arm26_cost.sh\`: both models' 10 s runs at accuracy 1e-5, alternately in"
    echo "one process, 5 repetitions (median). cost_ratio = arm26's time / the study arm's."
    echo
    echo "| integrator | arm26 + study arm [ms] | cost ratio | arm26 evaluations | study arm evaluations |"
    echo "|---|---|---|---|---|"
    python3 - "${work}/out.csv" <<'PY'
import csv, sys
names = {"0": "rk-merson", "5": "bs23-rosw", "6": "auto"}
lines = open(sys.argv[1]).read().splitlines()
start = next(i for i, l in enumerate(lines) if l.startswith("name,"))
for row in csv.DictReader(lines[start:]):
    if not row["name"].endswith("_median"):
        continue
    arg = row["name"].split("/")[1].split("_")[0]
    print(f"| {names.get(arg, arg)} | {float(row['real_time']):.1f} | {float(row['cost_ratio']):.2f} | "
          f"{float(row['arm26_evaluations']):.0f} | {float(row['study_evaluations']):.0f} |")
PY
} > "${repo_dir}/benchmarks/arm26_cost.md"
cat "${repo_dir}/benchmarks/arm26_cost.md"
