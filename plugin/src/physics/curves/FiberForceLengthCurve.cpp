#include "musclesim/physics/curves/FiberForceLengthCurve.h"

#include "CurveCorner.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>

namespace musclesim {

namespace {
constexpr const char* kName = "FiberForceLengthCurve";

/// The optional trio as used: given, or derived as OpenSim derives it.
struct InUse {
    double stiffness_at_one_norm_force;
    double stiffness_at_low_force;
    double curviness;
};

InUse resolve(const FiberForceLengthParameters& p) {
    requireAllOrNone(kName, {{"stiffness_at_one_norm_force", &p.stiffness_at_one_norm_force},
                             {"stiffness_at_low_force", &p.stiffness_at_low_force},
                             {"curviness", &p.curviness}});
    requireParameter(p.strain_at_one_norm_force > p.strain_at_zero_force, kName,
                     "strain_at_one_norm_force", p.strain_at_one_norm_force,
                     "strain_at_one_norm_force > strain_at_zero_force = " +
                         formatNumber(p.strain_at_zero_force));
    const double span = p.strain_at_one_norm_force - p.strain_at_zero_force;
    const InUse in_use{p.stiffness_at_one_norm_force.value_or(2.0 / span),
                       p.stiffness_at_low_force.value_or(0.2), p.curviness.value_or(0.75)};
    requireParameter(in_use.stiffness_at_one_norm_force > 1.0 / span, kName,
                     "stiffness_at_one_norm_force", in_use.stiffness_at_one_norm_force,
                     "stiffness_at_one_norm_force > 1 / (strain_at_one_norm_force - "
                     "strain_at_zero_force) = " +
                         formatNumber(1.0 / span));
    requireParameter(in_use.stiffness_at_low_force > 0.0 &&
                         in_use.stiffness_at_low_force < 1.0 / span,
                     kName, "stiffness_at_low_force", in_use.stiffness_at_low_force,
                     "0 < stiffness_at_low_force < 1 / (strain_at_one_norm_force - "
                     "strain_at_zero_force) = " +
                         formatNumber(1.0 / span));
    requireParameter(in_use.curviness >= 0.0 && in_use.curviness <= 1.0, kName, "curviness",
                     in_use.curviness, "0 <= curviness <= 1");
    return in_use;
}

SegmentedQuinticBezierCurve build(const FiberForceLengthParameters& p) {
    const InUse in_use = resolve(p);
    const double x_zero = 1.0 + p.strain_at_zero_force;
    const double x_iso = 1.0 + p.strain_at_one_norm_force;
    const double k_iso = in_use.stiffness_at_one_norm_force;
    const double k_low = in_use.stiffness_at_low_force;
    const double delta = std::min(0.1 / k_iso, 0.1 * (x_iso - x_zero));
    const double x_low = x_zero + delta;
    const double x_foot = x_zero + 0.5 * (x_low - x_zero);
    const double y_low = k_low * (x_low - x_foot);
    const double corner = detail::cornerParameterFromCurviness(in_use.curviness);
    return detail::makeCornerCurve(kName,
                                   {{x_zero, 0.0, 0.0}, {x_low, y_low, k_low}, {x_iso, 1.0, k_iso}},
                                   {corner, corner}, true);
}
} // namespace

FiberForceLengthCurve::FiberForceLengthCurve()
    : FiberForceLengthCurve(FiberForceLengthParameters{}) {}

FiberForceLengthCurve::FiberForceLengthCurve(const FiberForceLengthParameters& parameters)
    : SegmentedQuinticBezierCurve(build(parameters)), m_parameters(parameters) {
    const InUse in_use = resolve(parameters);
    m_stiffness_at_one_norm_force = in_use.stiffness_at_one_norm_force;
    m_stiffness_at_low_force = in_use.stiffness_at_low_force;
    m_curviness = in_use.curviness;
}

} // namespace musclesim
