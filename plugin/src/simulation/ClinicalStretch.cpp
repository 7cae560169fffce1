#include "musclesim/simulation/ClinicalStretch.h"

#include "ReflexesOffAndOn.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {

constexpr const char* kComponent = "stretch test";
constexpr double kDegreesPerRadian = 180.0 / M_PI;

/// An angle or speed in degrees for a message, rounded to 12 digits so that 120° given in radians
/// reads 120, not 119.99999999999999.
double inDegrees(double radians) {
    const double degrees = radians * kDegreesPerRadian;
    return parseNumber(formatNumber(degrees, 12)).value_or(degrees); // subnormal: as it is
}

/// The motor's ramp and hold at `speed_radps`: from, to, the first hold and the corners as the
/// options give them.
RampAndHoldParameters rampAt(const ClinicalStretchOptions& options, double speed_radps) {
    RampAndHoldParameters ramp;
    ramp.from_rad = options.from_rad;
    ramp.to_rad = options.to_rad;
    ramp.speed_radps = speed_radps;
    ramp.start_s = options.hold_before_s;
    ramp.corner_s = options.corner_s;
    return ramp;
}

void validateOptions(const ClinicalStretchOptions& options) {
    if (options.speeds_radps.empty()) {
        throw InvalidParameterError(std::string(kComponent) + ": no stretch speed given");
    }
    requireParameter(std::isfinite(options.from_rad), kComponent, "from [deg]",
                     inDegrees(options.from_rad), "finite");
    requireParameter(std::isfinite(options.to_rad) && options.to_rad != options.from_rad,
                     kComponent, "to [deg]", inDegrees(options.to_rad),
                     "finite and != from = " + formatNumber(inDegrees(options.from_rad)));
    requireParameter(std::isfinite(options.corner_s) && options.corner_s > 0.0, kComponent,
                     "corner [s]", options.corner_s, "> 0");
    const double distance_rad = std::abs(options.to_rad - options.from_rad);
    for (double speed : options.speeds_radps) {
        requireParameter(std::isfinite(speed) && speed > 0.0, kComponent, "speed [deg/s]",
                         inDegrees(speed), "> 0 (a speed of zero never stretches)");
        // The two corners cover V·t_c of the move.
        requireParameter(speed * options.corner_s <= distance_rad, kComponent, "speed [deg/s]",
                         inDegrees(speed),
                         "<= " + formatNumber(inDegrees(distance_rad / options.corner_s)) +
                             " (the move's " + formatNumber(inDegrees(distance_rad)) +
                             " deg over corners of " + formatNumber(options.corner_s) +
                             " s each: a faster move has no constant-speed part)");
    }
    requireParameter(std::isfinite(options.hold_before_s) && options.hold_before_s >= 0.0,
                     kComponent, "hold_before [s]", options.hold_before_s, ">= 0");
    requireParameter(std::isfinite(options.hold_after_s) && options.hold_after_s >= 0.0, kComponent,
                     "hold_after [s]", options.hold_after_s, ">= 0");
    requireParameter(std::isfinite(options.onset_threshold) && options.onset_threshold > 0.0,
                     kComponent, "onset_threshold", options.onset_threshold,
                     "> 0 (a normalized excitation)");
    // Each speed's runs within the run limits (rows), refused before the first run starts.
    for (double speed : options.speeds_radps) {
        SimulationOptions simulation = options.simulation;
        simulation.t_end_s =
            RampAndHold(rampAt(options, speed)).getMoveEnd() + options.hold_after_s;
        try {
            checkSimulationOptions(simulation);
        } catch (const InvalidParameterError& e) {
            throw InvalidParameterError(
                std::string(kComponent) + ": the run at speed " + formatNumber(inDegrees(speed)) +
                " deg/s lasts " + formatNumber(simulation.t_end_s) + " s (hold_before " +
                formatNumber(options.hold_before_s) + " s, the move, hold_after " +
                formatNumber(options.hold_after_s) + " s): " + e.what());
        }
    }
}

/// Linear interpolation of `values` (one per row of `times`) at `t_s` within the rows.
double interpolate(const std::vector<double>& times, const std::vector<double>& values,
                   double t_s) {
    const auto after = std::lower_bound(times.begin(), times.end(), t_s);
    if (after == times.begin()) {
        return values.front();
    }
    if (after == times.end()) {
        return values.back();
    }
    const std::size_t k = static_cast<std::size_t>(after - times.begin());
    const double w = (t_s - times[k - 1]) / (times[k] - times[k - 1]);
    return values[k - 1] + w * (values[k] - values[k - 1]);
}

/// The motor's torque in the direction of the stretch, per row.
std::vector<double> resistanceOf(const Trajectory& trajectory, const std::string& torque_column,
                                 double direction, std::size_t rows) {
    std::vector<double> torque = trajectory.getColumn(torque_column);
    torque.resize(rows);
    for (double& value : torque) {
        value *= direction;
    }
    return torque;
}

