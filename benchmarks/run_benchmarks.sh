#!/usr/bin/env bash
# Runs musclesim's benchmarks and writes their figures as a Markdown table.
#
#   bash benchmarks/run_benchmarks.sh [BUILD_DIR] [OUTPUT.md]     (defaults: build, benchmarks/RESULTS.md)
#
# Benchmarks are not tests: run them on a quiet machine; compare ratios measured in one run.
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${repo_dir}/build}"
output="${2:-${repo_dir}/benchmarks/RESULTS.md}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

# Google Benchmark's CSV needs the same counters in every row: per-call and whole-run benchmarks
# are run separately.
run() { # name program filter
    echo "running $2 --benchmark_filter=$3" >&2
    "${build_dir}/bin/$2" --benchmark_format=csv --benchmark_filter="$3" > "${work}/$1.csv" \
        2> "${work}/$1.log"
}
run physics musclesim_physics_benchmark '.'
run evaluation musclesim_simulation_benchmark 'DerivativeEvaluation'
run whole musclesim_simulation_benchmark 'StudySim1'

{
    echo "# musclesim benchmarks"
    echo
    echo "Measured $(date -u +%Y-%m-%d) on $(nproc) cores ($(uname -m)), by \`bash benchmarks/run_benchmarks.sh\`."
    echo "Simbody: Debian's libsimbody-dev $(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || echo '?')."
    echo
    echo "## Per call"
    echo
    echo "| benchmark | time per call |"
    echo "|---|---|"
    for table in physics evaluation; do
        # CSV: name,iterations,real_time,cpu_time,time_unit,...
        awk -F, 'NR > 1 && $5 == "ns" { gsub(/"/, "", $1); printf "| %s | %.1f ns |\n", $1, $4 }' \
            "${work}/${table}.csv"
    done
    echo
    echo "## Whole 10 s study simulation 1"
    echo
    echo "Arguments: -log10(accuracy) and, for musclesim, whether outputs are interpolated (1) or every"
    echo "10 ms sample ends an integrator step (0). Errors are the largest differences from OpenSim's"
    echo "accuracy-1e-9 run at its 10 ms rows. OpenSim 4.5.2 at accuracy 1e-5: 0.27 s integration"
    echo "(1276 steps, 1570 attempted), errors 1.1e-7 rad, 7.7e-3 N, 5.3e-6."
    echo
    echo "| benchmark | wall time | steps | attempted | evaluations | err angle [rad] | err force [N] | err activation |"
    echo "|---|---|---|---|---|---|---|---|"
    awk -F, 'NR == 1 { gsub(/"/, ""); for (i = 1; i <= NF; ++i) column[$i] = i; next }
             $5 == "ms" { gsub(/"/, "", $1);
                 printf "| %s | %.1f ms | %d | %d | %d | %.2g | %.2g | %.2g |\n", $1, $4,
                     $(column["steps"]), $(column["attempted"]), $(column["evaluations"]),
                     $(column["err_angle_rad"]), $(column["err_force_N"]), $(column["err_activation"]) }' \
        "${work}/whole.csv"
} > "${output}"
echo "wrote ${output}" >&2
