#!/usr/bin/env bash
# Peak resident memory (GNU time's %M) of one default run of study simulation 1, of sweeps of
# 10, 100 and 1,000 runs of it (2 threads, --save summary): what a run holds is freed after it,
# so a sweep's peak should stay flat in the number of runs; and of one shard of a million-run
# grid (a shard expands only its own runs).
#
#   bash benchmarks/memory.sh [BUILD_DIR] > benchmarks/memory.md
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "${repo}/benchmarks/machine_stamp.sh"
app="${1:-${repo}/build}/bin/musclesim"
model="${repo}/models/study_arm.osim"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
peak_kb() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -n 1; }

echo "Peak resident memory, $(machine_stamp "${repo}")"
echo "(\`bash benchmarks/memory.sh\`; GNU time's maximum resident set size)"
echo
echo "| what | peak resident memory |"
echo "|---|---|"
echo "| \`musclesim run models/study_arm.osim --out one.csv\` | $(peak_kb "${app}" run "${model}" --out "${work}/one.csv") KB |"
for runs in 10 100 1000; do
    rm -rf "${work}/sweep"
    echo "| sweep of ${runs} runs (2 threads, --save summary) | $(peak_kb "${app}" sweep "${model}" \
        --grid biceps.max_isometric_force=50:200:${runs} --threads 2 --save summary \
        --out-dir "${work}/sweep") KB |"
done
# One shard of a million-run grid: what an array task of a huge sweep holds before its runs.
rm -rf "${work}/sweep"
start=${EPOCHREALTIME/./}
peak="$(peak_kb "${app}" sweep "${model}" --grid biceps.max_isometric_force=50:200:1000 \
    --grid biceps.activation_time_constant=0.005:0.05:1000 --shard 1/1000000 --t-end 1 \
    --save summary --out-dir "${work}/sweep")"
end=${EPOCHREALTIME/./}
echo "| one shard (1 run) of a 1,000 x 1,000 grid, \`--shard 1/1000000\` | ${peak} KB, $(((end - start) / 1000)) ms in all |"
