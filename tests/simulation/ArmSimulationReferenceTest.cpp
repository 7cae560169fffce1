// Whole simulations against OpenSim 4.5.2: the README arm and the study's three simulations, and
// the study's arm under five other excitation functions (PiecewiseLinearFunction,
// PiecewiseConstantFunction, SimmSpline, a cubic GCVSpline, Sine) and a controls file, 10 s each at
// integrator accuracy 1e-9 (Runge-Kutta-Merson), compared at every row kept in data/simulations/
// and data/simulations_t2/ (every 10 ms).

#include "support/CsvTable.h"
#include "support/WorstDifference.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

struct SimulationCase {
    std::string file;
    ArmParameters arm;
    bool from_osim; // read <osim folder>/<file>.osim (as OpenSim wrote it) instead of inline
    std::string osim_folder = "osim";             // under data/
    std::string reference_folder = "simulations"; // under data/
    /// The excitation's bound when it is not a function of time alone (a reflex reads the
    /// state, so the excitation carries the state's error); 0: the table's.
    double excitation_bound = 0.0;
    /// The model file when it is not <osim folder>/<file>.osim: one of models/.
    std::string model_path = "";
};

std::ostream& operator<<(std::ostream& out, const SimulationCase& c) {
    return out << c.file;
}

std::vector<SimulationCase> cases(bool from_osim) {
    ArmParameters sim2 = studyArmParameters(), sim3 = studyArmParameters();
    sim2.excitation = studyExcitation(2);
    sim3.excitation = studyExcitation(3);
    // OpenSim wrote the first two as models/readme_arm.osim and models/study_arm.osim.
    SimulationCase readme{"readme_arm", readmeArmParameters(), from_osim};
    readme.model_path = test::modelPath("readme_arm.osim");
    SimulationCase sim1{"paper_sim1", studyArmParameters(), from_osim};
    sim1.model_path = test::modelPath("study_arm.osim");
    return {readme, sim1, {"paper_sim2", sim2, from_osim}, {"paper_sim3", sim3, from_osim}};
}

/// The study's arm as OpenSim wrote it with each function in its PrescribedController, and with
/// a controls file (controls.sto beside the model, read with the default interpolation_method 1),
/// and with a CoordinateLimitForce on the elbow (limits 70 and 105 degrees) it runs into.
std::vector<SimulationCase> functionsControlsAndLimitsCases() {
    std::vector<SimulationCase> result;
    for (const char* file : {"piecewise_linear", "piecewise_constant", "simm_spline", "gcv_cubic",
                             "sine", "controls_file_linear", "coordinate_limit"}) {
        result.push_back({file, studyArmParameters(), true, "simulations_t2", "simulations_t2"});
    }
    return result;
}

/// The study's arm and simulation 1's step with OpenSim's example ToyReflexController (gain 2)
/// on the biceps: the excitation is the step plus the reflex. Measured: excitation 1.9e-9 (at
/// 0.15 s, the reflex's fastest change), so its bound is 2e-8, ~10x; the other columns stay
/// inside the table's bounds (angle 3.4e-9 rad, activation 1.4e-8, force 7.5e-7 N).
std::vector<SimulationCase> reflexCases() {
    SimulationCase toy{"toy_reflex", studyArmParameters(), true, "reflex", "reflex"};
    toy.excitation_bound = 2e-8;
    return {toy};
}

struct Tolerance {
    const char* column;
    double promised; // the agreement a whole run at accuracy 1e-9 must reach
    double reached;  // this test's bound: ~10x the worst error measured over the four runs
};

// Measured worst over the four runs: elbow angle 1.8e-9 rad, activation 4.5e-9, fiber length
// 5.4e-10 m, fiber and tendon force 1.5e-6 N, fiber velocity 1.4e-7 m/s (all on the README arm) --
// the size of OpenSim's own reproducibility (5.5e-9 rad, 2.3e-8, 1.4e-9 m, 3.6e-6 N:
// data/README.md). The bounds are ~10x the measured errors, well inside the promised ones.
// The five excitation-function runs stay inside them (worst: SimmSpline, 2.9e-9 rad, activation
// 1.9e-8, 3.0e-10 m, 1.1e-6 N, around its fastest rise at ~3 s; excitations equal to the bit).
constexpr Tolerance kTolerances[] = {
    {"elbow_angle", 1e-5, 2e-8},      {"activation", 3e-7, 5e-8},   {"fiber_length", 1e-7, 6e-9},
    {"fiber_force", 1e-4, 2e-5},      {"tendon_force", 1e-4, 2e-5}, {"elbow_speed", 1e-4, 1e-7},
    {"mtu_length", 1e-7, 6e-9},       {"moment_arm", 1e-7, 2e-9},   {"excitation", 1e-12, 1e-15},
    {"fiber_velocity", 1e-5, 1.5e-6},
};

