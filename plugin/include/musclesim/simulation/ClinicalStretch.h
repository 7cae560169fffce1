#pragma once
/** @file
The virtual clinical stretch test (docs/CLINICAL_TESTS.md): a motor moves a relaxed joint
through a constant-velocity ramp-and-hold (physics/motions/PrescribedAngle.h) at several speeds,
once with the model's reflexes removed (passive) and once with them, and the test reports what a
clinic measures: the torque the motor needs, the reflex's part of it, the angle at which the
reflex starts (the "catch"), and how those change with speed.

Choices, where the clinical protocols leave it open (written here so the numbers can be read):
- The arm moves in a horizontal plane (gravity off) unless asked otherwise, as the robots of
  McPherson et al. 2018 and SpasticMyoElbow do; the muscles are relaxed (excitation 0, and
  activation starting at its steady state a_min rather than the file's default_activation) unless
  asked to keep the model's excitations.
- Resistance torque = the motor's torque in the direction of the stretch [N·m]: what the limb
  resists with (muscles, inertia, a coordinate limit, gravity if kept). Reflex torque = resistance
  with reflexes − resistance without, row by row (both runs sample the same times and step alike:
  the passive run uses the reflex run's step cap, so a reflex that never fires gives a difference
  of exactly zero).
- Onset: the first time the summed reflex excitation (every reflex of every muscle) exceeds
  `onset_threshold`, as an EMG threshold marks it; the time is interpolated linearly between
  samples (from the two samples after it when the one before is still at zero, so a law's kink
  inside the interval costs nothing) and the angle is the imposed angle at that time.
- Plateau torque: the mean reflex torque over the second half of the constant-speed stretch
  (where Hidler and Schmit's force plateau is read); peak torque: the largest reflex torque of the
  trial.
- Regression (Levin and Feldman's method, A6.1): onset angle against stretch speed over the trials
  whose onset falls in the constant-speed stretch, by least squares (and what the reflexes sensed
  then, up to the model's longest reflex delay earlier, too: a reflex that still senses the first
  corner's lower speed starts later than the law's line). Its intercept is the tonic
  stretch reflex threshold (TSRT, the angle a slow stretch starts the reflex at) and its slope, in
  seconds, the clinic's μ, positive when the reflex starts earlier in the stretch at higher speed.
  With a TSRT law u = g·max(0, s(q − λ) + μ·s·q̇) delayed by d, stretched at speed V in its
  direction s, the onset angle is q_on = λ + s·thr/g − s·(μ − d)·V: the regression returns λ
  shifted by the threshold's thr/g, and a slope of μ − d (the joint moves on for d after the
  sensed angle crossed).
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/simulation/ClinicalTestDefaults.h"
#include "musclesim/simulation/Simulation.h"

#include <functional>
#include <string>
#include <vector>

namespace musclesim {

struct ClinicalStretchOptions {
    /// The coordinate the motor moves; "" for the model's only unlocked one.
    std::string coordinate;
    /// The angle held first [rad] (flexed, for the elbow).
    double from_rad = ClinicalStretchDefaults::from_deg * M_PI / 180.0;
    /// The angle held last [rad] (extended).
    double to_rad = ClinicalStretchDefaults::to_deg * M_PI / 180.0;
    /// The stretch speeds [rad/s], each > 0.
    std::vector<double> speeds_radps = [] {
        std::vector<double> speeds;
        for (double speed_degps : ClinicalStretchDefaults::speeds_degps) {
            speeds.push_back(speed_degps * M_PI / 180.0);
        }
        return speeds;
    }();
    double hold_before_s = ClinicalStretchDefaults::hold_before_s; ///< at `from_rad` first, >= 0
    double hold_after_s = ClinicalStretchDefaults::hold_after_s;   ///< at `to_rad` after, >= 0
    double corner_s = ClinicalStretchDefaults::corner_s; ///< each smooth corner of the ramp, > 0
    bool keep_gravity = false; ///< false: the arm moves in a horizontal plane
    /// false: every muscle relaxed (prescribed excitation 0, reflexes on top); true: each keeps
    /// the model's own excitation (a background contraction).
    bool keep_excitations = false;
    /// Summed reflex excitation that marks the onset [normalized excitation], > 0.
    double onset_threshold = ClinicalStretchDefaults::onset_threshold;
    /// Integrator, accuracy and sampling (t_end is set per speed; equilibrate as given).
    SimulationOptions simulation;
    /// Called before each run with (trial index, number of trials, "passive" or "reflex").
    std::function<void(std::size_t, std::size_t, const char*)> progress;
};

struct StretchTrial {
    double speed_radps = 0.0;
    double constant_speed_start_s = 0.0, constant_speed_end_s = 0.0, move_end_s = 0.0;
    SimulationResult passive;                  ///< the model's reflexes removed
    SimulationResult reflex;                   ///< with them
    std::vector<double> passive_resistance_Nm; ///< per row of the runs
    std::vector<double> reflex_resistance_Nm;
    std::vector<double> reflex_torque_Nm; ///< reflex_resistance − passive_resistance
    /// Every reflex's excitation summed, per row [normalized excitation].
    std::vector<double> reflex_excitation;
    bool has_onset = false;
    double onset_time_s = NAN, onset_angle_rad = NAN;
    /// The onset, and what the reflexes sensed then, in the constant-speed stretch: used by the
    /// regression.
    bool onset_in_constant_speed = false;
    double peak_reflex_torque_Nm = 0.0, peak_reflex_torque_angle_rad = NAN;
    double plateau_reflex_torque_Nm = 0.0; ///< mean over the constant-speed stretch's 2nd half
    /// The largest resistance over the constant-speed stretch (the corners' inertial torque
    /// left out), with the reflexes and without.
    double peak_resistance_Nm = 0.0;
    double peak_passive_resistance_Nm = 0.0;
};

struct OnsetRegression {
    int num_trials = 0;         ///< trials used (onset in the constant-speed stretch)
    double intercept_rad = NAN; ///< the TSRT estimate (onset angle at zero speed)
    double slope_s = NAN;       ///< the clinic's μ estimate (delay included)
    /// The fitted line's d(onset angle)/d(speed) in the coordinate's own sense [s]: −slope_s
    /// for a stretch that decreases the angle (onset angle = intercept + this · speed).
    double angle_per_speed_s = NAN;
    double r_squared = NAN;
};

struct ClinicalStretchResult {
    std::string coordinate;
    std::string joint; ///< its joint, for column names ("elbow")
    std::vector<StretchTrial> trials;
    OnsetRegression regression; ///< needs two trials with onsets in the constant-speed stretch
    bool completed() const;     ///< every run reached its end
};

/// Throws what runClinicalStretch throws for bad options or coordinate, without running anything
/// (so a command can refuse its input before it writes anything).
void checkClinicalStretch(const ModelSpec& model, const ClinicalStretchOptions& options);

/// Runs the test on `model` (its reflexes as given; they may read any coordinate). Throws
/// InvalidParameterError / InvalidModelError naming the option for bad input (an unknown or
/// locked coordinate, a speed of zero, a move too short for its corners, a threshold <= 0, a
/// reflex delay longer than a run); a run that stops early is reported in its result.
ClinicalStretchResult runClinicalStretch(const ModelSpec& model,
                                         const ClinicalStretchOptions& options);

} // namespace musclesim
