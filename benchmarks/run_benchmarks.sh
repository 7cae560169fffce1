#!/usr/bin/env bash
# Runs musclesim's benchmarks and writes their figures as a Markdown table.
#
#   bash benchmarks/run_benchmarks.sh [BUILD_DIR] [OUTPUT.md]     (defaults: build, benchmarks/RESULTS.md)
#   OPENSIM_ORACLE="opensim-cmd run-tool setup.xml" bash benchmarks/run_benchmarks.sh
#   BASELINE_APP=/path/to/an/older/build/bin/musclesim bash benchmarks/run_benchmarks.sh
#
# BASELINE_APP: another build's app (e.g. of the commit an issue started from), whose default run
# of study simulation 1 alternates with this build's: both whole processes and both runs'
# integration times (each run prints its own), medians of 21 pairs.
#
# OpenSim is timed only when OPENSIM_ORACLE names a command that runs OpenSim's forward tool on
# study simulation 1 (it is not on this project's machines); its runs alternate with musclesim's
# default run so the ratio is measured in one stretch. Without it the table says OpenSim was not
# measured here.
#
# Benchmarks are not tests: run them on a quiet machine; compare ratios measured in one run.
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${repo_dir}/build}"
output="${2:-${repo_dir}/benchmarks/RESULTS.md}"
if [[ -n "${BASELINE_APP:-}" && ! -x "${BASELINE_APP}" ]]; then
    echo "BASELINE_APP=${BASELINE_APP}: not an executable (give another build's bin/musclesim)" >&2
    exit 1
fi
source "${repo_dir}/benchmarks/machine_stamp.sh"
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
run whole musclesim_simulation_benchmark 'StudySim1_(Musclesim|EquationsFloor)'
run muscles musclesim_simulation_benchmark 'StudySim1_SplitBiceps'
run reflex musclesim_reflex_benchmark 'StretchRun'

# Whole-process wall time of the app (what a user waits for), median of 21 runs, timed by bash's
# own clock (no process is forked to read it).
process_ms() { # args...
    local times=() start end
    for _ in $(seq 21); do
        start=${EPOCHREALTIME/./}
        "$@" > /dev/null 2>&1
        end=${EPOCHREALTIME/./}
        times+=($(( end - start )))
    done
    printf '%s\n' "${times[@]}" | sort -n | awk '{ t[NR] = $1 } END { printf "%.1f", t[11] / 1000 }'
}
app="${build_dir}/bin/musclesim"
model="${repo_dir}/models/study_arm.osim"
echo "timing whole processes of ${app}" >&2
process_true="$(process_ms /bin/true)"
process_help="$(process_ms "${app}" --help)"
process_short="$(process_ms "${app}" run "${model}" --t-end 0.01)"
process_default="$(process_ms "${app}" run "${model}")"
process_bs23="$(process_ms "${app}" run "${model}" --integrator bs23)"
process_opensim="$(process_ms "${app}" run "${model}" --integrator rk-merson)"

# The default run against BASELINE_APP's, alternating; integration times from each run's own
# "simulated in X s" line.
baseline_lines=""
if [[ -n "${BASELINE_APP:-}" ]]; then
    echo "timing ${BASELINE_APP}'s default run, alternating with this build's" >&2
    base_process=() base_integration=() this_process=() this_integration=()
    integration_us() { sed -n 's/.* simulated in \([0-9.]*\) s.*/\1/p' "$1" | awk '{ printf "%d", $1 * 1e6 }'; }
    for _ in $(seq 21); do
        start=${EPOCHREALTIME/./}
        "${BASELINE_APP}" run "${model}" > "${work}/base.log" 2>&1
        end=${EPOCHREALTIME/./}
        base_process+=($(( end - start )))
        base_integration+=("$(integration_us "${work}/base.log")")
        start=${EPOCHREALTIME/./}
        "${app}" run "${model}" > "${work}/this.log" 2>&1
        end=${EPOCHREALTIME/./}
        this_process+=($(( end - start )))
        this_integration+=("$(integration_us "${work}/this.log")")
    done
    median_ms() { printf '%s\n' "$@" | sort -n | awk '{ t[NR] = $1 } END { printf "%.1f", t[int((NR + 1) / 2)] / 1000 }'; }
    bp="$(median_ms "${base_process[@]}")" bi="$(median_ms "${base_integration[@]}")"
    tp="$(median_ms "${this_process[@]}")" ti="$(median_ms "${this_integration[@]}")"
    base_evaluations="$(sed -n 's/.*, \([0-9]*\) derivative evaluations.*/\1/p' "${work}/base.log")"
    this_evaluations="$(sed -n 's/.*, \([0-9]*\) derivative evaluations.*/\1/p' "${work}/this.log")"
    baseline_lines="| the baseline's default run (\`BASELINE_APP\` $(cd "$(dirname "${BASELINE_APP}")" && git log -1 --format=%h 2>/dev/null || echo "?"): ${base_evaluations} evaluations), alternating | ${bp} ms | ${bi} ms |
