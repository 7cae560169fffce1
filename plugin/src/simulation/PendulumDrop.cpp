#include "musclesim/simulation/PendulumDrop.h"

#include "ReflexesOffAndOn.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {
constexpr const char* kComponent = "pendulum test";

/// The checks of the options, and the joint they release in `spec`.
PinJointSpec& releasedJoint(ModelSpec& spec, const PendulumDropOptions& options) {
    requireParameter(std::isfinite(options.release_rad), kComponent, "release [deg]",
                     options.release_rad * 180.0 / M_PI, "finite");
    requireParameter(std::isfinite(options.duration_s) && options.duration_s > 0.0, kComponent,
                     "duration [s]", options.duration_s, "> 0");
    SimulationOptions simulation = options.simulation;
    simulation.t_end_s = options.duration_s;
    try {
        checkSimulationOptions(simulation); // its rows within the run limit, before any run
    } catch (const InvalidParameterError& e) {
        throw InvalidParameterError(std::string(kComponent) + ": duration [s] = " +
                                    formatNumber(options.duration_s) + ": " + e.what());
    }
    requireParameter(
        std::isfinite(options.swing_threshold_rad) && options.swing_threshold_rad > 0.0, kComponent,
        "swing_threshold [deg]", options.swing_threshold_rad * 180.0 / M_PI, "> 0");
    PinJointSpec& released = spec.findUnlockedJoint(options.coordinate, kComponent);
    spec.holdEveryJointBut(released); // the examiner holds the rest of the limb
    if (spec.gravity_mps2 == Vec3d{0.0, 0.0, 0.0}) {
        throw InvalidModelError(std::string(kComponent) + ": model '" + spec.name +
                                "' has no gravity; a released limb would not swing");
    }
    return released;
}

} // namespace

PendulumRun measurePendulumRun(SimulationResult result, const std::string& joint,
                               double release_rad, double swing_threshold_rad) {
    PendulumRun run;
    const std::vector<double> angle = result.trajectory.getColumn(joint + "_angle");
    // The reversals: where the angle's increments change sign (the extremum angles in order),
    // starting from the release.
    std::vector<double> extrema{release_rad};
    double direction = 0.0;
    for (std::size_t r = 1; r < angle.size(); ++r) {
        const double step = angle[r] - angle[r - 1];
        if (step == 0.0) {
            continue;
        }
        const double now = step > 0.0 ? 1.0 : -1.0;
        if (direction != 0.0 && now != direction) {
            extrema.push_back(angle[r - 1]);
        }
        direction = now;
    }
    if (!angle.empty()) {
        extrema.push_back(angle.back()); // where the last motion got to
    }
    if (extrema.size() > 2) {
        run.first_reversal_angle_rad = extrema[1];
    }
    run.first_swing_rad = extrema.size() > 1 ? std::abs(extrema[1] - extrema[0]) : 0.0;
    for (std::size_t k = 1; k < extrema.size(); ++k) {
        run.num_swings += std::abs(extrema[k] - extrema[k - 1]) >= swing_threshold_rad ? 1 : 0;
    }
    if (!angle.empty()) {
        const std::size_t tail = std::max<std::size_t>(1, angle.size() / 10);
        double sum = 0.0;
        for (std::size_t r = angle.size() - tail; r < angle.size(); ++r) {
            sum += angle[r];
        }
        run.resting_angle_rad = sum / static_cast<double>(tail);
    }
    run.result = std::move(result);
    return run;
}

void checkPendulumDrop(const ModelSpec& model, const PendulumDropOptions& options) {
    ModelSpec copy = model;
    releasedJoint(copy, options);
}

PendulumDropResult runPendulumDrop(const ModelSpec& model, const PendulumDropOptions& options) {
    ModelSpec base = model;
    PinJointSpec& released = releasedJoint(base, options);
    if (!options.keep_excitations) {
        base.relaxEveryMuscle();
    }
    released.default_value_rad = options.release_rad;
    released.default_speed_radps = 0.0;
    const detail::ReflexesOffAndOn models(base);
    SimulationOptions simulation = models.stepAlike(options.simulation);
    simulation.t_end_s = options.duration_s;

    PendulumDropResult result;
    result.coordinate = released.coordinate_name;
    result.joint = released.name;
    result.passive =
        measurePendulumRun(simulate(models.without_reflexes, simulation), released.name,
                           options.release_rad, options.swing_threshold_rad);
    result.reflex = measurePendulumRun(simulate(models.with_reflexes, simulation), released.name,
                                       options.release_rad, options.swing_threshold_rad);
    return result;
}

} // namespace musclesim