constexpr bool reachedWithinPromised() {
    for (const Tolerance& t : kTolerances) {
        if (t.reached > t.promised) {
            return false;
        }
    }
    return true;
}
static_assert(reachedWithinPromised(), "a bound looser than promised");

class ArmSimulationReference : public ::testing::TestWithParam<SimulationCase> {};

TEST_P(ArmSimulationReference, MatchesOpenSimOverTenSecondsAtAccuracy1e9) {
    const SimulationCase& c = GetParam();
    const auto reference =
        test::CsvTable::read(test::dataPath(c.reference_folder + "/" + c.file + ".csv"));
    const BuiltModel model(
        c.from_osim ? io::readOsimFile(c.model_path.empty()
                                           ? test::dataPath(c.osim_folder + "/" + c.file + ".osim")
                                           : c.model_path)
                    : makeArmModel(c.arm));
    SimulationOptions options;
    options.t_end_s = 10.0;
    options.output_interval_s = 0.01; // the rows kept in data/
    options.accuracy = 1e-9;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.trajectory.getNumRows(), reference.getNumRows());
    // The same columns, in the same order, as OpenSim's tables (the .csv format), then a
    // reflex's part of the excitation if the model has one.
    const auto& names = result.trajectory.getColumnNames();
    ASSERT_GE(names.size(), reference.getColumnNames().size());
    EXPECT_EQ(
        std::vector<std::string>(names.begin(), names.begin() + reference.getColumnNames().size()),
        reference.getColumnNames());
    EXPECT_TRUE(result.warnings.empty());

    const auto times = result.trajectory.getColumn("time");
    const auto reference_times = reference.getColumn("time");
    for (std::size_t i = 0; i < times.size(); ++i) {
        ASSERT_NEAR(times[i], reference_times[i], 1e-12);
    }
    for (Tolerance t : kTolerances) {
        if (std::string(t.column) == "excitation" && c.excitation_bound > 0.0) {
            t.reached = c.excitation_bound;
        }
        const auto ours = result.trajectory.getColumn(t.column);
        const auto theirs = reference.getColumn(t.column);
        const test::WorstDifference d = test::worstDifference(ours, theirs);
        const double worst = d.value;
        const std::size_t worst_row = d.row;
        EXPECT_LE(worst, t.reached) << t.column << " worst at t = " << times[worst_row];
        std::cout << "[ measured ] " << c.file << " " << t.column << ": max |error| " << worst
                  << " at t = " << times[worst_row] << " s\n";
    }
    std::cout << "[ measured ] " << c.file << ": " << result.statistics.steps_taken << " steps ("
              << result.statistics.steps_attempted << " attempted), "
              << result.statistics.derivative_evaluations << " evaluations, "
              << result.statistics.wall_time_s << " s\n";
}

std::string caseName(const ::testing::TestParamInfo<SimulationCase>& param_info) {
    return param_info.param.file;
}

INSTANTIATE_TEST_SUITE_P(BuiltInline, ArmSimulationReference, ::testing::ValuesIn(cases(false)),
                         caseName);
// The .osim files OpenSim itself wrote for the same runs, read by musclesim's reader.
INSTANTIATE_TEST_SUITE_P(ReadFromOsim, ArmSimulationReference, ::testing::ValuesIn(cases(true)),
                         caseName);
INSTANTIATE_TEST_SUITE_P(FunctionsControlsAndLimits, ArmSimulationReference,
                         ::testing::ValuesIn(functionsControlsAndLimitsCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Reflexes, ArmSimulationReference, ::testing::ValuesIn(reflexCases()),
                         caseName);

} // namespace
} // namespace musclesim
