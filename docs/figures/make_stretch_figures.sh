#!/usr/bin/env bash
# Draws the README's stretch-test figures with musclesim's default settings on the study's arm:
# - a spastic biceps: a TSRT reflex (threshold 60 degrees, mu 0.25 s, gain 1 per rad, 30 ms delay,
#   excitation clamped to [0, 1]) stretched from 120 to 20 degrees at 15 ... 240 deg/s:
#   docs/figures/stretch_torque_angle.png, stretch_onset_speed.png, stretch_peak_speed.png and
#   the summary docs/figures/stretch_summary.md;
# - our Hidler-Schmit-like spindle reflex (velocity gain 2, exponent 0.5, 30 ms delay) without and
#   with tendon-organ inhibition (gain 4 above 0.05 F_o), 120 to 60 degrees, plateau (and peak)
#   reflex torque against speed: docs/figures/stretch_inhibition.png;
# - the pendulum test of the same spastic biceps (TSRT 100 degrees, mu 0.25 s, 30 ms delay), the
#   upper arm horizontal, the forearm let go at 120 degrees: docs/figures/pendulum.png and
#   docs/figures/pendulum_summary.md.
#   bash docs/figures/make_stretch_figures.sh [BUILD_DIR]
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
app="$(cd "${1:-${repo_dir}/build}" && pwd)/bin/musclesim"
cd "${repo_dir}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
"${app}" stretch models/study_arm.osim --clamp-excitation unit \
    --reflex tsrt:threshold_deg=60,stretch=decreasing,mu_s=0.25,gain_per_rad=1,delay_ms=30 \
    --out-dir "${work}/tsrt" > /dev/null
for file in torque_angle.png onset_speed.png peak_speed.png summary.md; do
    cp "${work}/tsrt/stretch_${file}" "docs/figures/stretch_${file}"
done
spindle="spindle:velocity_gain=2,exponent=0.5,delay_ms=30,force_threshold=0.05"
for gain in 0 4; do
    "${app}" stretch models/study_arm.osim --from 120 --to 60 --speeds 15,30,60,90,120,180,240 \
        --reflex "${spindle},force_gain=${gain}" --out-dir "${work}/spindle_${gain}" > /dev/null
done
# Both summaries on one figure (columns: 1 speed, 7 plateau reflex torque, 5 peak).
gnuplot <<GNUPLOT
set terminal pngcairo size 900,420 font "sans,11"
set output "docs/figures/stretch_inhibition.png"
set datafile separator ","
set key top left
set grid
set title "Spindle reflex (30 ms delay) without and with tendon-organ inhibition, study arm, 120 -> 60 deg"
set xlabel "stretch speed [deg/s]"
set ylabel "reflex torque [N m]"
plot "${work}/spindle_0/stretch_summary.csv" every ::1 using 1:7 with linespoints lw 2 pt 7 \
         title "plateau, spindle alone", \
     "${work}/spindle_4/stretch_summary.csv" every ::1 using 1:7 with linespoints lw 2 pt 7 \
         title "plateau, with tendon-organ inhibition (gain 4)", \
     "${work}/spindle_4/stretch_summary.csv" every ::1 using 1:5 with points pt 6 ps 1.5 \
         title "peak, with inhibition"
GNUPLOT
"${app}" pendulum models/study_arm.osim --release 120 \
    --set /jointset/shoulder/shoulder_coord_0.default_value=-1.5707963267948966 \
    --reflex tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.25,gain_per_rad=1,delay_ms=30 \
    --out-dir "${work}/pendulum" > /dev/null
cp "${work}/pendulum/pendulum.png" "${work}/pendulum/pendulum_summary.md" docs/figures/
echo "wrote docs/figures/stretch_*.png, pendulum.png and their summaries"
