#include "musclesim/integrators/StepControl.h"

#include "musclesim/base/NumberText.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace musclesim::detail {

using namespace SimTK;

namespace {

// Simbody's step-size controller (docs/PHYSICS.md §10).
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.1;
constexpr double kMinShrink = 0.9;

} // namespace

double scaledMaxNorm(const Vector& error, const Vector& y) {
    const int n = error.size();
    const Real* e = error.getContiguousScalarData();
    const Real* yy = y.getContiguousScalarData();
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(e[i]) / std::max(1.0, std::abs(yy[i])));
    }
    return worst;
}

double acceptedStepGrowth(double norm, double accuracy, double exponent) {
    return norm > 0.0 ? std::min(kMaxGrowth, kSafety * std::pow(accuracy / norm, exponent))
                      : kMaxGrowth;
}

double rejectedStepShrink(double norm, double accuracy, double exponent) {
    return std::isfinite(norm)
               ? std::clamp(kSafety * std::pow(accuracy / norm, exponent), kMaxShrink, kMinShrink)
               : kMaxShrink;
}

ClippedStep clipStep(double t_s, double step_s, double t_stop_s) {
    ClippedStep step{step_s, t_s + step_s, false, false};
    if (t_s + step_s * (1.0 + kStepStretch) >= t_stop_s) {
        step.step_s = t_stop_s - t_s;
        step.end_time_s = t_stop_s;
        step.clipped = true;
    }
    // Both: a step whose end equals t_s, or one so small that t_s + h rounds to t_s.
    step.advances = step.end_time_s > t_s && t_s + step.step_s > t_s;
    return step;
}

void throwCannotAdvance(const char* integrator, double t_s, double step_s) {
    throw std::runtime_error(std::string("the ") + integrator +
                             " integrator cannot advance time at t = " + formatNumber(t_s) +
                             " s: the step size shrank to " + formatNumber(step_s) + " s");
}

} // namespace musclesim::detail
