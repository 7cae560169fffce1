#pragma once
// The key points shared by the force-velocity curve and its inverse (docs/PHYSICS.md §3.4-§3.5).
// Internal to the library.

#include "CurveCorner.h"
#include "musclesim/physics/curves/ForceVelocityCurve.h"

#include <vector>

namespace musclesim::detail {

/// Validates what both curves require alike: f_E, the isometric slope, the curvinesses and the
/// eccentric near-vmax slope (curve_name names the curve in messages).
void validateForceVelocityShape(const char* curve_name, const ForceVelocityParameters& p);

/// The five knots (-1, 0), (-0.9, y_NC), (0, 1), (0.9, y_NE), (1, f_E) with their slopes.
std::vector<CurveKnot> forceVelocityKnots(const ForceVelocityParameters& p);

/// The corner parameters of the four segments: concentric, concentric, eccentric, eccentric.
std::vector<double> forceVelocityCorners(const ForceVelocityParameters& p);

} // namespace musclesim::detail
