#!/usr/bin/env bash
# Draws docs/figures/excitation_piecewise_constant.png: the study's arm as OpenSim 4.5.2 wrote it
# with a PiecewiseConstantFunction in its PrescribedController (data/simulations_t2/, the model of
# OpenSim's reference run), simulated by musclesim's default run.
#   bash docs/figures/make_excitation_figure.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
app="$(cd "${1:-${repo_dir}/build}" && pwd)/bin/musclesim"
cd "${repo_dir}" # relative paths, so the figure's title names the model as the repository does
"${app}" run data/simulations_t2/piecewise_constant.osim \
    --plot docs/figures/excitation_piecewise_constant.png
