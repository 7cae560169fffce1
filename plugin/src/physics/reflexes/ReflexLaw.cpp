#include "musclesim/physics/reflexes/ReflexLaw.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {
const std::string kNoCoordinate;

/// A term that may be negative, or only its positive part (SCONE's allow_neg_*).
double term(double z, bool allow_negative) {
    return allow_negative ? z : std::max(0.0, z);
}

void requireFinite(double value, const char* component, const char* parameter) {
    requireParameter(std::isfinite(value), component, parameter, value, "finite");
}
} // namespace

const std::string& ReflexLaw::getCoordinate() const {
    return kNoCoordinate;
}

void setReflexInput(ReflexInputs& inputs, ReflexInput input, double value) {
    switch (input) {
    case ReflexInput::MtuLength:
        inputs.mtu_length_m = value;
        break;
    case ReflexInput::MtuLengtheningSpeed:
        inputs.mtu_lengthening_speed_mps = value;
        break;
    case ReflexInput::FiberLength:
        inputs.fiber_length_m = value;
        break;
    case ReflexInput::FiberVelocity:
        inputs.fiber_velocity_mps = value;
        break;
    case ReflexInput::TendonForce:
        inputs.tendon_force_N = value;
        break;
    case ReflexInput::TendonForceRate:
        inputs.tendon_force_rate_Nps = value;
        break;
    case ReflexInput::JointAngle:
        inputs.joint_angle_rad = value;
        break;
    case ReflexInput::JointSpeed:
        inputs.joint_speed_radps = value;
        break;
    }
}

ToyReflexLaw::ToyReflexLaw() : ToyReflexLaw(Parameters{}) {}

ToyReflexLaw::ToyReflexLaw(const Parameters& parameters) : m_gain(parameters.gain) {
    requireParameter(std::isfinite(m_gain) && m_gain >= 0.0, "ToyReflexController", "gain", m_gain,
                     "a finite gain >= 0");
}

double ToyReflexLaw::calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const {
    // OpenSim writes it as gain · ½(|v| + v) / v_max: the same for every v.
    return m_gain * std::max(0.0, inputs.mtu_lengthening_speed_mps) /
           (scales.optimal_fiber_length_m * scales.max_contraction_velocity);
}

bool ToyReflexLaw::readsInput(ReflexInput input) const {
    return input == ReflexInput::MtuLengtheningSpeed;
}

std::unique_ptr<ReflexLaw> ToyReflexLaw::clone() const {
    return std::make_unique<ToyReflexLaw>(*this);
}

std::string ToyReflexLaw::describe() const {
    return "ToyReflexController gain " + formatNumber(m_gain) +
           " (gain x musculotendon lengthening speed / (l_o v_max))";
}

StretchThresholdLaw::StretchThresholdLaw(const Parameters& p) : m_p(p) {
    const char* c = "stretch-threshold reflex";
    requireParameter(p.stretch_sign == 1.0 || p.stretch_sign == -1.0, c, "stretch_sign",
                     p.stretch_sign, "+1 or -1");
    requireParameter(std::isfinite(p.gain) && p.gain >= 0.0, c, "gain", p.gain, "finite, >= 0");
    requireFinite(p.threshold_rad, c, "threshold");
    requireParameter(std::isfinite(p.velocity_sensitivity_s) && p.velocity_sensitivity_s >= 0.0, c,
                     "mu", p.velocity_sensitivity_s, "finite, >= 0 s");
    if (p.coordinate.empty()) {
        throw InvalidParameterError(std::string(c) + ": names no coordinate");
    }
}

double StretchThresholdLaw::calcExcitation(const ReflexInputs& inputs, const MuscleScales&) const {
    const double stretch = m_p.stretch_sign * (inputs.joint_angle_rad - m_p.threshold_rad);
    const double stretch_speed = m_p.stretch_sign * inputs.joint_speed_radps;
    return m_p.gain * std::max(0.0, stretch + m_p.velocity_sensitivity_s * stretch_speed);
}

