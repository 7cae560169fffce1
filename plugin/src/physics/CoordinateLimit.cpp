#include "musclesim/physics/CoordinateLimit.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>

namespace musclesim {

namespace {

constexpr double kRadiansPerDegree = M_PI / 180.0;

/// Gauss-Legendre nodes and weights on [-1, 1], for the energy integral (5 points: exact for the
/// degree-7 polynomial the quintic step times a line is on each transition).
constexpr double kGaussNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
constexpr double kGaussWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                     0.4786286704993665, 0.2369268850561891};

} // namespace

CoordinateLimit::CoordinateLimit(const std::string& name,
                                 const CoordinateLimitParameters& parameters)
    : m_parameters(parameters),
      m_upper_step({parameters.upper_limit * kRadiansPerDegree,
                    (parameters.upper_limit + parameters.transition) * kRadiansPerDegree, 0.0,
                    1.0}),
      m_lower_step({(parameters.lower_limit - parameters.transition) * kRadiansPerDegree,
                    parameters.lower_limit * kRadiansPerDegree, 1.0, 0.0}) {
    const CoordinateLimitParameters& p = m_parameters;
    const std::string component = "CoordinateLimitForce '" + name + "'";
    const char* c = component.c_str();
    requireParameter(p.upper_stiffness >= 0.0 && std::isfinite(p.upper_stiffness), c,
                     "upper_stiffness", p.upper_stiffness, ">= 0 N·m/degree");
    requireParameter(p.lower_stiffness >= 0.0 && std::isfinite(p.lower_stiffness), c,
                     "lower_stiffness", p.lower_stiffness, ">= 0 N·m/degree");
    requireParameter(std::isfinite(p.upper_limit), c, "upper_limit", p.upper_limit,
                     "a finite angle in degrees");
    requireParameter(std::isfinite(p.lower_limit) && p.lower_limit <= p.upper_limit, c,
                     "lower_limit", p.lower_limit,
                     "a finite angle in degrees <= upper_limit = " + formatNumber(p.upper_limit));
    requireParameter(p.damping >= 0.0 && std::isfinite(p.damping), c, "damping", p.damping,
                     ">= 0 N·m/(degree/s)");
    requireParameter(p.transition > 0.0 && std::isfinite(p.transition), c, "transition",
                     p.transition, "> 0 degrees");
    // Per degree -> per radian (q enters in radians).
    m_upper_stiffness = p.upper_stiffness / kRadiansPerDegree;
    m_lower_stiffness = p.lower_stiffness / kRadiansPerDegree;
    m_damping = p.damping / kRadiansPerDegree;
    m_upper_limit_rad = p.upper_limit * kRadiansPerDegree;
    m_lower_limit_rad = p.lower_limit * kRadiansPerDegree;
}

double CoordinateLimit::calcTorque(double q, double qdot) const {
    const double up = m_upper_step.calcValue(q);
    const double low = m_lower_step.calcValue(q);
    const double spring = -m_upper_stiffness * up * (q - m_upper_limit_rad) +
                          m_lower_stiffness * low * (m_lower_limit_rad - q);
    return spring - m_damping * (up + low) * qdot;
}

double CoordinateLimit::calcPotentialEnergy(double q) const {
    // E(q) = ∫ from the nearer limit to q of −τ_spring. Within a transition the step is a
    // quintic, exactly integrated by 5-point Gauss-Legendre; beyond it the spring is linear.
    auto integrate = [&](double from, double to, double stiffness, double limit,
                         const StepExcitation& step) {
        if (!(to > from)) {
            return 0.0;
        }
        const double half = 0.5 * (to - from), middle = 0.5 * (to + from);
        double sum = 0.0;
        for (int k = 0; k < 5; ++k) {
            const double x = middle + half * kGaussNodes[k];
            sum += kGaussWeights[k] * stiffness * step.calcValue(x) * std::abs(x - limit);
        }
        return half * sum;
    };
    const double w = m_parameters.transition * kRadiansPerDegree;
    if (q > m_upper_limit_rad) {
        const double end = std::min(q, m_upper_limit_rad + w);
        double energy =
            integrate(m_upper_limit_rad, end, m_upper_stiffness, m_upper_limit_rad, m_upper_step);
        if (q > end) { // full stiffness beyond the transition
            const double a = end - m_upper_limit_rad, b = q - m_upper_limit_rad;
            energy += 0.5 * m_upper_stiffness * (b * b - a * a);
        }
        return energy;
    }
    if (q < m_lower_limit_rad) {
        const double start = std::max(q, m_lower_limit_rad - w);
        double energy =
            integrate(start, m_lower_limit_rad, m_lower_stiffness, m_lower_limit_rad, m_lower_step);
        if (q < start) {
            const double a = m_lower_limit_rad - start, b = m_lower_limit_rad - q;
            energy += 0.5 * m_lower_stiffness * (b * b - a * a);
        }
        return energy;
    }
    return 0.0;
}

} // namespace musclesim
