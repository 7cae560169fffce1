#!/usr/bin/env bash
# Instructions one default run of study simulation 1 executes, for each app given (builds of
# different commits, or against Simbody with and without cmake/simbody-patches): callgrind's
# total for the whole process and its part inside System::realize, with the run's realization
# count. Instruction counts repeat exactly from run to run, unlike times.
#
#   bash benchmarks/run_instructions.sh "LABEL=APP" ... > benchmarks/run_instructions.md
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "${repo_dir}/benchmarks/machine_stamp.sh"
model="${repo_dir}/models/study_arm.osim"
if [[ $# -eq 0 ]]; then
    echo "usage: bash benchmarks/run_instructions.sh \"LABEL=APP\" ..." >&2
    exit 1
fi
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
echo "Instructions of \`musclesim run models/study_arm.osim\` (the default), $(machine_stamp "${repo_dir}")"
echo "(\`bash benchmarks/run_instructions.sh\`, callgrind). Evaluations: the derivative evaluations the run"
echo "reports; musclesim's integrators make them by plain code (model/PinTreeDynamics.h), so the part"
echo "inside Simbody's System::realize is what is left: the run's start and the changes of method."
echo
writing=()
echo "| app | whole process | in System::realize | evaluations | realize per evaluation |"
echo "|---|---|---|---|---|"
for entry in "$@"; do
    label="${entry%%=*}" app="${entry#*=}"
    if [[ ! -x "${app}" ]]; then
        echo "${app}: not an executable" >&2
        exit 1
    fi
    valgrind --tool=callgrind --callgrind-out-file="${work}/cg.out" "${app}" run "${model}" \
        > /dev/null 2> "${work}/log"
    total="$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "${work}/log")"
    realize="$(callgrind_annotate --inclusive=yes --threshold=100 "${work}/cg.out" 2> /dev/null |
        grep -F '???:SimTK::System::realize(SimTK::State const&, SimTK::Stage) const [' |
        head -n 1 | awk '{ gsub(",", "", $1); print $1 }' || true)"
    realize="${realize:-0}"
    realizations="$("${app}" run "${model}" 2>&1 | sed -n 's/.* \([0-9]*\) derivative evaluations.*/\1/p')"
    awk -v l="${label}" -v t="${total}" -v r="${realize}" -v n="${realizations}" 'BEGIN {
        printf "| %s | %.1f M | %.1f M | %d | %.0f |\n", l, t / 1e6, r / 1e6, n, r / n }'
    # The same run writing its table (--out run.sto), as the README's commands do.
    valgrind --tool=callgrind --callgrind-out-file="${work}/cg.out" "${app}" run "${model}" \
        --out "${work}/run.sto" > /dev/null 2> "${work}/log"
    with_table="$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "${work}/log")"
    writing+=("$(awk -v l="${label}" -v t="${total}" -v w="${with_table}" -v b="$(wc -c < "${work}/run.sto")" 'BEGIN {
        printf "| %s | %.1f M | %.1f M | %.1f M | %.0f kB |", l, t / 1e6, w / 1e6, (w - t) / 1e6, b / 1e3 }')")
done
echo
echo "The same run with \`--out run.sto\` (the table of 1001 rows written):"
echo
echo "| app | without | with --out | writing | the .sto |"
echo "|---|---|---|---|---|"
printf '%s\n' "${writing[@]}"
