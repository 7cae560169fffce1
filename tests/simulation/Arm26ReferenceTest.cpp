// OpenSim's arm26 (two CustomJoints, six Thelen2003Muscles on multi-point paths over two bodies)
// without its wrap objects, run whole against OpenSim 4.5.2: 3 s at integrator accuracy 1e-9
// (Runge-Kutta-Merson), the flexors then the extensors stepped up, two CoordinateLimitForces,
// compared at every row kept in data/arm26/arm26_nowrap_steps.csv (every 10 ms).

#include "support/CsvTable.h"
#include "support/WorstDifference.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

namespace musclesim {
namespace {

struct Compared {
    std::string ours;   ///< musclesim's column
    std::string theirs; ///< OpenSim's column
    double bound;       ///< in the column's unit
};

// Measured worst over the run (musclesim at accuracy 1e-9 against OpenSim at accuracy 1e-9):
// shoulder 4.6e-8 rad, elbow 3.3e-8 rad, speeds 7.5e-7 and 1.9e-6 rad/s, activations 2.0e-10,
// path lengths 1.7e-9 m, fiber lengths 3.3e-9 m, fiber velocities 1.4e-6 m/s, tendon forces
// 8.0e-4 N. Two runs of the same equations at this accuracy
// differ by their step sequences: the fiber lengths by the integrator's 1e-9 relative error, and
// the tendon forces by that times a tendon stiffness of up to 1e6 N/m (BRA: 51.9 F_o / l_s). The
// bounds are ~10x those.
std::vector<Compared> compared() {
    std::vector<Compared> columns = {
        {"r_shoulder_angle", "r_shoulder_elev", 5e-7},
        {"r_elbow_angle", "r_elbow_flex", 4e-7},
        {"r_shoulder_speed", "r_shoulder_elev.speed", 8e-6},
        {"r_elbow_speed", "r_elbow_flex.speed", 2e-5},
    };
    for (const char* m : {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"}) {
        const std::string muscle = m;
        columns.push_back({muscle + ".activation", muscle + ".activation", 2e-9});
        columns.push_back({muscle + ".fiber_length", muscle + ".fiber_length", 4e-8});
        columns.push_back({muscle + ".tendon_force", muscle + ".tendon_force", 8e-3});
        columns.push_back({muscle + ".mtu_length", muscle + ".mtu_length", 2e-8});
        columns.push_back({muscle + ".fiber_velocity", muscle + ".fiber_velocity", 1.5e-5});
    }
    return columns;
}

TEST(Arm26Reference, MatchesOpenSimOverThreeSecondsAtAccuracy1e9) {
    const auto reference = test::CsvTable::read(test::dataPath("arm26/arm26_nowrap_steps.csv"));
    const BuiltModel model(io::readOsimFile(test::dataPath("arm26/arm26_nowrap_steps.osim")));
    SimulationOptions options;
    options.t_end_s = 3.0;
    options.output_interval_s = 0.01; // the rows kept in data/
    options.accuracy = 1e-9;
    options.integrator = IntegratorKind::RungeKuttaMerson;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.trajectory.getNumRows(), reference.getNumRows());
    const auto times = result.trajectory.getColumn("time");
    for (const Compared& c : compared()) {
        const auto ours = result.trajectory.getColumn(c.ours);
        const auto theirs = reference.getColumn(c.theirs);
        const test::WorstDifference d = test::worstDifference(ours, theirs);
        const double worst = d.value;
        const std::size_t worst_row = d.row;
        EXPECT_LE(worst, c.bound) << c.ours << " worst at t = " << times[worst_row];
        std::cout << "[ measured ] arm26 " << c.ours << ": max |error| " << worst
                  << " at t = " << times[worst_row] << " s\n";
    }
}

} // namespace
} // namespace musclesim
