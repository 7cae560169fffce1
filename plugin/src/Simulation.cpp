#include "musclesim/Simulation.h"

#include "musclesim/TrajectoryColumns.h"

#include "musclesim/Log.h"
#include "musclesim/physics/ParameterError.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace musclesim {

using namespace SimTK;

namespace {

std::unique_ptr<Integrator> makeIntegrator(IntegratorKind kind, const System& system) {
    switch (kind) {
    case IntegratorKind::RungeKuttaMerson:
        return std::make_unique<RungeKuttaMersonIntegrator>(system);
    case IntegratorKind::RungeKuttaFeldberg:
        return std::make_unique<RungeKuttaFeldbergIntegrator>(system);
    case IntegratorKind::RungeKutta3:
        return std::make_unique<RungeKutta3Integrator>(system);
    case IntegratorKind::CPodes:
        return std::make_unique<CPodesIntegrator>(system);
    }
    throw std::invalid_argument("unknown integrator");
}

/// "t = 1.25 s; elbow_coord_0 = 1.3 rad, ...; biceps.activation = 0.4, biceps.fiber_length = ..."
std::string describeState(const BuiltModel& model, const State& state) {
    std::string text = "t = " + formatNumber(state.getTime()) + " s;";
    for (const BuiltCoordinate& c : model.getCoordinates()) {
        text += " " + c.coordinate_name + " = " + formatNumber(c.body.getOneQ(state, 0)) +
                " rad, speed " + formatNumber(c.body.getOneU(state, 0)) + " rad/s;";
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

void validateOptions(const SimulationOptions& o) {
    const char* kName = "simulation";
    requireParameter(o.t_end_s > 0.0 && std::isfinite(o.t_end_s), kName, "t_end", o.t_end_s,
                     "t_end > 0 s");
    requireParameter(o.output_interval_s > 0.0 && std::isfinite(o.output_interval_s), kName,
                     "output_interval", o.output_interval_s, "output_interval > 0 s");
    requireParameter(o.accuracy > 0.0 && o.accuracy < 1.0, kName, "accuracy", o.accuracy,
                     "0 < accuracy < 1");
}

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
    }
    return "unknown";
}

SimulationResult simulate(const BuiltModel& model, const SimulationOptions& options) {
    validateOptions(options);
    std::vector<EquilibriumResult> equilibria;
    const State initial = model.makeInitialState(options.equilibrate, &equilibria);
    SimulationResult result = simulateFrom(model, initial, options);
    for (std::size_t k = 0; k < equilibria.size(); ++k) {
        if (equilibria[k].status == EquilibriumResult::Status::FiberAtMinimumLength) {
            const std::string& name = model.getMuscles()[k].getName();
            result.warnings.insert(result.warnings.begin(),
                                   {0.0, name +
                                             ": the initial equilibrium did not converge and "
                                             "the fiber is at its minimum length " +
                                             formatNumber(equilibria[k].fiber_length_m) + " m"});
            logMessage(LogLevel::Warning, result.warnings.front().message);
        }
    }
    result.initial_equilibria = std::move(equilibria);
    return result;
}

SimulationResult simulateFrom(const BuiltModel& model, const State& initial_state,
                              const SimulationOptions& options) {
    validateOptions(options);
    const System& system = model.getSystem();
    SimulationResult result;
    result.trajectory = makeTrajectory(model);

    std::unique_ptr<Integrator> integrator = makeIntegrator(options.integrator, system);
    integrator->setAccuracy(options.accuracy);
    integrator->setAllowInterpolation(options.interpolate_outputs);
    integrator->setReturnEveryInternalStep(true);
    integrator->setFinalTime(options.t_end_s);

    std::vector<bool> clamp_reported(model.getMuscles().size(), false);
    auto checkClamps = [&](const State& state) {
        for (std::size_t k = 0; k < model.getMuscles().size(); ++k) {
            const MuscleForce& muscle = model.getMuscles()[k];
            if (!clamp_reported[k] && muscle.getOutputs(state).clamped) {
                clamp_reported[k] = true;
                result.warnings.push_back(
                    {state.getTime(), muscle.getName() + ": fiber at its minimum length " +
                                          formatNumber(muscle.getMuscle().getMinimumFiberLength()) +
                                          " m and shortening; clamped (forces 0) from " +
                                          describeState(model, state)});
                logMessage(LogLevel::Warning, result.warnings.back().message);
            }
        }
    };

    const auto start = std::chrono::steady_clock::now();
    const double t_end = options.t_end_s;
    const auto num_intervals =
        static_cast<long>(std::ceil(t_end / options.output_interval_s - 1e-9));
    try {
        integrator->initialize(initial_state);
        system.realize(integrator->getState(), Stage::Acceleration);
        result.trajectory.appendRow(sampleRow(model, integrator->getState()));
        checkClamps(integrator->getState());
        for (long k = 1; k <= num_intervals; ++k) {
            const double t_report =
                std::min(t_end, static_cast<double>(k) * options.output_interval_s);
            for (;;) {
                const Integrator::SuccessfulStepStatus status = integrator->stepTo(t_report);
                const State& state = integrator->getState();
                checkClamps(state);
                if (status == Integrator::ReachedReportTime ||
                    status == Integrator::EndOfSimulation || state.getTime() >= t_report) {
                    break;
                }
            }
            const State& state = integrator->getState();
            system.realize(state, Stage::Acceleration);
            result.trajectory.appendRow(sampleRow(model, state));
            if (options.progress) {
                options.progress(state.getTime(), t_end);
            }
            if (integrator->isSimulationOver() &&
                integrator->getTerminationReason() != Integrator::ReachedFinalTime) {
                throw std::runtime_error(
                    Integrator::getTerminationReasonString(integrator->getTerminationReason()));
            }
        }
        result.completed = true;
        result.stopped_at_s = integrator->getTime();
    } catch (const std::exception& e) {
        result.completed = false;
        result.stopped_at_s = integrator->getTime();
        result.failure_message =
            "integration stopped at t = " + formatNumber(integrator->getTime()) +
            " s: " + oneLine(e.what()) +
            "; last state: " + describeState(model, integrator->getState());
    }
    const auto stop = std::chrono::steady_clock::now();

    IntegratorStatistics& s = result.statistics;
    s.steps_taken = integrator->getNumStepsTaken();
    s.steps_attempted = integrator->getNumStepsAttempted();
    s.derivative_evaluations = integrator->getNumRealizations();
    s.wall_time_s = std::chrono::duration<double>(stop - start).count();
    s.real_time_factor = s.wall_time_s > 0.0 ? result.stopped_at_s / s.wall_time_s : 0.0;
    return result;
}

} // namespace musclesim
