#include "musclesim/simulation/Simulation.h"

#include "Stepper.h"

#include "musclesim/model/PinTreeDynamics.h"
#include "musclesim/simulation/AccuracyCalibration.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/support/Log.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>

namespace musclesim {

using namespace SimTK;

namespace {

/// "t = 1.25 s; elbow_coord_0 = 1.3 rad, ...; biceps.activation = 0.4, biceps.fiber_length = ..."
std::string describeState(const BuiltModel& model, const State& state) {
    std::string text = "t = " + formatNumber(state.getTime()) + " s;";
    for (const BuiltCoordinate& c : model.getCoordinates()) {
        text += " " + c.coordinate_name + " = " + formatNumber(c.getAngle(state)) + " rad, speed " +
                formatNumber(c.getSpeed(state)) + " rad/s;";
    }
    for (const MuscleForce& m : model.getMuscles()) {
        text += " " + m.getName() + ".activation = " + formatNumber(m.getActivation(state));
        if (m.getMuscle().hasFiberLengthState()) {
            text += ", " + m.getName() +
                    ".fiber_length = " + formatNumber(m.getFiberLength(state)) + " m";
        }
        text += ";";
    }
    text.pop_back();
    return text;
}

/// Simbody's messages span several lines; a report keeps them on one.
std::string oneLine(const std::string& text) {
    std::string out;
    bool space = false;
    for (char c : text) {
        const bool blank = c == '\n' || c == '\r' || c == ' ' || c == '\t';
        if (blank) {
            space = !out.empty();
            continue;
        }
        if (space) {
            out += ' ';
            space = false;
        }
        out += c;
    }
    return out;
}

/// The times in (t0, t_end) at which some muscle's excitation jumps, ascending, each once.
std::vector<double> collectJumpTimes(const BuiltModel& model, double t0, double t_end) {
    std::vector<double> jumps;
    for (const MuscleForce& muscle : model.getMuscles()) {
        for (double t : muscle.getExcitationSource().getDiscontinuityTimes()) {
            if (t > t0 && t < t_end) {
                jumps.push_back(t);
            }
        }
    }
    std::sort(jumps.begin(), jumps.end());
    jumps.erase(std::unique(jumps.begin(), jumps.end()), jumps.end());
    return jumps;
}

/// A reflex whose delay is the whole run would only ever read the initial state.
void requireDelaysShorterThanTheRun(const BuiltModel& model, double duration_s) {
    for (const MuscleSpec& muscle : model.getSpec().muscles) {
        for (const ReflexSpec& reflex : muscle.reflexes) {
            if (reflex.delay_s >= duration_s) {
                throw std::invalid_argument(
                    muscle.name + " reflex '" + reflex.name + "': its delay " +
                    formatNumber(reflex.delay_s) + " s is not shorter than the run (" +
                    formatNumber(duration_s) + " s); it would only read the initial state");
            }
        }
    }
}

void validateOptions(const SimulationOptions& o) {
    const char* kName = "simulation";
    requireParameter(o.t_end_s > 0.0 && std::isfinite(o.t_end_s), kName, "t_end", o.t_end_s,
                     "t_end > 0 s");
    requireParameter(o.min_step_s >= 0.0 && o.min_step_s < o.max_step_s, kName, "min_step",
                     o.min_step_s, "0 <= min_step < max_step s");
    if (o.min_step_s > 0.0 && (o.integrator == IntegratorKind::BogackiShampine ||
                               o.integrator == IntegratorKind::BogackiShampineRosenbrock)) {
        throw InvalidParameterError(std::string(kName) +
                                    ": min_step = " + formatNumber(o.min_step_s) +
                                    " s is for Simbody's "
                                    "integrators (rk-merson, rk-feldberg, rk3, cpodes), not " +
                                    toString(o.integrator));
    }
    if (o.record_every_step && o.interpolate_outputs) {
        throw InvalidParameterError(std::string(kName) +
                                    ": record_every_step records true integrator states; it "
                                    "cannot interpolate outputs");
    }
    requireParameter(o.output_interval_s > 0.0 && std::isfinite(o.output_interval_s), kName,
                     "output_interval", o.output_interval_s, "output_interval > 0 s");
    if (o.calibrate_accuracy) {
        requireCalibratedAccuracy(o.accuracy);
    } else {
        requireParameter(o.accuracy > 0.0 && o.accuracy < 1.0, kName, "accuracy", o.accuracy,
                         "0 < accuracy < 1 (a raw tolerance)");
    }
    if (o.interpolate_outputs && o.integrator == IntegratorKind::BogackiShampine) {
        throw InvalidParameterError(std::string(kName) +
                                    ": interpolate_outputs is not available with bs23 (its "
                                    "steps end at every sample time)");
    }
    if (o.interpolate_outputs && o.integrator == IntegratorKind::BogackiShampineRosenbrock) {
        throw InvalidParameterError(std::string(kName) +
                                    ": interpolate_outputs is not available with bs23-rosw (its "
                                    "explicit steps end at every sample time, its stiff stretches "
                                    "always interpolate)");
    }
}

/// A run from `t0_s` keeps at most kMaxSampleRows rows; refused before it starts.
void requireRowsWithinTheLimit(const SimulationOptions& options, double t0_s) {
    if (options.record_every_step) {
        return; // a row per step: the step budget bounds them
    }
    const double rows = std::ceil((options.t_end_s - t0_s) / options.output_interval_s) + 1;
    if (!(rows <= static_cast<double>(kMaxSampleRows))) {
        throw InvalidParameterError(
            "simulation: " + formatNumber(options.t_end_s - t0_s) + " s sampled every " +
            formatNumber(options.output_interval_s) + " s is " +
            (rows < 1e15 ? std::to_string(static_cast<long long>(rows)) : formatNumber(rows, 3)) +
            " rows; a run keeps at most " + std::to_string(kMaxSampleRows) +
            ": give a longer output interval or a shorter run");
    }
}

/// The options a run uses: the integrator resolved, every option and the model checked against
/// the run's span from `t0_s`.
SimulationOptions resolveRunOptions(const BuiltModel& model, double t0_s,
                                    const SimulationOptions& requested) {
    SimulationOptions options = requested;
    options.integrator = resolveIntegrator(requested.integrator, requested.accuracy);
    validateOptions(options);
    requireDelaysShorterThanTheRun(model, options.t_end_s - t0_s);
    if (!(options.t_end_s > t0_s)) {
        throw InvalidParameterError("simulation: t_end = " + formatNumber(options.t_end_s) +
                                    " s is not allowed; it must be after the initial state's "
                                    "time " +
                                    formatNumber(t0_s) + " s");
    }
    requireRowsWithinTheLimit(options, t0_s);
    return options;
}

/// ẏ by musclesim's plain code when asked and the integrator is musclesim's own (Simbody's
/// integrators realize their own states); null otherwise.
std::unique_ptr<PinTreeDynamics> makePinTreeDynamicsIfUsed(const BuiltModel& model,
                                                           const SimulationOptions& options) {
    const bool own_integrator = options.integrator == IntegratorKind::BogackiShampine ||
                                options.integrator == IntegratorKind::BogackiShampineRosenbrock;
    return options.evaluate_by_pin_tree_dynamics && own_integrator ? PinTreeDynamics::make(model)
                                                                   : nullptr;
}

/// The stepper of a run. A delayed reflex reads a history of accepted steps: no step longer than
/// a quarter of the shortest delay, so the delayed time is always inside it (never
/// extrapolated).
std::unique_ptr<detail::Stepper> makeRunStepper(const BuiltModel& model,
                                                const SimulationOptions& options,
                                                Stage sample_stage,
                                                PinTreeDynamics* pin_tree_dynamics) {
    SimulationOptions stepping = options;
    const double shortest_delay_s = model.getShortestReflexDelay();
    stepping.max_step_s = std::min(options.max_step_s, shortest_delay_s / 4.0);
    return detail::makeStepper(model.getSystem(), stepping,
                               {std::isfinite(shortest_delay_s), !model.hasTimeVaryingMotion(),
                                sample_stage, pin_tree_dynamics});
}

/// Warns once per muscle, in the result and the log, when its fiber is clamped at its minimum
/// length; called with every accepted state.
class ClampReporter {
public:
    ClampReporter(const BuiltModel& model, std::vector<SimulationWarning>& warnings)
        : m_model(model), m_warnings(warnings), m_reported(model.getMuscles().size(), false) {}

