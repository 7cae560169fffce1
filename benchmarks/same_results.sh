#!/usr/bin/env bash
# Do two builds of the app compute bit-identical results? Runs the same cases with this build's
# app and BASELINE_APP (e.g. one built against Simbody without cmake/simbody-patches, or an older
# commit) and compares every table they write, number for number: each number is rewritten with
# 17 significant digits first, so a build writing the shortest exact digits ("0.3") and one
# writing 17 ("0.29999999999999999") compare equal exactly when their doubles are equal; all
# other text must match byte for byte.
#
#   BASELINE_APP=/path/to/other/build/bin/musclesim bash benchmarks/same_results.sh [BUILD_DIR]
#
# Cases: every model in models/ with every integrator, a delayed reflex (a state with history),
# the study, a sweep (its summary, record, manifest and every run's table), the stretch test,
# the pendulum test and the forward tool's example setup. Prints one line per case; exit 1 if any differ.
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${repo_dir}/build}"
app="${build_dir}/bin/musclesim"
if [[ -z "${BASELINE_APP:-}" || ! -x "${BASELINE_APP}" ]]; then
    echo "BASELINE_APP=${BASELINE_APP:-}: not an executable (give another build's bin/musclesim)" >&2
    exit 1
fi
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

# The table with every number in 17 significant digits (awk reads each as the nearest double,
# as any exact writer's digits are; text fields such as headers stay as they are).
canonical() { # FILE
    awk '{
        line = $0; out = ""
        while (match(line, /[,\t]/)) {
            out = out field(substr(line, 1, RSTART - 1)) substr(line, RSTART, 1)
            line = substr(line, RSTART + 1)
        }
        print out field(line)
    }
    function field(text) {
        if (text ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) {
            return sprintf("%.17g", text + 0)
        }
        return text
    }' "$1"
}

differ=0
cases=0
# compare NAME ARGS...: ARGS with OUT standing for the output (a file name or folder).
compare() {
    local name="$1" a b
    shift
    a="${work}/${name}.this" b="${work}/${name}.baseline"
    mkdir -p "${a}" "${b}"
    "${app}" "${@//OUT/${a}}" > /dev/null 2>&1 || true
    "${BASELINE_APP}" "${@//OUT/${b}}" > /dev/null 2>&1 || true
    cases=$((cases + 1))
    # Figures and animations are left out (their bytes may embed tool versions), and so are the
    # header lines that name the app or the output folder (the command that made a table) and a
    # sweep shard's lock (it holds its process id).
    local file relative order found=0 same=1
    while IFS= read -r file; do
        case "${file}" in *.png | *.gif | *.lock) continue ;; esac
        found=1
        relative="${file#"${a}"/}"
        # A shard's completion record lists runs in the order they finished, which the threads
        # decide: its lines are compared as a set.
        order=cat
        case "${relative}" in progress_shard_*) order=sort ;; esac
        if ! cmp -s <(grep -vF -e "${app}" -e "${a}" "${file}" | canonical /dev/stdin | ${order}) \
            <(grep -vF -e "${BASELINE_APP}" -e "${b}" "${b}/${relative}" 2> /dev/null |
                canonical /dev/stdin | ${order}); then
            same=0
            echo "DIFFERENT  ${name}: ${relative}"
        fi
    done < <(find "${a}" -type f | sort)
    if [[ "${found}" -eq 0 ]]; then
        echo "NO OUTPUT  ${name}"
        same=0
    elif [[ "${same}" -eq 1 ]]; then
        echo "same       ${name}"
    fi
    [[ "${same}" -eq 1 ]] || differ=$((differ + 1))
}

for model in "${repo_dir}"/models/*.osim; do
    for integrator in auto bs23-rosw bs23 rk-merson rk-feldberg rk3 cpodes; do
        compare "$(basename "${model}" .osim)_${integrator}" run "${model}" \
            --integrator "${integrator}" --out OUT/run.sto
    done
done
compare study_arm_delayed_reflex run "${repo_dir}/models/study_arm.osim" \
    --reflex "tsrt:threshold_deg=60,stretch=decreasing,gain_per_rad=2,delay_ms=30" --out OUT/run.sto
compare spastic_arm_stretch stretch "${repo_dir}/models/spastic_arm.osim" --out-dir OUT
compare study study --model "${repo_dir}/models/study_arm.osim" --out-dir OUT
compare study_arm_sweep sweep "${repo_dir}/models/study_arm.osim" --threads 2 \
    --grid biceps.max_isometric_force=80:160:3 --grid biceps.fiber_damping=0:0.2:2 --out-dir OUT
compare spastic_arm_pendulum pendulum "${repo_dir}/models/spastic_arm.osim" --release 90 \
    --out-dir OUT
for integrator in rk-merson auto; do
    compare "arm26_forward_${integrator}" forward "${repo_dir}/models/arm26_Setup_Forward.xml" \
        --integrator "${integrator}" --results-dir OUT
done

echo "${cases} cases, ${differ} different"
[[ "${differ}" -eq 0 ]]
