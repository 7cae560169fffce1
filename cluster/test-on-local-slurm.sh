#!/usr/bin/env bash
# The sweep on a real Slurm: starts a one-node cluster on this machine (cluster/local-slurm.sh,
# Debian's slurm-wlm and munge, installed if missing), and with the repository's own job template
# (cluster/sweep.sbatch), the one the README tells users to submit:
#
#  1. submits a 64-run sweep as a 4-task job array, merges the shards and checks the summary and
#     every run's table are identical to one process running the same sweep;
#  2. submits a slower 64-run sweep, kills one task mid-run (scancel), checks the merge refuses
#     the incomplete shard, resubmits that task alone, checks it ran only what its record lacked,
#     and that the merge is again identical to one process;
#  3. stops every daemon it started and checks none is left.
#
#   bash cluster/test-on-local-slurm.sh [BUILD_DIR]     # as root, or through sudo
#
# About a minute on 2 cores. .ci/run runs it as its own stage.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-${repo}/build}" && pwd)"
export MUSCLESIM="${build}/bin/musclesim"
template="${repo}/cluster/sweep.sbatch"
model="${repo}/models/study_arm.osim"

say() { echo "slurm test: $*"; }
fail() {
    echo "slurm test: FAILED: $*" >&2
    exit 1
}

[[ -x "${MUSCLESIM}" ]] || fail "no app at ${MUSCLESIM}; build first (bash cmake/setup.sh)"
if [[ "$(id -u)" -ne 0 ]]; then
    # slurmd starts jobs as their users, so it runs as root: as a normal user, through sudo.
    command -v sudo >/dev/null 2>&1 || fail "needs root (slurmd starts jobs as their users)"
    say "not root: running as root through sudo"
    exec sudo -n --preserve-env=MUSCLESIM_SLURM_PORT bash "${BASH_SOURCE[0]}" "${build}"
fi

packages=()
for package in slurm-wlm munge; do
    if [[ "$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)" != "install ok installed" ]]; then
        packages+=("${package}")
    fi
