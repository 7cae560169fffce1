#pragma once
/** @file
The clinical tests' settings as a clinic states them, in degrees and seconds: the defaults of the
library's ClinicalStretchOptions and PendulumDropOptions, of `musclesim stretch` and `musclesim
pendulum`, and of Python's stretch_test and pendulum_test, stated once here.
*/

#include <array>

namespace musclesim {

/// The stretch test (ClinicalStretch.h): the relaxed elbow moved from 120° to 20° at seven
/// speeds spanning clinical practice, as instrumented stretch protocols do.
struct ClinicalStretchDefaults {
    static constexpr double from_deg = 120.0;
    static constexpr double to_deg = 20.0;
    static constexpr std::array<double, 7> speeds_degps = {15.0,  30.0,  60.0, 90.0,
                                                           120.0, 180.0, 240.0};
    static constexpr double hold_before_s = 0.5;
    static constexpr double hold_after_s = 1.0;
    static constexpr double corner_s = 0.05;
    /// Summed reflex excitation that marks the onset [normalized excitation].
    static constexpr double onset_threshold = 0.01;
};

/// The pendulum (drop) test (PendulumDrop.h).
struct PendulumDropDefaults {
    static constexpr double duration_s = 5.0;
    static constexpr double swing_threshold_deg = 2.0;
};

/// The sampling interval of both tests' outputs in the app and in Python [s]: finer than a run's
/// default 10 ms, so a 240 °/s stretch is sampled every 1.2°.
inline constexpr double kClinicalTestOutputInterval_s = 0.005;

} // namespace musclesim
