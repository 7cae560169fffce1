#include "musclesim/simulation/AccuracyCalibration.h"

#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

ToleranceCalibration getToleranceCalibration(IntegratorKind kind) {
    // Fitted by benchmarks/accuracy_calibration.py on benchmarks/accuracy_study_raw.csv (every
    // integrator run at tolerance = setting, 1e-3 ... 1e-12, on the family of arms).
    switch (kind) {
    case IntegratorKind::RungeKuttaMerson:
        return {1.0, 1.0};
    case IntegratorKind::RungeKuttaFeldberg:
        return {0.00777, 1.00};
    case IntegratorKind::RungeKutta3:
        return {0.779, 1.12};
    case IntegratorKind::CPodes:
        return {0.2077, 1.40, 1e-13};
    case IntegratorKind::BogackiShampine:
        return {2.265, 1.41};
    case IntegratorKind::BogackiShampineRosenbrock:
        return {1.267, 1.38};
    case IntegratorKind::Automatic:
        break;
    }
    return {1.0, 1.0};
}

IntegratorKind resolveIntegrator(IntegratorKind kind, double accuracy) {
    if (kind != IntegratorKind::Automatic) {
        return kind;
    }
    return accuracy >= kAutomaticTightestLowOrderAccuracy
               ? IntegratorKind::BogackiShampineRosenbrock
               : IntegratorKind::RungeKuttaMerson;
}

void requireCalibratedAccuracy(double accuracy) {
    requireParameter(accuracy >= kMinAccuracy && accuracy <= kMaxAccuracy, "simulation", "accuracy",
                     accuracy,
                     formatNumber(kMinAccuracy) + " to " + formatNumber(kMaxAccuracy) +
                         " (the settings the accuracy study calibrates)");
}

double calcIntegratorTolerance(IntegratorKind kind, double accuracy) {
    requireCalibratedAccuracy(accuracy);
    const ToleranceCalibration c = getToleranceCalibration(resolveIntegrator(kind, accuracy));
    return std::min(accuracy, std::max(c.floor, c.scale * std::pow(accuracy, c.exponent)));
}

double calcRunTolerance(const SimulationOptions& options) {
    return options.calibrate_accuracy
               ? calcIntegratorTolerance(options.integrator, options.accuracy)
               : options.accuracy;
}

} // namespace musclesim