/// The summed excitation of every reflex of every muscle, per row (columns labelled
/// "/forceset/<muscle>|reflex_<name>").
std::vector<double> summedReflexExcitation(const Trajectory& trajectory, std::size_t rows) {
    std::vector<double> sum(rows, 0.0);
    const auto& labels = trajectory.getOpenSimLabels();
    for (std::size_t c = 0; c < labels.size(); ++c) {
        if (labels[c].find("|reflex_") != std::string::npos) {
            for (std::size_t r = 0; r < rows; ++r) {
                sum[r] += trajectory.get(r, c);
            }
        }
    }
    return sum;
}

/// The longest transmission delay of any reflex of the model [s], 0 if none.
double longestReflexDelay(const ModelSpec& spec) {
    double longest_s = 0.0;
    for (const MuscleSpec& muscle : spec.muscles) {
        for (const ReflexSpec& reflex : muscle.reflexes) {
            longest_s = std::max(longest_s, reflex.delay_s);
        }
    }
    return longest_s;
}

void findOnset(StretchTrial& trial, const std::vector<double>& times,
               const std::vector<double>& reflex_excitation, double threshold,
               const RampAndHold& motion, double longest_delay_s) {
    for (std::size_t r = 0; r < times.size(); ++r) {
        if (reflex_excitation[r] > threshold) {
            double t = times[r];
            if (r > 0) { // the crossing, between the rows
                const double w = (threshold - reflex_excitation[r - 1]) /
                                 (reflex_excitation[r] - reflex_excitation[r - 1]);
                t = times[r - 1] + w * (times[r] - times[r - 1]);
            }
            // A law's max(0, ·) kink inside that interval (the row before still at 0): the line
            // through this row and the next finds the crossing, exact for a signal that rises
            // linearly from its kink, as a threshold law's does at constant speed.
            if (r > 0 && r + 1 < times.size() && reflex_excitation[r - 1] <= 0.0 &&
                reflex_excitation[r + 1] > reflex_excitation[r]) {
                const double slope =
                    (reflex_excitation[r + 1] - reflex_excitation[r]) / (times[r + 1] - times[r]);
                const double t_line = times[r] - (reflex_excitation[r] - threshold) / slope;
                if (t_line > times[r - 1] && t_line <= times[r]) {
                    t = t_line;
                }
            }
            trial.has_onset = true;
            trial.onset_time_s = t;
            trial.onset_angle_rad = motion.calcAngle(t);
            // What the reflexes sensed then (up to the longest delay earlier) was in the
            // constant-speed stretch too, not in the first corner.
            trial.onset_in_constant_speed = t - longest_delay_s >= motion.getConstantSpeedStart() &&
                                            t <= motion.getConstantSpeedEnd();
            return;
        }
    }
}

void summarizeTorques(StretchTrial& trial, const std::vector<double>& times,
                      const RampAndHold& motion) {
    for (std::size_t r = 0; r < times.size(); ++r) {
        if (trial.reflex_torque_Nm[r] > trial.peak_reflex_torque_Nm) {
            trial.peak_reflex_torque_Nm = trial.reflex_torque_Nm[r];
            trial.peak_reflex_torque_angle_rad = motion.calcAngle(times[r]);
        }
        if (times[r] >= motion.getConstantSpeedStart() &&
            times[r] <= motion.getConstantSpeedEnd()) {
            trial.peak_resistance_Nm =
                std::max(trial.peak_resistance_Nm, trial.reflex_resistance_Nm[r]);
            trial.peak_passive_resistance_Nm =
                std::max(trial.peak_passive_resistance_Nm, trial.passive_resistance_Nm[r]);
        }
    }
    // The plateau: the mean over the second half of the constant-speed stretch, by the
    // trapezoidal rule on the samples there (a level reached, read without picking one sample
    // of a ripple).
    const double t_mid = 0.5 * (motion.getConstantSpeedStart() + motion.getConstantSpeedEnd());
    const double t_end = motion.getConstantSpeedEnd();
    double integral = 0.0, covered_s = 0.0;
    for (std::size_t r = 1; r < times.size(); ++r) {
        const double a = std::max(times[r - 1], t_mid), b = std::min(times[r], t_end);
        if (b > a) {
            const double mid_value = interpolate(times, trial.reflex_torque_Nm, 0.5 * (a + b));
            integral += mid_value * (b - a);
            covered_s += b - a;
        }
    }
    trial.plateau_reflex_torque_Nm = covered_s > 0.0 ? integral / covered_s : NAN;
}

