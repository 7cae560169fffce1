#!/usr/bin/env bash
# Draws the README's two-muscle figures from models/flexor_extensor_arm.osim (its own excitations:
# hold, flexion, co-contraction, extension into the joint limit, rest), simulated by musclesim's
# default run, and the stills of the study's simulation 1 that `musclesim study` writes:
#   docs/figures/flexor_extensor.png         excitations, elbow angle, fiber forces
#   docs/figures/flexor_extensor_stills.png  five frames of `run --animate`
#   docs/figures/study_sim1_frames.png       five frames of results/study_sim1.gif
#   docs/figures/study_spasticity.png        the study's simulation 1, healthy and spastic biceps
#   bash docs/figures/make_flexor_extensor_figures.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
app="$(cd "${1:-${repo_dir}/build}" && pwd)/bin/musclesim"
cd "${repo_dir}" # relative paths, so the figures' titles name the model as the repository does
"${app}" run models/flexor_extensor_arm.osim --plot docs/figures/flexor_extensor.png \
    --stills docs/figures/flexor_extensor_stills.png
study_dir="$(mktemp -d)"
trap 'rm -rf "${study_dir}"' EXIT
"${app}" study --out-dir "${study_dir}" > /dev/null
cp "${study_dir}/study_sim1_frames.png" docs/figures/study_sim1_frames.png
cp "${study_dir}/study_spasticity.png" docs/figures/study_spasticity.png
