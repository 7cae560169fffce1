#include "musclesim/physics/thelen/ThelenForceVelocity.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/MuscleModel.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace musclesim {

namespace {

constexpr const char* kComponent = "Thelen2003Muscle";

/// The hyperbola's denominator b at `force` and its derivative db/dforce, of the branch the force
/// is on: concentric (shortening) up to a fal, eccentric above. The expressions are OpenSim's,
/// factor for factor, so that the doubles are its.
struct Denominator {
    double b;
    double db;
};
Denominator denominatorAt(const ThelenForceVelocityParameters& p, double afl, double force) {
    if (force <= afl) {
        return {afl + force / p.Af, 1.0 / p.Af};
    }
    return {((2.0 + 2.0 / p.Af) * (afl * p.Flen - force)) / (p.Flen - 1.0),
            ((2.0 + 2.0 / p.Af) * (-1.0)) / (p.Flen - 1.0)};
}

/// Where the line takes over: 0 below (the hyperbola at zero force), the threshold above.
double lineStart(const ThelenForceVelocityParameters& p, double afl, double force) {
    return force <= 0.0 ? 0.0 : p.fv_linear_extrap_threshold * (afl * p.Flen);
}

bool onTheHyperbola(const ThelenForceVelocityParameters& p, double afl, double force) {
    return force > 0.0 && force < afl * p.Flen * p.fv_linear_extrap_threshold;
}

} // namespace

ThelenForceVelocity::ThelenForceVelocity(const ThelenForceVelocityParameters& parameters)
    : m_p(parameters) {
    requireParameter(m_p.Af > 0.0 && std::isfinite(m_p.Af), kComponent, "Af", m_p.Af, "Af > 0");
    requireParameter(m_p.Flen > 1.0 && std::isfinite(m_p.Flen), kComponent, "Flen", m_p.Flen,
                     "Flen > 1");
    requireParameter(m_p.fv_linear_extrap_threshold > 1.0 / m_p.Flen &&
                         std::isfinite(m_p.fv_linear_extrap_threshold),
                     kComponent, "fv_linear_extrap_threshold", m_p.fv_linear_extrap_threshold,
                     "fv_linear_extrap_threshold > 1/Flen = " + formatNumber(1.0 / m_p.Flen));
}

double ThelenForceVelocity::calcNormalizedFiberVelocity(double a, double fal, double force) const {
    const double afl = a * fal;
    const double c = 0.25 + 0.75 * a;
    if (onTheHyperbola(m_p, afl, force)) {
        return c * (force - afl) / denominatorAt(m_p, afl, force).b;
    }
    const double start = lineStart(m_p, afl, force);
    const Denominator d = denominatorAt(m_p, afl, start);
    const double v0 = c * (start - afl) / d.b;
    const double slope = c * (1.0) / d.b - (c * (start - afl) / (d.b * d.b)) * d.db;
    return v0 + slope * (force - start);
}

double ThelenForceVelocity::calcDerivative(double a, double fal, double force) const {
    const double afl = a * fal;
    const double c = 0.25 + 0.75 * a;
    const double at = onTheHyperbola(m_p, afl, force) ? force : lineStart(m_p, afl, force);
    const Denominator d = denominatorAt(m_p, afl, at);
    return c / d.b - (c * (at - afl) / (d.b * d.b)) * d.db;
}

double ThelenForceVelocity::calcForceVelocityMultiplier(double a, double fal,
                                                        double normalized_fiber_velocity,
                                                        double tolerance,
                                                        int max_iterations) const {
    // OpenSim's loop as it is: the force is updated once more after the last error is
    // measured, and the multiplier is clipped at 0.
    double error = 1.0;
    double force = 1.0 * a * fal;
    for (int iteration = 0; std::abs(error) >= tolerance && iteration < max_iterations;
         ++iteration) {
        error = calcNormalizedFiberVelocity(a, fal, force) - normalized_fiber_velocity;
        const double slope = calcDerivative(a, fal, force);
        if (std::abs(slope) > kSignificantReal) {
            force = force - error / slope;
        }
    }
    if (!(std::abs(error) < tolerance)) {
        throw MuscleSolveError("Thelen2003Muscle: the force-velocity multiplier of normalized "
                               "fiber velocity " +
                               formatNumber(normalized_fiber_velocity) + " at activation " +
                               formatNumber(a) + " did not converge in " +
                               std::to_string(max_iterations) + " iterations");
    }
    return std::max(0.0, force / (a * fal));
}

} // namespace musclesim
