#!/usr/bin/env bash
# Sweep throughput with the sweep's bookkeeping (completion record, manifest, run tables in
# folders): the same 64 runs of the study arm (10 s, the default auto at 1e-5, strengths
# 50-200 N) on 1 and on 2 threads, alternating, 5 times each, with --save full and summary.
# Prints a Markdown table: the median wall time of each and the speed-up of 2 threads over 1.
# With BASELINE_APP (another build's bin/musclesim, e.g. of the commit a change started from),
# also that app's sweep of the same runs on 1 thread, alternating with this build's, and the
# ratios (a baseline without --save writes every run's table, as --save full does).
#
#   [BASELINE_APP=...] bash benchmarks/sweep_throughput.sh [BUILD_DIR] > benchmarks/sweep_throughput.md
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "${repo}/benchmarks/machine_stamp.sh"
build="${1:-${repo}/build}"
app="${build}/bin/musclesim"
model="${repo}/models/study_arm.osim"
if [[ -n "${BASELINE_APP:-}" && ! -x "${BASELINE_APP}" ]]; then
    echo "BASELINE_APP=${BASELINE_APP}: not an executable (give another build's bin/musclesim)" >&2
    exit 1
fi
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

elapsed_ms() { # threads save [app]
    rm -rf "${work}/sweep"
    local start=${EPOCHREALTIME/./}
    # A sweep that fails must stop the script, not leave a time: errexit does not reach into $(...).
    "${3:-${app}}" sweep "${model}" --grid biceps.max_isometric_force=50:200:64 --threads "$1" \
        ${2:+--save "$2"} --out-dir "${work}/sweep" >"${work}/sweep.log" 2>&1 || {
        echo "the sweep of ${3:-${app}} failed:" >&2
        tail -n 5 "${work}/sweep.log" >&2
        exit 1
    }
    local end=${EPOCHREALTIME/./}
    echo $(((end - start) / 1000))
}
median() { printf '%s\n' "$@" | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'; }

echo "Sweep throughput, $(machine_stamp "${repo}")"
echo "(\`bash benchmarks/sweep_throughput.sh\`: 64 runs of 10 s, median of 5 alternating runs)"
echo
echo "| --save | 1 thread | 2 threads | speed-up | per run, 1 thread |"
echo "|---|---|---|---|---|"
for save in full summary; do
    one=() two=()
    for _ in 1 2 3 4 5; do
        one+=("$(elapsed_ms 1 "${save}")")
        two+=("$(elapsed_ms 2 "${save}")")
    done
    m1="$(median "${one[@]}")"
    m2="$(median "${two[@]}")"
    echo "| ${save} | ${m1} ms | ${m2} ms | $(awk -v a="${m1}" -v b="${m2}" 'BEGIN { printf "%.2f", a / b }')x | $(awk -v a="${m1}" 'BEGIN { printf "%.1f", a / 64 }') ms |"
done
if [[ -n "${BASELINE_APP:-}" ]]; then
    echo
    echo "Side by side on 1 thread with BASELINE_APP (\`${BASELINE_APP}\`, no --save option), median of 5 alternating:"
    echo
    echo "| sweep | per run | baseline / this |"
    echo "|---|---|---|"
    base=() full=() summary=()
    for _ in 1 2 3 4 5; do
        base+=("$(elapsed_ms 1 "" "${BASELINE_APP}")")
        full+=("$(elapsed_ms 1 full)")
        summary+=("$(elapsed_ms 1 summary)")
    done
    mb="$(median "${base[@]}")" mf="$(median "${full[@]}")" ms="$(median "${summary[@]}")"
    per_run() { awk -v a="$1" 'BEGIN { printf "%.1f ms", a / 64 }'; }
    echo "| BASELINE_APP | $(per_run "${mb}") | 1 |"
    echo "| this build, --save full | $(per_run "${mf}") | $(awk -v a="${mb}" -v b="${mf}" 'BEGIN { printf "%.2f", a / b }')x |"
    echo "| this build, --save summary | $(per_run "${ms}") | $(awk -v a="${mb}" -v b="${ms}" 'BEGIN { printf "%.2f", a / b }')x |"
fi
