#!/usr/bin/env bash
# Draws the README's reflex figures: the study's arm and simulation 1's step with a stretch-
# threshold (TSRT) reflex on the biceps (threshold 100 degrees, mu 0.25 s, gain 2 per rad), without
# and with a 30 ms transmission delay, simulated by musclesim's default run.
#   docs/figures/reflex_tsrt_undelayed.png, docs/figures/reflex_tsrt_delayed_30ms.png
#   bash docs/figures/make_reflex_figures.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
app="$(cd "${1:-${repo_dir}/build}" && pwd)/bin/musclesim"
cd "${repo_dir}"
reflex="tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.25,gain_per_rad=2"
"${app}" run models/study_arm.osim --reflex "${reflex}" --plot docs/figures/reflex_tsrt_undelayed.png
"${app}" run models/study_arm.osim --reflex "${reflex},delay_ms=30" \
    --plot docs/figures/reflex_tsrt_delayed_30ms.png