OnsetRegression regressOnsets(const std::vector<StretchTrial>& trials, double direction) {
    std::vector<double> v, q;
    for (const StretchTrial& trial : trials) {
        if (trial.onset_in_constant_speed) {
            v.push_back(trial.speed_radps);
            q.push_back(trial.onset_angle_rad);
        }
    }
    OnsetRegression regression;
    regression.num_trials = static_cast<int>(v.size());
    if (v.size() < 2) {
        return regression;
    }
    const double n = static_cast<double>(v.size());
    double mean_v = 0.0, mean_q = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        mean_v += v[k] / n;
        mean_q += q[k] / n;
    }
    double svv = 0.0, svq = 0.0, sqq = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        svv += (v[k] - mean_v) * (v[k] - mean_v);
        svq += (v[k] - mean_v) * (q[k] - mean_q);
        sqq += (q[k] - mean_q) * (q[k] - mean_q);
    }
    if (svv == 0.0) {
        return regression; // every trial at one speed: no slope
    }
    const double dq_dv = svq / svv;
    regression.intercept_rad = mean_q - dq_dv * mean_v;
    // Positive when the onset comes earlier in the stretch (less far along it) at higher speed.
    regression.slope_s = -direction * dq_dv;
    regression.angle_per_speed_s = dq_dv;
    regression.r_squared = sqq > 0.0 ? svq * svq / (svv * sqq) : 1.0;
    return regression;
}

} // namespace

bool ClinicalStretchResult::completed() const {
    return std::all_of(trials.begin(), trials.end(), [](const StretchTrial& trial) {
        return trial.passive.completed && trial.reflex.completed;
    });
}

void checkClinicalStretch(const ModelSpec& model, const ClinicalStretchOptions& options) {
    validateOptions(options);
    ModelSpec copy = model;
    copy.findUnlockedJoint(options.coordinate, kComponent);
}

ClinicalStretchResult runClinicalStretch(const ModelSpec& model,
                                         const ClinicalStretchOptions& options) {
    validateOptions(options);
    ModelSpec base = model;
    PinJointSpec& stretched = base.findUnlockedJoint(options.coordinate, kComponent);
    base.holdEveryJointBut(stretched); // the examiner holds the rest of the limb
    if (!options.keep_gravity) {
        base.gravity_mps2 = {0.0, 0.0, 0.0};
    }
    if (!options.keep_excitations) {
        // Relaxed from the start (the file's default_activation decaying would lengthen the
        // fibers in the first hold and set off any velocity-sensing reflex before the motor moves).
        base.relaxEveryMuscle();
    }
    stretched.default_value_rad = options.from_rad;
    stretched.default_speed_radps = 0.0;

    ClinicalStretchResult result;
    result.coordinate = stretched.coordinate_name;
    result.joint = stretched.name;
    const std::string torque_column = stretched.name + "_motion_torque";
    const double direction = options.to_rad > options.from_rad ? 1.0 : -1.0;
    const std::size_t n = options.speeds_radps.size();

    for (std::size_t k = 0; k < n; ++k) {
        const RampAndHoldParameters ramp = rampAt(options, options.speeds_radps[k]);
        const auto motion = std::make_shared<const RampAndHold>(ramp);
        stretched.prescribed_angle = motion;

        const detail::ReflexesOffAndOn models(base);
        SimulationOptions simulation = models.stepAlike(options.simulation);
        simulation.t_end_s = motion->getMoveEnd() + options.hold_after_s;

        StretchTrial trial;
        trial.speed_radps = ramp.speed_radps;
        trial.constant_speed_start_s = motion->getConstantSpeedStart();
        trial.constant_speed_end_s = motion->getConstantSpeedEnd();
        trial.move_end_s = motion->getMoveEnd();
        if (options.progress) {
            options.progress(k, n, "passive");
        }
        trial.passive = simulate(models.without_reflexes, simulation);
        if (options.progress) {
            options.progress(k, n, "reflex");
        }
        trial.reflex = simulate(models.with_reflexes, simulation);

        const std::size_t rows =
            std::min(trial.passive.trajectory.getNumRows(), trial.reflex.trajectory.getNumRows());
        std::vector<double> times = trial.reflex.trajectory.getColumn("time");
        times.resize(rows);
        trial.passive_resistance_Nm =
            resistanceOf(trial.passive.trajectory, torque_column, direction, rows);
        trial.reflex_resistance_Nm =
            resistanceOf(trial.reflex.trajectory, torque_column, direction, rows);
        trial.reflex_torque_Nm.resize(rows);
        for (std::size_t r = 0; r < rows; ++r) {
            trial.reflex_torque_Nm[r] =
                trial.reflex_resistance_Nm[r] - trial.passive_resistance_Nm[r];
        }
        trial.reflex_excitation = summedReflexExcitation(trial.reflex.trajectory, rows);
        findOnset(trial, times, trial.reflex_excitation, options.onset_threshold, *motion,
                  longestReflexDelay(base));
        summarizeTorques(trial, times, *motion);
        result.trials.push_back(std::move(trial));
    }
    result.regression = regressOnsets(result.trials, direction);
    return result;
}

} // namespace musclesim
