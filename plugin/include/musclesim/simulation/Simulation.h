#pragma once
/** @file
Forward simulation of a BuiltModel, as OpenSim's Manager does it (docs/PHYSICS.md §10): an
error-controlled Simbody integrator (Runge-Kutta-Merson by default) from the initial state (muscles
equilibrated at t = 0 unless asked not to), with outputs sampled at a fixed interval into a table
of named columns.

Numerical trouble follows OpenSim (docs/PHYSICS.md §10): a fiber reaching its minimum length is
clamped and reported once per muscle as a warning with the time and state, and the run goes on; a
muscle solve that fails inside a trial step makes Simbody reject the step and retry smaller; only
when the integrator cannot advance does the run stop, and then the result keeps every row computed
so far and says where and why it stopped.
*/

#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Trajectory.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace musclesim {

/// Simbody's Runge-Kutta-Merson (OpenSim's Manager default), Runge-Kutta-Feldberg,
/// Runge-Kutta 3 and CPodes, and musclesim's own Bogacki-Shampine 3(2) pair
/// (BogackiShampineIntegrator.h).
enum class IntegratorKind {
    RungeKuttaMerson,
    RungeKuttaFeldberg,
    RungeKutta3,
    CPodes,
    BogackiShampine,
    /// Bogacki–Shampine 3(2), switching to the Rosenbrock-W ROS34PW2 where stiffness limits it
    /// (BogackiShampineRosenbrockIntegrator).
    BogackiShampineRosenbrock,
    /// Whichever of bs23-rosw and rk-merson reaches the accuracy asked in less time
    /// (resolveIntegrator, AccuracyCalibration.h).
    Automatic
};
/// "rk-merson", "rk-feldberg", "rk3", "cpodes", "bs23", "bs23-rosw", "auto".
const char* toString(IntegratorKind kind);
/// The kind toString names; throws std::invalid_argument listing the allowed names otherwise.
IntegratorKind parseIntegratorKind(const std::string& name);

/// The app's and the Python module's defaults: the integrator chosen by accuracy (at this one,
/// musclesim's stiffness-switching integrator) at OpenSim's forward-tool accuracy, which it
/// then matches (AccuracyCalibration.h). The library's SimulationOptions default to OpenSim's
/// own integrator instead.
constexpr IntegratorKind kDefaultIntegrator = IntegratorKind::Automatic;
constexpr double kDefaultAccuracy = 1e-5;
/// The accuracy settings the accuracy study calibrates (benchmarks/accuracy_study.md), the only
/// ones a calibrated run takes: outside them the calibration is an unmeasured extrapolation (a
/// looser setting may give a qualitatively wrong run with nothing to warn of it, a tighter one
/// asks for steps near the rounding of a double). A raw tolerance (calibrate_accuracy false)
/// takes any in (0, 1).
constexpr double kMinAccuracy = 1e-10;
constexpr double kMaxAccuracy = 1e-3;

/// A run's budgets, so no input makes it run without end or fill the memory: a table of at most
/// kMaxSampleRows rows (more is refused before the run starts, naming the rows it would have),
/// and at most kStepBudgetBase + kStepBudgetPerSecond steps per simulated second (past it the
/// run stops, keeping its rows: a model that needs more is stiffer than any physiological
/// one, and the study's run takes about 1,000 steps in 10 s: benchmarks/RESULTS.md). A model
/// with delayed reflexes also takes at most kMaxStepsPerReflexDelay steps within any one span
/// of its shortest delay: each delay line keeps every step of the last delay, and every copy
/// of the State copies them, so more steps there would make each step slower without bound.
constexpr std::size_t kMaxSampleRows = 10'000'000;
constexpr double kStepBudgetBase = 100'000;
constexpr double kStepBudgetPerSecond = 100'000;
constexpr double kMaxStepsPerReflexDelay = 2'000;