bool StretchThresholdLaw::readsInput(ReflexInput input) const {
    return input == ReflexInput::JointAngle ||
           (input == ReflexInput::JointSpeed && m_p.velocity_sensitivity_s != 0.0);
}

std::unique_ptr<ReflexLaw> StretchThresholdLaw::clone() const {
    return std::make_unique<StretchThresholdLaw>(*this);
}

std::string StretchThresholdLaw::describe() const {
    return "stretch-threshold (TSRT) reflex on " + m_p.coordinate + " stretched by " +
           (m_p.stretch_sign > 0 ? "increasing" : "decreasing") + " it: gain " +
           formatNumber(m_p.gain) + " per rad past lambda " + formatNumber(m_p.threshold_rad) +
           " rad, mu " + formatNumber(m_p.velocity_sensitivity_s) + " s";
}

MuscleReflexLaw::MuscleReflexLaw(const Parameters& p) : m_p(p) {
    const char* c = "muscle reflex";
    requireFinite(p.C0, c, "C0");
    requireFinite(p.KL, c, "KL");
    requireFinite(p.L0, c, "L0");
    requireFinite(p.KV, c, "KV");
    requireFinite(p.V0, c, "V0");
    requireFinite(p.KF, c, "KF");
    requireFinite(p.F0, c, "F0");
}

double MuscleReflexLaw::calcExcitation(const ReflexInputs& inputs,
                                       const MuscleScales& scales) const {
    const double L = inputs.fiber_length_m / scales.optimal_fiber_length_m;
    const double V = inputs.fiber_velocity_mps / scales.optimal_fiber_length_m;
    const double F = inputs.tendon_force_N / scales.max_isometric_force_N;
    return m_p.C0 + m_p.KL * term(L - m_p.L0, m_p.allow_neg_L) +
           m_p.KV * term(V - m_p.V0, m_p.allow_neg_V) + m_p.KF * term(F - m_p.F0, m_p.allow_neg_F);
}

bool MuscleReflexLaw::readsInput(ReflexInput input) const {
    return (input == ReflexInput::FiberLength && m_p.KL != 0.0) ||
           (input == ReflexInput::FiberVelocity && m_p.KV != 0.0) ||
           (input == ReflexInput::TendonForce && m_p.KF != 0.0);
}

std::unique_ptr<ReflexLaw> MuscleReflexLaw::clone() const {
    return std::make_unique<MuscleReflexLaw>(*this);
}

std::string MuscleReflexLaw::describe() const {
    return "muscle reflex C0 " + formatNumber(m_p.C0) + ", KL " + formatNumber(m_p.KL) + " (L0 " +
           formatNumber(m_p.L0) + "), KV " + formatNumber(m_p.KV) + " (V0 " + formatNumber(m_p.V0) +
           "), KF " + formatNumber(m_p.KF) + " (F0 " + formatNumber(m_p.F0) + ")";
}

ForceFeedbackLaw::ForceFeedbackLaw(const Parameters& p) : m_p(p) {
    const char* c = "force-feedback reflex";
    requireParameter(std::isfinite(p.force_gain) && p.force_gain >= 0.0, c, "force_gain",
                     p.force_gain, "finite, >= 0");
    requireFinite(p.force_threshold, c, "force_threshold");
    requireParameter(std::isfinite(p.rate_gain) && p.rate_gain >= 0.0, c, "rate_gain", p.rate_gain,
                     "finite, >= 0");
    requireFinite(p.rate_threshold_per_s, c, "rate_threshold");
    requireParameter(std::isfinite(p.switch_sharpness) && p.switch_sharpness > 0.0, c,
                     "switch_sharpness", p.switch_sharpness, "finite, > 0");
}

double ForceFeedbackLaw::calcExcitation(const ReflexInputs& inputs,
                                        const MuscleScales& scales) const {
    const auto smoothSwitch = [this](double z) {
        return 0.5 * std::tanh(m_p.switch_sharpness * z) + 0.5;
    };
    const double force = inputs.tendon_force_N / scales.max_isometric_force_N;
    const double rate = inputs.tendon_force_rate_Nps / scales.max_isometric_force_N;
    return m_p.force_gain * force * smoothSwitch(force - m_p.force_threshold) +
           m_p.rate_gain * rate * smoothSwitch(rate - m_p.rate_threshold_per_s);
}

