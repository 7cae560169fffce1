#!/usr/bin/env bash
# Draws the README's arm26 figures from models/arm26_nowrap_steps.osim (OpenSim's arm26 without
# its wrap objects: the flexors then the extensors stepped up), simulated 3 s by musclesim's
# default run, and writes where and on what they were made:
#   docs/figures/arm26.png          excitations, activations, both joint angles, fiber forces
#   docs/figures/arm26_stills.png   five frames of `run --animate`
#   docs/figures/arm26_figures.txt  the machine stamp and the command
#   bash docs/figures/make_arm26_figures.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
app="$(cd "${1:-${repo_dir}/build}" && pwd)/bin/musclesim"
source "${repo_dir}/benchmarks/machine_stamp.sh"
cd "${repo_dir}" # relative paths, so the figures' titles name the model as the repository does
command=(run models/arm26_nowrap_steps.osim --t-end 3 --plot docs/figures/arm26.png
    --stills docs/figures/arm26_stills.png)
"${app}" "${command[@]}"
{
    echo "$(machine_stamp "${repo_dir}")"
    echo "musclesim ${command[*]}"
} > docs/figures/arm26_figures.txt
