#pragma once
// The pieces of Simbody's step-size control (docs/PHYSICS.md §10) that musclesim's integrators
// share, and where a step ends: for writing an integrator, not for calling one.

#include <Simbody.h>

namespace musclesim::detail {

/// The largest component of `error` scaled by max(1, |y_i|) (infinity norm); 0 for n = 0.
double scaledMaxNorm(const SimTK::Vector& error, const SimTK::Vector& y);

/// Simbody's controller: the factor by which to grow the step after an accepted step with
/// error norm `norm` (≤ accuracy), for a local error that scales as h^(1/exponent); below
/// kMinStepGrowth the step is kept.
double acceptedStepGrowth(double norm, double accuracy, double exponent);
/// The factor by which to shrink a rejected step (non-finite norm: the largest shrink).
double rejectedStepShrink(double norm, double accuracy, double exponent);
constexpr double kMinStepGrowth = 1.2;

/// A step this close (relative to its size) to the stop time is stretched onto it rather than
/// leaving a sliver step behind.
constexpr double kStepStretch = 1e-3;

/// The step an integrator takes from t_s with trial size step_s when it must not pass t_stop_s.
struct ClippedStep {
    double step_s;     ///< the step to take [s]
    double end_time_s; ///< where it ends [s]: exactly t_stop_s when clipped
    bool clipped;      ///< shortened or stretched onto t_stop_s (its size says nothing of accuracy)
    bool advances;     ///< false when the step no longer advances time (the caller throws)
};
/// A step that would pass t_stop_s, or end within kStepStretch of its size before it, ends at
/// t_stop_s. The end time is t_stop_s itself, not t_s + (t_stop_s − t_s), which can miss it by an
/// ulp.
ClippedStep clipStep(double t_s, double step_s, double t_stop_s);

/// Throws the "cannot advance time" error naming the integrator, the time and the step size.
[[noreturn]] void throwCannotAdvance(const char* integrator, double t_s, double step_s);

} // namespace musclesim::detail
