#pragma once

#include "musclesim/simulation/Simulation.h"

namespace musclesim {

/// What `accuracy` means: the same for every integrator. A run at accuracy a is meant to be at
/// least as close to the exact solution as Runge-Kutta-Merson (OpenSim's integrator) at the same
/// setting a, in fiber force and in elbow angle. Each integrator controls its own local error
/// estimate, and those estimates are not equally sharp: at the same tolerance the 3(2) pair's
/// global error falls more slowly than Merson's as the setting is tightened (the accuracy
/// study, benchmarks/accuracy_study_raw.md). So each integrator other than Merson is given
/// the tolerance
///
///     tolerance = max(floor, min(a, scale × a^exponent))
///
/// whose scale and exponent were fitted on a family of arms (light and heavy forearms, slow and
/// fast steps, damped, undamped and rigid tendons, pennated fibers) to make both errors, on every
/// arm at every setting 1e-3 … 1e-10, no larger than Merson's:
/// `python3 benchmarks/accuracy_calibration.py benchmarks/accuracy_study_raw.csv` prints them.
/// Measured after the fit (benchmarks/accuracy_study.md, the fit interpolates noisy error
/// curves): at most 1.2x Merson's error for bs23-rosw, 1.0x bs23, 1.1x rk-feldberg, 1.5x rk3.
/// CPodes has a floor: below 1e-13 it fails (the undamped arm at 5e-14, its error test lost in
/// round-off), so from settings of about 1.6e-9 down it runs at 1e-13 and may be less accurate
/// than Merson there (27x in angle at 1e-10); its error is not monotone in its tolerance either
/// (4.8x at 1e-3).
struct ToleranceCalibration {
    double scale;       ///< [-]
    double exponent;    ///< [-], ≥ 1: the tolerance tightens faster than the setting
    double floor = 0.0; ///< the smallest tolerance the integrator works at [-]
};

/// The calibration of `kind` ({1, 1} for Runge-Kutta-Merson, the reference; Automatic must be
/// resolved first).
ToleranceCalibration getToleranceCalibration(IntegratorKind kind);

/// Throws InvalidParameterError unless kMinAccuracy <= accuracy <= kMaxAccuracy (Simulation.h).
void requireCalibratedAccuracy(double accuracy);

/// The tolerance `kind` is given for the setting `accuracy`; Automatic is resolved. Throws
/// as requireCalibratedAccuracy.
double calcIntegratorTolerance(IntegratorKind kind, double accuracy);

/// The tolerance a run's integrator is given: calibrated, or the setting itself when
/// `options.calibrate_accuracy` is false.
double calcRunTolerance(const SimulationOptions& options);

/// Automatic's choice: bs23-rosw down to this setting, rk-merson's fourth order below it. On
/// study simulation 1, with its long settled stretch, bs23-rosw is the cheaper down to 1e-7 and
/// about even at 1e-8 (benchmarks/RESULTS.md); on the moving arms of benchmarks/accuracy_study.md
/// (4 s, mostly the step) the two cost about the same at 1e-7 and rk-merson is the cheaper from
/// 1e-8 on. Hence 1e-7, where neither family of arms pays more than the other's method would cost.
constexpr double kAutomaticTightestLowOrderAccuracy = 1e-7;

/// `kind` itself, or for Automatic bs23-rosw at accuracy >= kAutomaticTightestLowOrderAccuracy and
/// rk-merson below.
IntegratorKind resolveIntegrator(IntegratorKind kind, double accuracy);

} // namespace musclesim
