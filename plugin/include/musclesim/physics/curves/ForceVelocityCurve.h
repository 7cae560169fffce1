#pragma once
/** @file
Millard 2012 force-velocity curve f_V(ṽ): the factor by which fiber velocity scales active force,
of normalized fiber velocity ṽ = v / (l_o v_max) (v_max the maximum contraction velocity in optimal
fiber lengths per second; ṽ < 0 shortening). f_V(-1) = 0, f_V(0) = 1, f_V(1) = the eccentric
force multiplier; four quintic Bézier segments, straight lines outside [-1, 1] (docs/PHYSICS.md
§3.4).

Reference: Millard et al. (2013), doi:10.1115/1.4023390; OpenSim 4.5.2's ForceVelocityCurve.
*/

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

namespace musclesim {

/// Parameters of the force-velocity curve and of its inverse (OpenSim property names). Slopes are
/// in normalized force per normalized velocity.
struct ForceVelocityParameters {
    /// Slope at ṽ = -1; range [0, concentric_slope_near_vmax). Default 0 (the undamped muscle
    /// raises it to 0.5 concentric_slope_near_vmax, docs/PHYSICS.md §1.2).
    double concentric_slope_at_vmax = 0.0;
    /// Slope at ṽ = -0.9; range (concentric_slope_at_vmax, 1]. Default 0.25.
    double concentric_slope_near_vmax = 0.25;
    /// Slope at ṽ = 0; range > 1. Default 5.
    double isometric_slope = 5.0;
    /// Slope at ṽ = 1; range [0, max_eccentric_velocity_force_multiplier - 1). Default 0.
    double eccentric_slope_at_vmax = 0.0;
    /// Slope at ṽ = 0.9; range [eccentric_slope_at_vmax, max_eccentric_... - 1). Default 0.15.
    double eccentric_slope_near_vmax = 0.15;
    /// f_V(1) [normalized force]; range > 1. Default 1.4.
    double max_eccentric_velocity_force_multiplier = 1.4;
    /// Curviness of the shortening side, in [0, 1]. Default 0.6.
    double concentric_curviness = 0.6;
    /// Curviness of the lengthening side, in [0, 1]. Default 0.9.
    double eccentric_curviness = 0.9;
};

/// f_V(ṽ) [normalized force multiplier] of normalized fiber velocity. No integral.
class ForceVelocityCurve : public SegmentedQuinticBezierCurve {
public:
    /// The curve with OpenSim's defaults.
    ForceVelocityCurve();
    /// Validates `parameters`; throws InvalidParameterError naming the first one out of range.
    explicit ForceVelocityCurve(const ForceVelocityParameters& parameters);

    const ForceVelocityParameters& getParameters() const { return m_parameters; }

private:
    ForceVelocityParameters m_parameters;
};

} // namespace musclesim
