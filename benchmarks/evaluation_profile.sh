#!/usr/bin/env bash
# Where one derivative evaluation of the study arm goes, in instructions (callgrind: repeatable,
# unlike times): BM_DerivativeEvaluation_Musclesim under valgrind, each of Simbody's
# realization stages and musclesim's parts inclusive, per evaluation (per System::realize call);
# then BM_DerivativeEvaluation_PinTreeDynamics, the plain-code evaluation musclesim's own
# integrators use, by its parts.
#
#   bash benchmarks/evaluation_profile.sh [BUILD_DIR] > benchmarks/evaluation_profile.txt
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "${repo}/benchmarks/machine_stamp.sh"
build="${1:-${repo}/build}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
valgrind --tool=callgrind --callgrind-out-file="${work}/cg.out" \
    "${build}/bin/musclesim_simulation_benchmark" \
    --benchmark_filter='BM_DerivativeEvaluation_Musclesim' --benchmark_min_time=3 \
    > /dev/null 2> "${work}/valgrind.log"
callgrind_annotate --inclusive=yes --tree=calling "${work}/cg.out" > "${work}/tree.txt" 2> /dev/null
echo "Instructions per derivative evaluation, $(machine_stamp "${repo}")"
echo "(\`bash benchmarks/evaluation_profile.sh\`: callgrind over BM_DerivativeEvaluation_Musclesim, inclusive)"
echo
# The inclusive count of a function (its first line in the tree: "  N (x%)  * ...name...").
inclusive() { grep -F "*  ???:$1" "${work}/tree.txt" | head -n 1 | awk '{ gsub(",", "", $1); print $1 }'; }
calls="$(grep -F "???:SimTK::System::realize(SimTK::State const&, SimTK::Stage) const (" "${work}/tree.txt" |
    head -n 1 | sed 's/.*(\([0-9,]*\)x).*/\1/' | tr -d ,)"
echo "| part | instructions per evaluation |"
echo "|---|---|"
for entry in \
    "SimTK::System::realize(SimTK::State const&, SimTK::Stage) const|the whole realization" \
    "SimTK::System::Guts::realizeTime(|Stage::Time" \
    "SimTK::System::Guts::realizePosition(|Stage::Position" \
    "SimTK::System::Guts::realizeVelocity(|Stage::Velocity" \
    "SimTK::System::Guts::realizeDynamics(|Stage::Dynamics" \
    "musclesim::MuscleForceImpl::calcForce(|  of it, the muscle (its equations and path)" \
    "SimTK::Force::GravityImpl::calcForce(|  of it, gravity" \
    "SimTK::System::Guts::realizeAcceleration(|Stage::Acceleration" \
    "SimbodyMatterSubsystemRep::realizeLoopForwardDynamics(|  of it, the forward dynamics"; do
    name="${entry%%|*}" label="${entry#*|}"
    count="$(inclusive "${name}")"
    awk -v c="${count:-0}" -v n="${calls}" -v l="${label}" 'BEGIN { printf "| %s | %.0f |\n", l, c / n }'
done
echo
echo "(${calls} evaluations counted, the benchmark's warm-up included.)"

valgrind --tool=callgrind --callgrind-out-file="${work}/cg2.out" \
    "${build}/bin/musclesim_simulation_benchmark" \
    --benchmark_filter='BM_DerivativeEvaluation_PinTreeDynamics' --benchmark_min_time=3 \
    > /dev/null 2> "${work}/valgrind2.log"
callgrind_annotate --inclusive=yes --tree=calling "${work}/cg2.out" > "${work}/tree.txt" 2> /dev/null
calls="$(grep -F "???:musclesim::PinTreeDynamics::evaluate(double, double const*, double*) (" "${work}/tree.txt" |
    head -n 1 | sed 's/.*(\([0-9,]*\)x).*/\1/' | tr -d ,)"
echo
echo "The same evaluation by model/PinTreeDynamics.h (BM_DerivativeEvaluation_PinTreeDynamics):"
echo
echo "| part | instructions per evaluation |"
echo "|---|---|"
for entry in \
    "musclesim::PinTreeDynamics::evaluate(|the whole evaluation" \
    "musclesim::PinTreeDynamics::calcKinematics(|the bodies' positions, velocities, inertias" \
    "musclesim::PinTreeDynamics::applyMuscles(|the muscle: its path, solve and forces" \
    "musclesim::MillardMuscle::calcOutputs(|  of it, the muscle's equations (MillardMuscle)" \
    "musclesim::PinTreeDynamics::solveAccelerations(|the forward dynamics"; do
    name="${entry%%|*}" label="${entry#*|}"
    count="$(inclusive "${name}")"
    awk -v c="${count:-0}" -v n="${calls}" -v l="${label}" 'BEGIN { printf "| %s | %.0f |\n", l, c / n }'
done
echo
echo "(${calls} evaluations counted, the benchmark's warm-up included.)"
