#pragma once
/** @file
The pendulum (drop) test (Wartenberg's test, Feng and Mak 2002
for the elbow): the limb is held at a release angle, let go under gravity with the muscles relaxed,
and left to swing; once with the model's reflexes removed and once with them. A spastic reflex
brakes the first swing, shortens and damps the swings, and may shift where the limb comes to rest.

What is measured, per run (choices written here so the numbers can be read):
- first swing: the angle travelled from the release to the first reversal of the motion
  [rad, >= 0], and that reversal angle;
- swings: the number of half-swings (the motion between successive reversals, the drop from the
  release the first, the last one up to the run's end) that travel at least
  `swing_threshold_rad`;
- resting angle: the mean angle over the last 10 % of the run.
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/simulation/ClinicalTestDefaults.h"
#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim {

struct PendulumDropOptions {
    std::string coordinate;                               ///< "" for the model's only unlocked one
    double release_rad = 0.0;                             ///< the angle let go from (at rest)
    double duration_s = PendulumDropDefaults::duration_s; ///< > 0
    bool keep_excitations = false; ///< false: every muscle relaxed (ClinicalStretch.h)
    /// > 0: smaller motions are not swings.
    double swing_threshold_rad = PendulumDropDefaults::swing_threshold_deg * M_PI / 180.0;
    SimulationOptions simulation; ///< integrator, accuracy, sampling (t_end = duration)
};

struct PendulumRun {
    SimulationResult result;
    double first_swing_rad = 0.0;
    double first_reversal_angle_rad = NAN; ///< NaN if the motion never reversed
    int num_swings = 0;
    double resting_angle_rad = NAN;
};

struct PendulumDropResult {
    std::string coordinate, joint;
    PendulumRun passive; ///< the model's reflexes removed
    PendulumRun reflex;  ///< with them
};

/// The measures of one run of `coordinate`'s joint angle column `<joint>_angle`.
PendulumRun measurePendulumRun(SimulationResult result, const std::string& joint,
                               double release_rad, double swing_threshold_rad);

/// Throws what runPendulumDrop throws for bad options or coordinate, without running anything.
void checkPendulumDrop(const ModelSpec& model, const PendulumDropOptions& options);

/// Runs the test on `model` under its own gravity. Throws InvalidModelError /
/// InvalidParameterError naming the option for bad input (an unknown or locked coordinate, a
/// duration or threshold <= 0, a non-finite angle, a model without gravity).
PendulumDropResult runPendulumDrop(const ModelSpec& model, const PendulumDropOptions& options);

} // namespace musclesim