bool ForceFeedbackLaw::readsInput(ReflexInput input) const {
    return (input == ReflexInput::TendonForce && m_p.force_gain != 0.0) ||
           (input == ReflexInput::TendonForceRate && m_p.rate_gain != 0.0);
}

std::unique_ptr<ReflexLaw> ForceFeedbackLaw::clone() const {
    return std::make_unique<ForceFeedbackLaw>(*this);
}

std::string ForceFeedbackLaw::describe() const {
    return "force feedback (Falisse 2018): force gain " + formatNumber(m_p.force_gain) + " above " +
           formatNumber(m_p.force_threshold) + " F_o, rate gain " + formatNumber(m_p.rate_gain) +
           " above " + formatNumber(m_p.rate_threshold_per_s) + " F_o/s, switch sharpness " +
           formatNumber(m_p.switch_sharpness);
}

SpindleTendonOrganLaw::SpindleTendonOrganLaw(const Parameters& p) : m_p(p) {
    const char* c = "spindle and tendon-organ reflex";
    requireParameter(std::isfinite(p.velocity_gain) && p.velocity_gain >= 0.0, c, "velocity_gain",
                     p.velocity_gain, "finite, >= 0");
    requireParameter(std::isfinite(p.velocity_exponent) && p.velocity_exponent > 0.0 &&
                         p.velocity_exponent <= 1.0,
                     c, "velocity_exponent", p.velocity_exponent, "0 < velocity_exponent <= 1");
    requireParameter(std::isfinite(p.length_gain) && p.length_gain >= 0.0, c, "length_gain",
                     p.length_gain, "finite, >= 0");
    requireFinite(p.length_threshold, c, "length_threshold");
    requireParameter(std::isfinite(p.force_gain) && p.force_gain >= 0.0, c, "force_gain",
                     p.force_gain, "finite, >= 0");
    requireParameter(std::isfinite(p.force_threshold) && p.force_threshold >= 0.0, c,
                     "force_threshold", p.force_threshold, "finite, >= 0");
}

double SpindleTendonOrganLaw::calcExcitation(const ReflexInputs& inputs,
                                             const MuscleScales& scales) const {
    const double l_o = scales.optimal_fiber_length_m;
    const double speed = inputs.fiber_velocity_mps / (l_o * scales.max_contraction_velocity);
    const double length = inputs.fiber_length_m / l_o;
    const double force = inputs.tendon_force_N / scales.max_isometric_force_N;
    const double spindle =
        m_p.velocity_gain * std::pow(std::max(0.0, speed), m_p.velocity_exponent) +
        m_p.length_gain * std::max(0.0, length - m_p.length_threshold);
    const double inhibition = m_p.force_gain * std::max(0.0, force - m_p.force_threshold);
    return std::clamp(spindle - inhibition, 0.0, 1.0);
}

bool SpindleTendonOrganLaw::readsInput(ReflexInput input) const {
    return (input == ReflexInput::FiberVelocity && m_p.velocity_gain != 0.0) ||
           (input == ReflexInput::FiberLength && m_p.length_gain != 0.0) ||
           (input == ReflexInput::TendonForce && m_p.force_gain != 0.0);
}

std::unique_ptr<ReflexLaw> SpindleTendonOrganLaw::clone() const {
    return std::make_unique<SpindleTendonOrganLaw>(*this);
}

std::string SpindleTendonOrganLaw::describe() const {
    return "spindle (velocity gain " + formatNumber(m_p.velocity_gain) + ", exponent " +
           formatNumber(m_p.velocity_exponent) + "; length gain " + formatNumber(m_p.length_gain) +
           " above " + formatNumber(m_p.length_threshold) +
           ") with tendon-organ inhibition (gain " + formatNumber(m_p.force_gain) + " above " +
           formatNumber(m_p.force_threshold) + "), our Hidler-Schmit-like reconstruction";
}

} // namespace musclesim