struct SimulationOptions {
    double t_end_s = 10.0;           ///< simulated time [s], > 0
    double output_interval_s = 0.01; ///< sampling interval [s], > 0
    /// Relative accuracy, in (0, 1): what Runge-Kutta-Merson reaches at this setting, whichever
    /// integrator runs (AccuracyCalibration.h); 1e-5 is OpenSim's forward-tool default.
    double accuracy = 1e-5;
    /// false: `accuracy` is passed to the integrator unchanged, as its own error tolerance (what
    /// the calibration was measured from; not comparable across integrators).
    bool calibrate_accuracy = true;
    IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
    bool equilibrate = true; ///< solve each muscle's initial fiber equilibrium at t = 0
    /// false: every sample time ends an integrator step (samples are true integrator states);
    /// true: steps run freely and samples are interpolated (fewer steps). Not for bs23 and
    /// bs23-rosw, which have their own rule: bs23 ends a step at every sample; bs23-rosw does in
    /// its explicit stretches and interpolates in its stiff ones
    /// (BogackiShampineRosenbrockIntegrator).
    bool interpolate_outputs = false;
    /// No integrator step longer than this [s]. simulate() lowers it to a quarter of the
    /// shortest reflex delay of the model, so a delayed value is always interpolated in the
    /// recorded history, never extrapolated.
    double max_step_s = std::numeric_limits<double>::infinity();
    /// true: musclesim's own integrators (bs23, bs23-rosw, auto) evaluate the derivative of a
    /// model of pins and welds by plain code (model/PinTreeDynamics.h), realizing Simbody's
    /// State only for what is reported; false, or a model it does not cover (a time-varying
    /// prescribed angle, a delayed reflex): every evaluation realizes the State. The two agree to
    /// rounding; Simbody's integrators always realize.
    bool evaluate_by_pin_tree_dynamics = true;
    /// No integrator step shorter than this [s] (0: the integrator's own floor); a run whose
    /// error control asks for a shorter step stops there. Simbody's integrators only (OpenSim's
    /// forward tool sets 1e-8 s).
    double min_step_s = 0.0;
    /// true: a row at the initial state, one at every accepted integrator step before t_end and
    /// one at t_end, as OpenSim's Manager records a forward run (output_interval_s
    /// is then unused; the step budget bounds the rows). false: a row every output_interval_s.
    bool record_every_step = false;
    /// Called after each sampled row with (t, t_end) [s]; may be empty.
    std::function<void(double, double)> progress;
    /// Called with the state of each row as it is recorded (its state variables as the
    /// integrator has them, raw: unclamped fiber lengths and activations); may be empty. It
    /// may throw to stop the run (the run then ends early with its message).
    std::function<void(const SimTK::State&)> record_state;
    /// false: the result's trajectory keeps no rows (record_state still sees every state), for
    /// a caller that records what it needs itself.
    bool keep_trajectory = true;
};

struct IntegratorStatistics {
    /// The integrator that ran (Automatic resolved) and the error tolerance it was given for
    /// the accuracy setting (AccuracyCalibration.h).
    IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
    double tolerance = 0.0;
    int steps_taken = 0;
    int steps_attempted = 0;
    int derivative_evaluations = 0; ///< realizations of the system
    double wall_time_s = 0.0;       ///< integration only (from initial state to the last row)
    double real_time_factor = 0.0;  ///< simulated seconds per wall-clock second
};

/// Something the run reports but survives (a fiber at its minimum length, an initial equilibrium
/// that ended at the fiber's bound).
struct SimulationWarning {
    double time_s;
    std::string message; ///< includes the state
};

struct SimulationResult {
    Trajectory trajectory;
    IntegratorStatistics statistics;
    std::vector<SimulationWarning> warnings;
    std::vector<EquilibriumResult> initial_equilibria; ///< one per muscle when equilibrated
    bool completed = false;                            ///< reached t_end
    double stopped_at_s = 0.0;   ///< time of the last good state when !completed
    std::string failure_message; ///< why it stopped, with the time and state, when !completed
};

/// Runs the simulation. Throws InvalidParameterError for options out of range and
/// MuscleCannotEquilibrateError if the initial equilibrium fails; failures during integration
/// are reported in the result, not thrown. Where a muscle's excitation jumps
/// (ExcitationSource::getDiscontinuityTimes), the integration ends a segment and restarts an ulp
/// later, so no step straddles the jump (docs/EXCITATIONS.md).
SimulationResult simulate(const BuiltModel& model, const SimulationOptions& options);

/// The same from a given initial state (already equilibrated or not, as the caller chose), at
/// its own time t0: samples at t0, t0 + interval, ... up to options.t_end_s, the end time (which
/// must be after t0; InvalidParameterError otherwise).
SimulationResult simulateFrom(const BuiltModel& model, const SimTK::State& initial_state,
                              const SimulationOptions& options);

/// Throws InvalidParameterError, as simulate() does before it runs, for options it refuses: a
/// t_end, output interval or accuracy out of range, an integrator option it does not have, or
/// more rows than kMaxSampleRows from t = 0.
void checkSimulationOptions(const SimulationOptions& options);

} // namespace musclesim