| this build's default run (${this_evaluations} evaluations), alternating with it | ${tp} ms | ${ti} ms |
| ratio baseline / this build | $(awk -v a="${bp}" -v b="${tp}" 'BEGIN { printf "%.2fx", a / b }') | $(awk -v a="${bi}" -v b="${ti}" 'BEGIN { printf "%.2fx", a / b }') |"
fi
opensim_line="OpenSim was not measured in this run (no OPENSIM_ORACLE command given)."
if [[ -n "${OPENSIM_ORACLE:-}" ]]; then
    echo "timing OpenSim: ${OPENSIM_ORACLE}, alternating with the default run" >&2
    oracle_times=() default_times=()
    for _ in $(seq 11); do
        start=${EPOCHREALTIME/./}
        ${OPENSIM_ORACLE} > /dev/null 2>&1 # a command line: split into words on purpose
        end=${EPOCHREALTIME/./}
        oracle_times+=($(( end - start )))
        start=${EPOCHREALTIME/./}
        "${app}" run "${model}" > /dev/null 2>&1
        end=${EPOCHREALTIME/./}
        default_times+=($(( end - start )))
    done
    median() { printf '%s\n' "$@" | sort -n | awk '{ t[NR] = $1 } END { printf "%.1f", t[6] / 1000 }'; }
    oracle_ms="$(median "${oracle_times[@]}")"
    paired_default_ms="$(median "${default_times[@]}")"
    opensim_line="OpenSim measured in this run (\`${OPENSIM_ORACLE}\`, median of 11 alternating with the default
run): ${oracle_ms} ms against ${paired_default_ms} ms, $(awk -v a="${oracle_ms}" -v b="${paired_default_ms}" 'BEGIN { printf "%.1f", a / b }')x."
fi

# Sweep throughput: the same 64 runs of 10 s on 1 and on 2 threads (median of 3 each).
sweep_ms() { # threads
    local times=() start end
    for _ in $(seq 3); do
        start=${EPOCHREALTIME/./}
        "${app}" sweep "${model}" --grid biceps.max_isometric_force=50:200:64 --threads "$1" \
            --out-dir "${work}/sweep" > /dev/null 2>&1
        end=${EPOCHREALTIME/./}
        times+=($(( end - start )))
    done
    printf '%s\n' "${times[@]}" | sort -n | awk '{ t[NR] = $1 } END { printf "%.0f", t[2] / 1000 }'
}
echo "timing sweeps" >&2
sweep_1="$(sweep_ms 1)"
sweep_2="$(sweep_ms 2)"

