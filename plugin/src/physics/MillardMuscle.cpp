#include "musclesim/physics/MillardMuscle.h"

#include "MillardConfiguration.h"
#include "MillardSolution.h"
#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musclesim {

namespace {

/// The activation model of a muscle that ignores activation dynamics keeps its own default
/// minimum (OpenSim skips propagating the muscle's, docs/PHYSICS.md §2).
const ActivationParameters kActivationSubModelDefaults{};

} // namespace

const char* toString(MillardFormulation formulation) {
    switch (formulation) {
    case MillardFormulation::ElasticDamped:
        return "elastic_damped";
    case MillardFormulation::ElasticUndamped:
        return "elastic_undamped";
    case MillardFormulation::RigidTendon:
        return "rigid_tendon";
    }
    return "unknown";
}

MillardMuscle::MillardMuscle() : MillardMuscle("muscle", MillardMuscleParameters{}) {}

MillardMuscle::MillardMuscle(std::string name, const MillardMuscleParameters& parameters)
    : MillardMuscle(detail::resolveMillardConfiguration(name, parameters), name) {}

MillardMuscle::MillardMuscle(detail::ResolvedMillardConfiguration&& resolved,
                             const std::string& name)
    : m_name(name), m_parameters(std::move(resolved.parameters)),
      m_formulation(resolved.formulation), m_notes(std::move(resolved.notes)),
      m_activation(m_parameters.ignore_activation_dynamics ? kActivationSubModelDefaults
                                                           : m_parameters.activation),
      m_pennation(m_name.c_str(), m_parameters.optimal_fiber_length,
                  m_parameters.pennation_angle_at_optimal, m_parameters.maximum_pennation_angle),
      m_active_force_length(m_parameters.active_force_length),
      m_force_velocity(m_parameters.force_velocity),
      m_force_velocity_inverse(ForceVelocityInverseCurve::forMuscle(m_parameters.force_velocity)),
      m_fiber_force_length(m_parameters.fiber_force_length),
      m_tendon_force_length(m_parameters.tendon_force_length) {
    const double l_o = m_parameters.optimal_fiber_length;
    m_minimum_fiber_length_m =
        std::max(kSignificantReal,
                 std::max(m_parameters.active_force_length.min_norm_active_fiber_length * l_o,
                          m_pennation.getMinimumFiberLength()));
}

double MillardMuscle::getDefaultActivationState() const {
    return m_activation.clampActivation(m_parameters.default_activation);
}

double MillardMuscle::getDefaultFiberLengthState() const {
    return std::max(m_parameters.default_fiber_length, m_minimum_fiber_length_m);
}

double MillardMuscle::toActivationState(double activation) const {
    return m_activation.clampActivation(activation);
}

double MillardMuscle::toFiberLengthState(double fiber_length_m) const {
    return std::max(fiber_length_m, m_minimum_fiber_length_m);
}

std::unique_ptr<MuscleModel> MillardMuscle::clone() const {
    return std::make_unique<MillardMuscle>(*this);
}

MuscleScales MillardMuscle::getScales() const {
    return {m_parameters.optimal_fiber_length, m_parameters.max_contraction_velocity,
            m_parameters.max_isometric_force};
}

EquilibriumResult MillardMuscle::calcEquilibrium(double activation, double path_length_m,
                                                 double /*path_lengthening_speed_mps*/) const {
    return calcInitialEquilibrium(activation, path_length_m);
}

MuscleOutputs MillardMuscle::calcOutputs(const MuscleInputs& inputs) const {
    MuscleOutputs outputs;
    calcOutputs(inputs, outputs);
    return outputs;
}

void MillardMuscle::calcOutputs(const MuscleInputs& in, MuscleOutputs& out) const {
    const detail::MillardPositionLevel position = detail::calcPositionLevel(*this, in, out); // §5
    detail::FiberVelocitySolution velocity{};                                                // §6
    switch (m_formulation) {
    case MillardFormulation::RigidTendon:
        velocity =
            detail::solveRigidTendonFiberVelocity(*this, position, in.path_lengthening_speed_mps);
        break;
    case MillardFormulation::ElasticUndamped:
        velocity = detail::solveUndampedFiberVelocity(*this, position);
        break;
    case MillardFormulation::ElasticDamped:
        velocity = detail::solveDampedFiberVelocity(*this, position);
        break;
    }
    detail::applyVelocityLevel(*this, in, position, velocity, out); // §6.4, with the clamp
    detail::calcForceLevel(*this, in, position, out);               // §7
}

double MillardMuscle::calcPotentialEnergy(double fiber_length_m, double path_length_m) const {
    const MillardMuscleParameters& p = m_parameters;
    const bool rigid = m_formulation == MillardFormulation::RigidTendon;
    const double l =
        rigid ? std::max(m_pennation.calcFiberLengthFromPath(path_length_m, p.tendon_slack_length),
                         m_minimum_fiber_length_m)
              : std::max(fiber_length_m, m_minimum_fiber_length_m);
    const detail::FiberGeometry g = detail::calcFiberGeometry(m_pennation, l, path_length_m);
    double energy_J = p.max_isometric_force * p.optimal_fiber_length *
                      m_fiber_force_length.calcIntegral(l / p.optimal_fiber_length);
    if (!rigid) {
        energy_J += p.max_isometric_force * p.tendon_slack_length *
                    m_tendon_force_length.calcIntegral(g.tendon_length_m / p.tendon_slack_length);
    }
    return energy_J;
}

} // namespace musclesim
