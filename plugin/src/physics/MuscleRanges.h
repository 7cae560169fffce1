#pragma once
// The physical ranges (base/PhysicalRange.h) of the properties every muscle model has, checked
// by each model's constructor. Internal to the physics library.

#include "musclesim/base/PhysicalRange.h"

namespace musclesim::detail {

/// Throws InvalidParameterError naming `muscle` and the property outside its range.
inline void requireMuscleQuantitiesWithinRanges(const char* muscle, double max_isometric_force_N,
                                                double tendon_slack_length_m,
                                                double max_contraction_velocity,
                                                double default_fiber_length_m) {
    requireWithin(kMuscleForceRange, muscle, "max_isometric_force", max_isometric_force_N);
    requireWithin(kMuscleLengthRange, muscle, "tendon_slack_length", tendon_slack_length_m);
    requireWithin(kContractionVelocityRange, muscle, "max_contraction_velocity",
                  max_contraction_velocity);
    requireWithin(kMuscleLengthRange, muscle, "default_fiber_length", default_fiber_length_m);
}

} // namespace musclesim::detail