    void operator()(const State& state) {
        for (std::size_t k = 0; k < m_model.getMuscles().size(); ++k) {
            const MuscleForce& muscle = m_model.getMuscles()[k];
            if (!muscle.mayBeClamped(state)) {
                continue; // (without solving: with plain-code dynamics the state is unrealized)
            }
            m_model.getSystem().realize(state, Stage::Velocity); // nothing to do if realized
            muscle.realizeOutputs(state);
            if (!m_reported[k] && muscle.getOutputs(state).clamped) {
                m_reported[k] = true;
                m_warnings.push_back(
                    {state.getTime(), muscle.getName() + ": fiber at its minimum length " +
                                          formatNumber(muscle.getMuscle().getMinimumFiberLength()) +
                                          " m and shortening; clamped (forces 0) from " +
                                          describeState(m_model, state)});
                logMessage(LogLevel::Warning, m_warnings.back().message);
            }
        }
    }

private:
    const BuiltModel& m_model;
    std::vector<SimulationWarning>& m_warnings;
    std::vector<bool> m_reported;
};

/// Throws, naming the first column that is not finite, unless every value of `row` is: a run
/// stops at a non-finite output rather than write it (the rows before are kept).
void requireFiniteRow(const std::vector<double>& row, const Trajectory& trajectory) {
    for (std::size_t k = 0; k < row.size(); ++k) {
        if (!std::isfinite(row[k])) {
            throw std::runtime_error("the output " + trajectory.getColumnNames()[k] + " is " +
                                     formatNumber(row[k]) +
                                     ": an input is beyond what the model can take (an "
                                     "excitation, a reflex's gain or lag, a parameter)");
        }
    }
}

/// Throws unless every state variable is finite; called with every accepted state, so a run
/// stops at the step where its state stops being a number.
void requireFiniteState(const State& state) {
    const SimTK::Vector& y = state.getY();
    for (int k = 0; k < y.size(); ++k) {
        if (!std::isfinite(y[k])) {
            throw std::runtime_error("state variable " + std::to_string(k) + " of the system is " +
                                     formatNumber(y[k]) +
                                     ": an input is beyond what the model can take (an "
                                     "excitation, a reflex's gain or lag, a parameter)");
        }
    }
}

/// Stops a run that takes more steps than its budget (kStepBudgetBase + kStepBudgetPerSecond per
/// simulated second, and at most kMaxStepsPerReflexDelay within a span of the shortest reflex
/// delay: Simulation.h says why).
class StepBudget {
public:
    StepBudget(double duration_s, double shortest_delay_s)
        : m_budget(kStepBudgetBase + kStepBudgetPerSecond * duration_s),
          m_delay_s(shortest_delay_s) {}

