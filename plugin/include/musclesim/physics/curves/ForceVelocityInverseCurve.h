#pragma once
/** @file
Inverse of the Millard 2012 force-velocity curve, f_V^{-1}(f): normalized fiber velocity of the
force-velocity multiplier f (docs/PHYSICS.md §3.5). The same key points as ForceVelocityCurve
computed with the inverse's own end slopes, with x and y swapped; domain [0, f_E], straight lines
outside (slope 1 / end slope). The undamped equilibrium muscle solves fiber velocity with it.

It is the exact inverse of a ForceVelocityCurve only when both use the same end slopes; the muscle
always builds it with end slopes half the near-vmax slopes (forMuscle()), which matches the
undamped muscle's resolved force-velocity curve.
*/

#include "musclesim/physics/curves/ForceVelocityCurve.h"

namespace musclesim {

/// ṽ = f_V^{-1}(f) [normalized velocity] of the force-velocity multiplier. No integral.
class ForceVelocityInverseCurve : public SegmentedQuinticBezierCurve {
public:
    /// OpenSim's stand-alone ForceVelocityInverseCurve defaults: as ForceVelocityParameters but
    /// with end slopes concentric_slope_at_vmax = eccentric_slope_at_vmax = 0.1.
    static ForceVelocityParameters defaultParameters();
    /// The parameters the Millard muscle builds its inverse from (docs/PHYSICS.md §1.2 step 5):
    /// those of its force-velocity curve with each end slope half the near-vmax slope.
    static ForceVelocityParameters forMuscle(const ForceVelocityParameters& force_velocity);

    /// The curve with defaultParameters().
    ForceVelocityInverseCurve();
    /// Validates `parameters` (the end slopes must be strictly positive, so the inverse has finite
    /// extrapolation slopes); throws InvalidParameterError naming the first one out of range.
    explicit ForceVelocityInverseCurve(const ForceVelocityParameters& parameters);

    const ForceVelocityParameters& getParameters() const { return m_parameters; }

private:
    ForceVelocityParameters m_parameters;
};

} // namespace musclesim
