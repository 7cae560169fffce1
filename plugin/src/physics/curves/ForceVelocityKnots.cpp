#include "ForceVelocityKnots.h"

#include "musclesim/base/ParameterError.h"

namespace musclesim::detail {

void validateForceVelocityShape(const char* name, const ForceVelocityParameters& p) {
    requireParameter(p.max_eccentric_velocity_force_multiplier > 1.0, name,
                     "max_eccentric_velocity_force_multiplier",
                     p.max_eccentric_velocity_force_multiplier,
                     "max_eccentric_velocity_force_multiplier > 1");
    requireParameter(p.isometric_slope > 1.0, name, "isometric_slope", p.isometric_slope,
                     "isometric_slope > 1");
    requireParameter(p.concentric_curviness >= 0.0 && p.concentric_curviness <= 1.0, name,
                     "concentric_curviness", p.concentric_curviness,
                     "0 <= concentric_curviness <= 1");
    requireParameter(p.eccentric_curviness >= 0.0 && p.eccentric_curviness <= 1.0, name,
                     "eccentric_curviness", p.eccentric_curviness, "0 <= eccentric_curviness <= 1");
    const double eccentric_limit = p.max_eccentric_velocity_force_multiplier - 1.0;
    requireParameter(p.eccentric_slope_near_vmax >= p.eccentric_slope_at_vmax &&
                         p.eccentric_slope_near_vmax < eccentric_limit,
                     name, "eccentric_slope_near_vmax", p.eccentric_slope_near_vmax,
                     "eccentric_slope_at_vmax = " + formatNumber(p.eccentric_slope_at_vmax) +
                         " <= eccentric_slope_near_vmax < max_eccentric_velocity_force_multiplier "
                         "- 1 = " +
                         formatNumber(eccentric_limit));
}

std::vector<CurveKnot> forceVelocityKnots(const ForceVelocityParameters& p) {
    const double x_c = -1.0, y_c = 0.0, x_nc = -0.9;
    const double x_e = 1.0, y_e = p.max_eccentric_velocity_force_multiplier, x_ne = 0.9;
    const double y_nc = y_c + 0.5 * p.concentric_slope_near_vmax * (x_nc - x_c) +
                        0.5 * p.concentric_slope_at_vmax * (x_nc - x_c);
    const double y_ne = y_e + 0.5 * p.eccentric_slope_near_vmax * (x_ne - x_e) +
                        0.5 * p.eccentric_slope_at_vmax * (x_ne - x_e);
    return {{x_c, y_c, p.concentric_slope_at_vmax},
            {x_nc, y_nc, p.concentric_slope_near_vmax},
            {0.0, 1.0, p.isometric_slope},
            {x_ne, y_ne, p.eccentric_slope_near_vmax},
            {x_e, y_e, p.eccentric_slope_at_vmax}};
}

std::vector<double> forceVelocityCorners(const ForceVelocityParameters& p) {
    const double concentric = cornerParameterFromCurviness(p.concentric_curviness);
    const double eccentric = cornerParameterFromCurviness(p.eccentric_curviness);
    return {concentric, concentric, eccentric, eccentric};
}

} // namespace musclesim::detail