# The start of an awk program over whole-run rows: columns by header name, only the rows timed in
# ms (the benchmarks), names unquoted, and within_opensim(): is this row's every error within
# OpenSim 4.5.2's own at accuracy 1e-5?
whole_rows='function within_opensim() {
    return $(column["err_angle_rad"]) <= 1.1e-7 && $(column["err_force_N"]) <= 7.7e-3 &&
           $(column["err_activation"]) <= 5.3e-6 }
    NR == 1 { gsub(/"/, ""); for (i = 1; i <= NF; ++i) column[$i] = i; next }
    $5 != "ms" { next }
    { gsub(/"/, "", $1) }'

{
    echo "# musclesim benchmarks"
    echo
    echo "Measured $(machine_stamp "${repo_dir}"), by \`bash benchmarks/run_benchmarks.sh\`."
    simbody_dir="$(sed -n 's/^Simbody_DIR:[A-Z]*=//p' "${build_dir}/CMakeCache.txt")"
    if [[ "${simbody_dir}" == /usr/* ]]; then
        echo "Simbody: Debian's libsimbody-dev $(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || echo '?') (${simbody_dir})."
    else
        echo "Simbody: a Release build of Debian's simbody source package (${simbody_dir})."
    fi
    if ldd "${app}" 2>&1 | grep -q "statically linked"; then
        echo "The app: one static executable (cmake/StaticApp.cmake)."
    else
        echo "The app: dynamically linked."
    fi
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
    echo "Arguments of BM_StudySim1_Musclesim: -10 log10(accuracy) (50: 1e-5, the default; the setting is calibrated,"
    echo "the same meaning for every integrator: docs/ACCURACY.md); whether outputs"
    echo "are interpolated (1) or every 10 ms sample ends an integrator step (0); the integrator (0 rk-merson,"
    echo "1 rk-feldberg, 2 rk3, 3 cpodes: Simbody's; 4 bs23, 5 bs23-rosw: musclesim's; 6 auto, the default). Errors are the largest differences from"
    echo "OpenSim's accuracy-1e-9 run at its 10 ms rows; \"OpenSim's\" marks the runs whose three errors"
    echo "are all within OpenSim 4.5.2's own at accuracy 1e-5 (errors 1.1e-7 rad, 7.7e-3 N, 5.3e-6)."
    echo
    echo "| benchmark | wall time | steps | attempted | evaluations | err angle [rad] | err force [N] | err activation | within OpenSim's |"
    echo "|---|---|---|---|---|---|---|---|---|"
    awk -F, "${whole_rows}"'
             {   ok = within_opensim()
                 printf "| %s | %.1f ms | %d | %d | %d | %.2g | %.2g | %.2g | %s |\n", $1, $4,
                     $(column["steps"]), $(column["attempted"]), $(column["evaluations"]),
                     $(column["err_angle_rad"]), $(column["err_force_N"]), $(column["err_activation"]),
                     ok ? "yes" : "" }' \
        "${work}/whole.csv"
    echo
    echo "## Equal error: the cheapest run of each integrator within OpenSim's errors"
    echo
    echo "| integrator | cheapest run | wall time | evaluations |"
    echo "|---|---|---|---|"
    awk -F, "${whole_rows}"'
             {   if (!within_opensim()) next
                 n = split($1, part, "/"); kind = ($1 ~ /EquationsFloor/) ? "equations floor" : part[4]
                 if (!(kind in best) || $4 < best[kind]) { best[kind] = $4; name[kind] = $1; ev[kind] = $(column["evaluations"]) } }
             END { split("rk-merson rk-feldberg rk3 cpodes bs23 bs23-rosw auto", label, " ")
                   for (k = 0; k <= 6; ++k) if (k in best) printf "| %s | %s | %.1f ms | %d |\n", label[k + 1], name[k], best[k], ev[k]
                   if ("equations floor" in best) printf "| (equations floor, RK-Merson) | %s | %.1f ms | %d |\n", name["equations floor"], best["equations floor"], ev["equations floor"] }' \
        "${work}/whole.csv"
    echo
    echo "## Whole process (\`musclesim run models/study_arm.osim ...\`, median of 21)"
    echo
    echo "| command | wall time |"
    echo "|---|---|"
    echo "| \`/bin/true\` (this machine's floor for any process) | ${process_true} ms |"
    echo "| \`musclesim --help\` (loading the program) | ${process_help} ms |"
    echo "| \`musclesim run study_arm.osim --t-end 0.01\` (reading, building and equilibrating the model) | ${process_short} ms |"
    echo "| \`musclesim run study_arm.osim\` (the default: auto at 1e-5, so bs23-rosw) | ${process_default} ms |"
    echo "| \`musclesim run study_arm.osim --integrator bs23\` | ${process_bs23} ms |"
    echo "| \`musclesim run study_arm.osim --integrator rk-merson\` (OpenSim's settings) | ${process_opensim} ms |"
    echo
    echo "## Cost per muscle (BM_StudySim1_SplitBiceps/N: the study's biceps split into N equal muscles, the same motion)"
    echo
    echo "| benchmark | wall time | evaluations |"
    echo "|---|---|---|"
    awk -F, "${whole_rows}"'{ printf "| %s | %.1f ms | %d |\n", $1, $4, $(column["evaluations"]) }' \
        "${work}/muscles.csv"
    echo
    echo "## Cost of a reflex (BM_StretchRun/D: a 90 °/s stretch of the relaxed study arm; D = -1 no reflex, else a TSRT reflex delayed by D ms)"
    echo
    echo "| benchmark | wall time | evaluations | against no reflex |"
    echo "|---|---|---|---|"
    awk -F, "${whole_rows}"'{ t[NR] = $4; n[NR] = $1; e[NR] = $(column["evaluations"]); if ($1 ~ /\/-1$/) base = $4 }
        END { for (i = 1; i <= NR; ++i) if (i in n) printf "| %s | %.1f ms | %d | %.2fx |\n", n[i], t[i], e[i], t[i] / base }' \
        "${work}/reflex.csv"
    if [[ -n "${baseline_lines}" ]]; then
        echo
        echo "## Side by side with BASELINE_APP (\`${BASELINE_APP}\`), 21 alternating pairs, medians"
        echo
        echo "| run | whole process | integration |"
        echo "|---|---|---|"
        echo "${baseline_lines}"
    fi
    echo
    echo "${opensim_line}"
    echo
    echo "## Sweep throughput (64 runs of 10 s, the default auto at 1e-5, median of 3)"
    echo
    echo "| threads | wall time | speed-up |"
    echo "|---|---|---|"
    echo "| 1 | ${sweep_1} ms | 1 |"
    echo "| 2 | ${sweep_2} ms | $(awk -v a="${sweep_1}" -v b="${sweep_2}" 'BEGIN { printf "%.2f", a / b }') |"
} > "${output}"
echo "wrote ${output}" >&2