done
if ((${#packages[@]} > 0)); then
    say "installing Debian's ${packages[*]}"
    export DEBIAN_FRONTEND=noninteractive
    # The packages would start the machine's own munge and Slurm services; this test starts its
    # own. Where no policy says otherwise, one that refuses service starts (exit 101, Debian's
    # invoke-rc.d convention) holds during the install only.
    policy=/usr/sbin/policy-rc.d
    temporary_policy=0
    if [[ ! -e "${policy}" ]]; then
        printf '#!/bin/sh\nexit 101\n' >"${policy}"
        chmod +x "${policy}"
        temporary_policy=1
    fi
    status=0
    { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${packages[@]}" \
        >/dev/null; } || status=$?
    if ((temporary_policy)); then
        rm -f "${policy}"
    fi
    ((status == 0)) || fail "could not install ${packages[*]}"
fi

# shellcheck source=cluster/local-slurm.sh
source "${repo}/cluster/local-slurm.sh"
work="$(mktemp -d /tmp/musclesim-slurm-test.XXXXXX)"
finish() {
    local status=$?
    if ! local_slurm_stop; then
        status=1
    fi
    if ((status == 0)); then
        rm -rf "${work}"
        say "passed"
    else
        say "kept ${work} (logs in ${work}/cluster/log and ${work}/logs)" >&2
    fi
    exit "${status}"
}
trap finish EXIT
local_slurm_start "${work}/cluster"
mkdir -p "${work}/logs"

# Submits the template as an array ($1, e.g. 1-4) with the sweep's arguments and waits for it.
# Prints the job id.
submit_and_wait() {
    local array="$1"
    shift
    timeout 600 sbatch --parsable --wait --array="${array}" \
        --output="${work}/logs/%x-%A_%a.log" "${template}" 4 "$@"
}

# 1. A 64-run sweep (8 strengths x 8 activation time constants, 2 s each) on 4 array tasks.
sweep=("${model}" --t-end 2 --grid biceps.max_isometric_force=60:200:8
    --grid biceps.activation_time_constant=0.005:0.04:8)
"${MUSCLESIM}" sweep "${sweep[@]}" --threads 2 --out-dir "${work}/single" >/dev/null 2>&1
say "submitting a 64-run sweep as a 4-task array"
job="$(submit_and_wait 1-4 "${sweep[@]}" --out-dir "${work}/array")" ||
    fail "the array did not finish cleanly (logs in ${work}/logs)"
"${MUSCLESIM}" sweep-merge "${work}/array" --out-dir "${work}/array"
cmp "${work}/single/summary.csv" "${work}/array/summary.csv" ||
    fail "the merged summary differs from one process's"
diff -r "${work}/single/runs" "${work}/array/runs" >/dev/null ||
    fail "the array's run tables differ from one process's"
say "job ${job}: merged summary and all 64 run tables identical to one process's"

# 2. A slower sweep (runs of ~0.1 s, 16 per task), one task killed mid-run and resubmitted.
slow=("${model}" --t-end 10 --accuracy 1e-9
    --grid biceps.max_isometric_force=60:200:8 --grid biceps.activation_time_constant=0.005:0.04:8)
"${MUSCLESIM}" sweep "${slow[@]}" --threads 2 --out-dir "${work}/slow-single" >/dev/null 2>&1
job="$(sbatch --parsable --array=1-4 --output="${work}/logs/%x-%A_%a.log" "${template}" 4 \
    "${slow[@]}" --out-dir "${work}/slow")"
record="${work}/slow/progress_shard_2_of_4.csv"
# The record holds its title and header, then a line per finished run: kill after 3 runs.
recorded() { [[ -f "${record}" ]] && (($(wc -l <"${record}") >= 2 + 3)); }
local_slurm_wait_for 300 recorded || fail "task 2 of job ${job} recorded no runs"
scancel "${job}_2"
say "job ${job}: task 2 cancelled after $(($(wc -l <"${record}") - 2)) of its 16 runs"
array_done() { [[ -z "$(squeue -h -j "${job}" 2>/dev/null)" ]]; }
local_slurm_wait_for 600 array_done || fail "job ${job} did not end"
[[ ! -f "${work}/slow/sweep_shard_2_of_4.txt" ]] || fail "task 2 finished before it was killed"
if "${MUSCLESIM}" sweep-merge "${work}/slow" --out-dir "${work}/slow" >"${work}/logs/refused.txt" 2>&1; then
    fail "the merge took a shard that had been killed"
fi
grep -q "shard 2/4 is not complete" "${work}/logs/refused.txt" ||
    fail "the merge's refusal does not name the incomplete shard: $(cat "${work}/logs/refused.txt")"
done_before=$(($(wc -l <"${record}") - 2))
rerun="$(submit_and_wait 2 "${slow[@]}" --out-dir "${work}/slow")" ||
    fail "the resubmitted task failed (logs in ${work}/logs)"
log="$(ls "${work}"/logs/*-"${rerun}"_2.log)"
grep -q "16 in this shard, ${done_before} already recorded, $((16 - done_before)) to run" "${log}" ||
    fail "the resubmitted task did not resume from its record: $(cat "${log}")"
"${MUSCLESIM}" sweep-merge "${work}/slow" --out-dir "${work}/slow"
cmp "${work}/slow-single/summary.csv" "${work}/slow/summary.csv" ||
    fail "after the resume the merged summary differs from one process's"
# Every table identical, none cut short or left half-written by the kill.
diff -r "${work}/slow-single/runs" "${work}/slow/runs" ||
    fail "after the resume the run tables differ from one process's"
say "job ${rerun}: task 2 resumed (${done_before} runs kept, $((16 - done_before)) run);" \
    "merged summary and run tables identical to one process's"
