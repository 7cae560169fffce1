#include "musclesim/physics/curves/ForceVelocityCurve.h"

#include "ForceVelocityKnots.h"
#include "musclesim/base/ParameterError.h"

namespace musclesim {

namespace {
constexpr const char* kName = "ForceVelocityCurve";

SegmentedQuinticBezierCurve build(const ForceVelocityParameters& p) {
    detail::validateForceVelocityShape(kName, p);
    const double eccentric_limit = p.max_eccentric_velocity_force_multiplier - 1.0;
    requireParameter(p.concentric_slope_at_vmax >= 0.0 && p.concentric_slope_at_vmax < 1.0, kName,
                     "concentric_slope_at_vmax", p.concentric_slope_at_vmax,
                     "0 <= concentric_slope_at_vmax < 1");
    requireParameter(p.concentric_slope_near_vmax > p.concentric_slope_at_vmax &&
                         p.concentric_slope_near_vmax <= 1.0,
                     kName, "concentric_slope_near_vmax", p.concentric_slope_near_vmax,
                     "concentric_slope_at_vmax = " + formatNumber(p.concentric_slope_at_vmax) +
                         " < concentric_slope_near_vmax <= 1");
    requireParameter(
        p.eccentric_slope_at_vmax >= 0.0 && p.eccentric_slope_at_vmax < eccentric_limit, kName,
        "eccentric_slope_at_vmax", p.eccentric_slope_at_vmax,
        "0 <= eccentric_slope_at_vmax < max_eccentric_velocity_force_multiplier - 1 = " +
            formatNumber(eccentric_limit));
    return detail::makeCornerCurve(kName, detail::forceVelocityKnots(p),
                                   detail::forceVelocityCorners(p), false);
}
} // namespace

ForceVelocityCurve::ForceVelocityCurve() : ForceVelocityCurve(ForceVelocityParameters{}) {}

ForceVelocityCurve::ForceVelocityCurve(const ForceVelocityParameters& parameters)
    : SegmentedQuinticBezierCurve(build(parameters)), m_parameters(parameters) {}

} // namespace musclesim