    void operator()(const State& state) {
        const double t_s = state.getTime();
        if (++m_steps > m_budget) {
            throw std::runtime_error(
                "more than " + formatNumber(m_budget, 3) +
                " steps, the budget of a run this long (" + formatNumber(kStepBudgetBase, 3) +
                " + " + formatNumber(kStepBudgetPerSecond, 3) +
                " per simulated second), by t = " + formatNumber(t_s) + " s: " + kStiffCauses);
        }
        // Spans of one delay, each from the first step past the previous span's end: the delay
        // lines hold the steps of at most two such spans.
        if (std::isfinite(m_delay_s)) {
            if (t_s - m_span_start_s >= m_delay_s) {
                m_span_start_s = t_s;
                m_steps_in_span = 0;
            }
            if (++m_steps_in_span > kMaxStepsPerReflexDelay) {
                throw std::runtime_error(
                    "more than " + formatNumber(kMaxStepsPerReflexDelay, 6) +
                    " steps within one reflex delay (" + formatNumber(m_delay_s * 1e3, 3) +
                    " ms), the budget of a model with delayed reflexes, by t = " +
                    formatNumber(t_s) + " s: " + kStiffCauses);
            }
        }
    }

private:
    static constexpr const char* kStiffCauses =
        "the model is far stiffer than a physiological one (check its forces and masses) or "
        "the accuracy is too tight";
    double m_budget;
    double m_delay_s;
    double m_steps = 0;
    double m_span_start_s = -std::numeric_limits<double>::infinity();
    double m_steps_in_span = 0;
};

/// The integration in segments between the times some excitation jumps. At a jump a segment
/// ends and the next starts an ulp later: the excitation's value exactly at the jump is
/// OpenSim's (the sample there shows it), and no step uses it for time after the jump.
class JumpSegments {
public:
    JumpSegments(const BuiltModel& model, double t0_s, double t_end_s)
        : m_jumps(collectJumpTimes(model, t0_s, t_end_s)), m_t_end_s(t_end_s) {}

