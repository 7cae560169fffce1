// What one derivative evaluation and one whole study simulation cost, next to two floors measured
// in the same run: the framework floor (the same Simbody arm with a stand-in force of negligible
// cost) and the equations floor (the same four-state ODE as plain code, same Runge-Kutta-Merson).
//
//   build/bin/musclesim_simulation_benchmark        (benchmarks/run_benchmarks.sh tabulates it)
//
// Whole simulations report, as counters: steps taken and attempted, derivative evaluations, the
// real-time factor, and the error against OpenSim's accuracy-1e-9 reference at its 10 ms rows.

#include "support/ArmEquations.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/PinTreeDynamics.h"
#include "musclesim/simulation/Simulation.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace musclesim;
using SimTK::Stage;

/// Columns of OpenSim's reference run of study simulation 1 (data/simulations/paper_sim1.csv).
struct Reference {
    std::vector<double> angle, force, activation;
};

const Reference& reference() {
    static const Reference ref = [] {
        Reference r;
        std::ifstream file(std::string(MUSCLESIM_DATA_DIR) + "/simulations/paper_sim1.csv");
        std::string line;
        std::getline(file,
                     line); // header: time,excitation,activation,elbow_angle,...,fiber_force(18)
        while (std::getline(file, line)) {
            std::stringstream fields(line);
            std::vector<double> row;
            for (std::string field; std::getline(fields, field, ',');) {
                row.push_back(std::stod(field));
            }
            r.activation.push_back(row[2]);
            r.angle.push_back(row[3]);
            r.force.push_back(row[18]);
        }
        return r;
    }();
    return ref;
}

void reportErrors(benchmark::State& state, const std::vector<double>& angle,
                  const std::vector<double>& force, const std::vector<double>& activation) {
    const Reference& ref = reference();
    double e_angle = 0, e_force = 0, e_activation = 0;
    for (std::size_t i = 0; i < angle.size() && i < ref.angle.size(); ++i) {
        e_angle = std::max(e_angle, std::abs(angle[i] - ref.angle[i]));
        e_force = std::max(e_force, std::abs(force[i] - ref.force[i]));
        e_activation = std::max(e_activation, std::abs(activation[i] - ref.activation[i]));
    }
    state.counters["err_angle_rad"] = e_angle;
    state.counters["err_force_N"] = e_force;
    state.counters["err_activation"] = e_activation;
}

// ---- One derivative evaluation -----------------------------------------------------------------

/// The muscle's cost is gone: two z states with trivial derivatives and a constant tension along
/// the same two points.
class StandInForce : public SimTK::Force::Custom::Implementation {
public:
    StandInForce(const SimTK::GeneralForceSubsystem& forces, MusclePath path)
        : m_subsystem(forces.getMySubsystemIndex()), m_path(std::move(path)) {}
    void realizeTopology(SimTK::State& s) const override {
        m_z = s.allocateZ(m_subsystem, SimTK::Vector(2, 0.1));
    }
    void realizeDynamics(const SimTK::State& s) const override {
        s.updZDot(m_subsystem)[m_z] = 0.0;
        s.updZDot(m_subsystem)[m_z + 1] = 0.0;
    }
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        m_path.applyTension(s, 20.0, body_forces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
    SimTK::SubsystemIndex m_subsystem;
    MusclePath m_path;
    mutable SimTK::ZIndex m_z{0};
};

/// A neighbour of the state's y: angles +1e-4 rad, speeds +1e-3 rad/s, muscle states +1e-6.
SimTK::Vector neighbourOf(const SimTK::State& s) {
    SimTK::Vector y = s.getY();
    for (int i = 0; i < s.getNQ(); ++i) {
        y[i] += 1e-4;
    }
    for (int i = s.getNQ(); i < s.getNQ() + s.getNU(); ++i) {
        y[i] += 1e-3;
    }
    for (int i = s.getNQ() + s.getNU(); i < s.getNY(); ++i) {
        y[i] += 1e-6;
    }
    return y;
}

/// What an integrator's evaluation is: a new time and new state variables (q, u and z all
/// change at every stage of a step), so every stage from Time on is realized again, the
/// position-dependent kinematics and articulated inertias included. The state alternates
/// between the initial one and a neighbour (angles +1e-4 rad, speeds +1e-3 rad/s, fiber states
/// +1e-6): a new time alone would invalidate only Stage::Time and leave those cached.
void evaluateRepeatedly(benchmark::State& state, const SimTK::MultibodySystem& system,
                        SimTK::State s) {
    const SimTK::Vector y0 = s.getY();
    const SimTK::Vector y1 = neighbourOf(s);
    double t = 0.0;
    bool odd = false;
    for (auto _ : state) {
        s.updTime() = (t += 1e-6);
        s.updY() = (odd = !odd) ? y1 : y0; // invalidates Stage::Position and on
        system.realize(s, Stage::Acceleration);
        benchmark::DoNotOptimize(s.getUDot()[0]);
    }
}

void BM_DerivativeEvaluation_Musclesim(benchmark::State& state) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    evaluateRepeatedly(state, model.getSystem(), model.makeInitialState(true));
}

/// The same evaluation as BM_DerivativeEvaluation_Musclesim by model/PinTreeDynamics.h, what
/// musclesim's own integrators call (they set the working State's time and y only when it is
/// read: once a step at most).
void BM_DerivativeEvaluation_PinTreeDynamics(benchmark::State& state) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    std::unique_ptr<PinTreeDynamics> dynamics = PinTreeDynamics::make(model);
    SimTK::State s = model.makeInitialState(true);
    const SimTK::Vector y0 = s.getY();
    const SimTK::Vector y1 = neighbourOf(s);
    SimTK::Vector ydot(s.getNY());
    double t = 0.0;
    bool odd = false;
    for (auto _ : state) {
        const SimTK::Vector& y = (odd = !odd) ? y1 : y0;
        dynamics->evaluate(t += 1e-6, y.getContiguousScalarData(), ydot.updContiguousScalarData());
        benchmark::DoNotOptimize(ydot[0]);
    }
}

void BM_DerivativeEvaluation_FrameworkFloor(benchmark::State& state) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    const std::vector<PathPointSpec> path = spec.muscles[0].path;
    spec.muscles.clear();
    BuiltModel model(spec);
    // Add the stand-in to the built system (the model's own forces subsystem is private; a second
    // GeneralForceSubsystem is as cheap).
    SimTK::MultibodySystem& system = model.updSystem();
    SimTK::GeneralForceSubsystem forces(system);
    std::vector<PathPoint> points;
    for (const PathPointSpec& p : path) {
        points.push_back(
            {p.name, model.getBody(p.body), {p.location_m[0], p.location_m[1], p.location_m[2]}});
    }
    SimTK::Force::Custom(forces, new StandInForce(forces, MusclePath("stand-in", points)));
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    evaluateRepeatedly(state, system, s);
}

void BM_DerivativeEvaluation_EquationsFloor(benchmark::State& state) {
    const bench::ArmEquations arm(studyArmParameters());
    // Alternating between two states as evaluateRepeatedly does (angle, speed, activation,
    // fiber length).
    const bench::ArmEquations::State y0 = arm.initialState();
    const bench::ArmEquations::State y1{y0[0] + 1e-4, y0[1] + 1e-3, y0[2] + 1e-6, y0[3] + 1e-6};
    bench::ArmEquations::State dy{};
    MuscleOutputs outputs{};
    double t = 0.0;
    bool odd = false;
    for (auto _ : state) {
        arm.derivatives(t += 1e-6, (odd = !odd) ? y1 : y0, dy, outputs);
        benchmark::DoNotOptimize(dy);
    }
}

// ---- Whole 10 s simulations ---------------------------------------------------------------------

void BM_StudySim1_Musclesim(benchmark::State& state) {
    const double accuracy = std::pow(10.0, -static_cast<double>(state.range(0)) / 10.0);
    const bool interpolate = state.range(1) != 0;
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.accuracy = accuracy;
    options.interpolate_outputs = interpolate;
    options.integrator = static_cast<IntegratorKind>(state.range(2));
    SimulationResult result;
    for (auto _ : state) {
        result = simulate(model, options);
    }
    state.counters["steps"] = result.statistics.steps_taken;
    state.counters["attempted"] = result.statistics.steps_attempted;
    state.counters["evaluations"] = result.statistics.derivative_evaluations;
    state.counters["realtime_x"] = result.statistics.real_time_factor;
    reportErrors(state, result.trajectory.getColumn("elbow_angle"),
                 result.trajectory.getColumn("fiber_force"),
                 result.trajectory.getColumn("activation"));
}

/// What one Python `Model("models/study_arm.osim").simulate(t_end=10)` call does, in C++: the
/// file read once, then per run the model built from a copy of its description and simulated with
/// the app's defaults. python/benchmark_overhead.py times the Python call against this.
void BM_StudySim1_FromOsim(benchmark::State& state) {
    const ModelSpec file_spec =
        io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim");
    SimulationOptions options; // the app's defaults (Model.simulate's): auto at 1e-5
    options.integrator = kDefaultIntegrator;
    options.accuracy = kDefaultAccuracy;
    SimulationResult result;
    for (auto _ : state) {
        ModelSpec spec = file_spec;
        spec.validate();
        const BuiltModel model(spec);
        result = simulate(model, options);
    }
    state.counters["evaluations"] = result.statistics.derivative_evaluations;
}