    /// Where the current segment ends: the next jump or the run's end.
    double segmentEnd() const { return m_next < m_jumps.size() ? m_jumps[m_next] : m_t_end_s; }

    /// Steps to `t_report_s`, through every jump before it.
    void advanceTo(detail::Stepper& stepper, double t_report_s,
                   const std::function<void(const State&)>& after_step) {
        while (m_next < m_jumps.size() && m_jumps[m_next] < t_report_s) {
            stepper.advanceTo(m_jumps[m_next], after_step);
            restartAfterJump(stepper);
        }
        stepper.advanceTo(t_report_s, after_step);
    }

    /// After the sample at `t_report_s`: a jump exactly there (before the end) starts the next
    /// segment.
    void restartIfJumpAt(detail::Stepper& stepper, double t_report_s) {
        if (m_next < m_jumps.size() && m_jumps[m_next] == t_report_s && t_report_s < m_t_end_s) {
            restartAfterJump(stepper);
        }
    }

private:
    void restartAfterJump(detail::Stepper& stepper) {
        State after = stepper.getState();
        after.updTime() = std::nextafter(m_jumps[m_next], SimTK::Infinity);
        ++m_next;
        stepper.restart(after, segmentEnd());
    }

    std::vector<double> m_jumps; // ascending, each once
    std::size_t m_next = 0;
    double m_t_end_s;
};

} // namespace

const char* toString(IntegratorKind kind) {
    switch (kind) {
    case IntegratorKind::RungeKuttaMerson:
        return "rk-merson";
    case IntegratorKind::RungeKuttaFeldberg:
        return "rk-feldberg";
    case IntegratorKind::RungeKutta3:
        return "rk3";
    case IntegratorKind::CPodes:
        return "cpodes";
    case IntegratorKind::BogackiShampine:
        return "bs23";
    case IntegratorKind::BogackiShampineRosenbrock:
        return "bs23-rosw";
    case IntegratorKind::Automatic:
        return "auto";
    }
    return "unknown";
}

IntegratorKind parseIntegratorKind(const std::string& name) {
    for (IntegratorKind kind :
         {IntegratorKind::Automatic, IntegratorKind::BogackiShampineRosenbrock,
          IntegratorKind::BogackiShampine, IntegratorKind::RungeKuttaMerson,
          IntegratorKind::RungeKuttaFeldberg, IntegratorKind::RungeKutta3,
          IntegratorKind::CPodes}) {
        if (name == toString(kind)) {
            return kind;
        }
    }
    throw std::invalid_argument("--integrator " + name +
                                ": allowed: auto, bs23-rosw, bs23, rk-merson, rk-feldberg, rk3, "
                                "cpodes");
}

void checkSimulationOptions(const SimulationOptions& options) {
    SimulationOptions resolved = options;
    resolved.integrator = resolveIntegrator(options.integrator, options.accuracy);
    validateOptions(resolved);
    requireRowsWithinTheLimit(resolved, 0.0);
}

SimulationResult simulate(const BuiltModel& model, const SimulationOptions& options) {
    validateOptions(options);
    std::vector<EquilibriumResult> equilibria;
    const State initial = model.makeInitialState(options.equilibrate, &equilibria);
    // The initial equilibria's warnings come first, in muscle order, and are logged before the
    // run's own (in the order they happen).
    std::vector<SimulationWarning> initial_warnings;
    for (std::size_t k = 0; k < equilibria.size(); ++k) {
        if (equilibria[k].status == EquilibriumResult::Status::FiberAtMinimumLength) {
            const std::string& name = model.getMuscles()[k].getName();
            initial_warnings.push_back(
                {initial.getTime(), name +
                                        ": the initial equilibrium did not converge and the "
                                        "fiber is at its minimum length " +
                                        formatNumber(equilibria[k].fiber_length_m) + " m"});
            logMessage(LogLevel::Warning, initial_warnings.back().message);
        }
    }
    SimulationResult result = simulateFrom(model, initial, options);
    result.warnings.insert(result.warnings.begin(), initial_warnings.begin(),
                           initial_warnings.end());
    result.initial_equilibria = std::move(equilibria);
    return result;
}

SimulationResult simulateFrom(const BuiltModel& model, const State& initial_state,
                              const SimulationOptions& requested) {
    // Samples at t0 + k * interval up to t_end (the end time, not a duration): a run may start
    // from any state's time.
    const double t0 = initial_state.getTime();
    const SimulationOptions options = resolveRunOptions(model, t0, requested);
    const double t_end = options.t_end_s;
    SimulationResult result;
    result.trajectory = makeTrajectory(model);

    // Outlives the stepper, which evaluates with it.
    const std::unique_ptr<PinTreeDynamics> pin_tree_dynamics =
        makePinTreeDynamicsIfUsed(model, options);
    // Samples are read at the stage sampleRow needs: a sample interpolated inside a step is
    // realized no further (Velocity unless a prescribed coordinate's torque is recorded); by
    // plain code, not at all (Time: the State only carries t and y to the sample).
    const Stage sample_stage = pin_tree_dynamics ? Stage::Time : getSampleStage(model);
    const std::unique_ptr<detail::Stepper> stepper =
        makeRunStepper(model, options, sample_stage, pin_tree_dynamics.get());
    RowSampler sampler(model, pin_tree_dynamics.get());
    auto sample = [&](const State& state) -> const std::vector<double>& {
        if (!pin_tree_dynamics) {
            model.getSystem().realize(state, sample_stage);
        }
        return sampler.sample(state);
    };
    ClampReporter reportClamps(model, result.warnings);
    StepBudget budget(t_end - t0, model.getShortestReflexDelay());
    const std::function<void(const State&)> after_step = [&](const State& state) {
        requireFiniteState(state);
        reportClamps(state);
        budget(state);
    };
    auto appendSample = [&](const State& state) {
        if (options.keep_trajectory) {
            const std::vector<double>& row = sample(state);
            requireFiniteRow(row, result.trajectory);
            result.trajectory.appendRow(row);
        }
        if (options.record_state) {
            options.record_state(state);
        }
    };
    // OpenSim's Manager's record of a forward run: every accepted step before the end (the end
    // itself is recorded once, after the loop).
    const std::function<void(const State&)> after_step_recorded = [&](const State& state) {
        after_step(state);
        if (state.getTime() < t_end) {
            appendSample(state);
            if (options.progress) {
                options.progress(state.getTime(), t_end);
            }
        }
    };

    const auto start = std::chrono::steady_clock::now();
    const auto num_intervals =
        static_cast<long>(std::ceil((t_end - t0) / options.output_interval_s - 1e-9));
    // Room for every row at once, up to a million (a longer table grows as it goes).
    if (!options.record_every_step && options.keep_trajectory) {
        result.trajectory.reserveRows(
            std::min<std::size_t>(static_cast<std::size_t>(num_intervals) + 1, 1'000'000));
    }
    JumpSegments segments(model, t0, t_end);
    bool started = false; // until then the stepper has no state of its own to report
    try {
        stepper->start(initial_state, segments.segmentEnd());
        started = true;
        appendSample(stepper->getState());
        reportClamps(stepper->getState());
        if (options.record_every_step) {
            segments.advanceTo(*stepper, t_end, after_step_recorded);
            appendSample(stepper->getState());
            if (options.progress) {
                options.progress(t_end, t_end);
            }
        }
        for (long k = 1; !options.record_every_step && k <= num_intervals; ++k) {
            const double t_report =
                std::min(t_end, t0 + static_cast<double>(k) * options.output_interval_s);
            segments.advanceTo(*stepper, t_report, after_step);
            const State& state = stepper->getState();
            appendSample(state);
            if (options.progress) {
                options.progress(state.getTime(), t_end);
            }
            segments.restartIfJumpAt(*stepper, t_report);
        }
        result.completed = true;
        result.stopped_at_s = stepper->getState().getTime();
    } catch (const std::exception& e) {
        const State& last = started ? stepper->getState() : initial_state;
        result.completed = false;
        result.stopped_at_s = last.getTime();
        result.failure_message = "integration stopped at t = " + formatNumber(result.stopped_at_s) +
                                 " s: " + oneLine(e.what()) +
                                 "; last state: " + describeState(model, last);
    }
    const auto stop = std::chrono::steady_clock::now();

    IntegratorStatistics& s = result.statistics;
    s = stepper->getStatistics();
    s.integrator = options.integrator;
    s.tolerance = calcRunTolerance(options);
    s.wall_time_s = std::chrono::duration<double>(stop - start).count();
    s.real_time_factor = s.wall_time_s > 0.0 ? result.stopped_at_s / s.wall_time_s : 0.0;
    return result;
}

} // namespace musclesim