/// The study arm with its biceps split into N identical muscles of F_o / N each: the same total
/// force and motion (to rounding), N times the muscle states. How a run's cost grows with the
/// number of muscles (time and derivative evaluations per run).
void BM_StudySim1_SplitBiceps(benchmark::State& state) {
    const auto count = static_cast<std::size_t>(state.range(0));
    ModelSpec spec = makeArmModel(studyArmParameters());
    const MuscleSpec biceps = spec.muscles.front();
    spec.muscles.clear();
    for (std::size_t k = 0; k < count; ++k) {
        MuscleSpec part = biceps;
        part.name = "biceps_" + std::to_string(k);
        part.parameters.max_isometric_force /= static_cast<double>(count);
        spec.muscles.push_back(part);
    }
    const BuiltModel model(spec);
    SimulationOptions options; // the app's defaults: auto at 1e-5
    options.integrator = kDefaultIntegrator;
    options.accuracy = kDefaultAccuracy;
    SimulationResult result;
    for (auto _ : state) {
        result = simulate(model, options);
    }
    state.counters["muscles"] = static_cast<double>(count);
    state.counters["evaluations"] = result.statistics.derivative_evaluations;
    state.counters["final_angle_rad"] = result.trajectory.getColumn("elbow_angle").back();
}

/// OpenSim's arm26 (two joints, six Thelen muscles on multi-point paths, two joint limits) and
/// the study arm (one joint, one Millard muscle), 10 s each with the same integrator and
/// accuracy, timed alternately in one process: `cost_ratio` is arm26's time over the study
/// arm's, measured in this one run. Argument: the integrator (IntegratorKind).
void BM_Arm26OverStudyArm(benchmark::State& state) {
    const BuiltModel arm26(
        io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/arm26_nowrap_steps.osim"));
    const BuiltModel study(io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim"));
    SimulationOptions options;
    options.integrator = static_cast<IntegratorKind>(state.range(0));
    options.accuracy = kDefaultAccuracy;
    double arm26_s = 0.0, study_s = 0.0;
    SimulationResult arm26_result, study_result;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        arm26_result = simulate(arm26, options);
        const auto t1 = std::chrono::steady_clock::now();
        study_result = simulate(study, options);
        const auto t2 = std::chrono::steady_clock::now();
        arm26_s += std::chrono::duration<double>(t1 - t0).count();
        study_s += std::chrono::duration<double>(t2 - t1).count();
    }
    state.counters["cost_ratio"] = arm26_s / study_s;
    state.counters["arm26_evaluations"] = arm26_result.statistics.derivative_evaluations;
    state.counters["study_evaluations"] = study_result.statistics.derivative_evaluations;
}

void BM_StudySim1_EquationsFloor(benchmark::State& state) {
    const double accuracy = std::pow(10.0, -static_cast<double>(state.range(0)));
    const bench::ArmEquations arm(studyArmParameters());
    bench::ArmEquations::Statistics stats;
    std::vector<double> angle, force, activation;
    for (auto _ : state) {
        angle.clear();
        force.clear();
        activation.clear();
        stats =
            arm.integrate(10.0, 0.01, accuracy, [&](double, const auto& y, const MuscleOutputs& o) {
                angle.push_back(y[0]);
                force.push_back(o.fiber_force_N);
                activation.push_back(o.activation);
            });
    }
    state.counters["steps"] = stats.steps;
    state.counters["attempted"] = stats.attempts;
    state.counters["evaluations"] = stats.evaluations;
    state.counters["realtime_x"] =
        benchmark::Counter(10.0, benchmark::Counter::kIsIterationInvariantRate);
    reportErrors(state, angle, force, activation);
}

BENCHMARK(BM_DerivativeEvaluation_Musclesim);
BENCHMARK(BM_DerivativeEvaluation_PinTreeDynamics);
BENCHMARK(BM_DerivativeEvaluation_FrameworkFloor);
BENCHMARK(BM_DerivativeEvaluation_EquationsFloor);
// Arguments: -10 log10(accuracy) (50: 1e-5, the default), interpolate outputs (0: every 10 ms
// sample ends a step), the integrator (IntegratorKind: 0 rk-merson ... 4 bs23, 5 bs23-rosw,
// 6 auto). Accuracy is calibrated: the same meaning for every integrator.
BENCHMARK(BM_StudySim1_Musclesim)
    ->ArgsProduct({{30, 40, 50, 60, 70, 80}, {0}, {0, 1, 2, 3, 4, 5, 6}})
    ->ArgsProduct({{30, 40, 50, 60, 70, 80}, {1}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StudySim1_FromOsim)->Unit(benchmark::kMillisecond);
// One run per repetition, for counting instructions under valgrind (python/benchmark_overhead.py).
BENCHMARK(BM_StudySim1_FromOsim)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StudySim1_SplitBiceps)->Arg(1)->Arg(2)->Arg(6)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StudySim1_EquationsFloor)->Arg(3)->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond);
// rk-merson (OpenSim's), bs23-rosw and auto (the app's default) at the default accuracy.
BENCHMARK(BM_Arm26OverStudyArm)->Arg(0)->Arg(5)->Arg(6)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
