// PinTreeDynamics, the plain-code derivative of a built model, against Simbody's realization of
// the same system (an independent implementation of the same equations: articulated-body forward
// dynamics in body frames, where PinTreeDynamics uses composite-rigid-body dynamics in Ground),
// at states far from equilibrium, on every kind of model element it covers.

#include "musclesim/model/PinTreeDynamics.h"

#include "support/ModelFiles.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/physics/reflexes/ReflexLaw.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace musclesim {
namespace {

using SimTK::Stage;
using SimTK::State;

const std::string kModels = MUSCLESIM_MODELS_DIR;

/// The largest |ẏ_plain − ẏ_Simbody| / (1 + |ẏ_Simbody|), and the same for every column of the
/// sampled row, over `samples` states drawn around
/// the model's initial state: every speed up to ±6 rad/s, every angle ±0.6 rad, activations in
/// [0.02, 1], fiber lengths ±15 %, lag states in [0, 1].
double largestDifference(const BuiltModel& model, int samples, unsigned seed) {
    std::unique_ptr<PinTreeDynamics> plain = PinTreeDynamics::make(model);
    EXPECT_NE(plain, nullptr);
    if (!plain) {
        return INFINITY;
    }
    const State initial = model.makeInitialState(true);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double largest = 0.0;
    for (int sample = 0; sample < samples; ++sample) {
        State state = initial;
        state.updTime() = 0.37 + 0.5 * sample; // across the excitation's steps
        for (const BuiltCoordinate& c : model.getCoordinates()) {
            if (!c.welded && !c.locked) {
                c.body.setOneQ(state, 0, c.body.getOneQ(state, 0) + 0.6 * unit(random));
                c.body.setOneU(state, 0, 6.0 * unit(random));
            }
        }
        for (const MuscleForce& m : model.getMuscles()) {
            if (m.getMuscle().hasActivationState()) {
                m.setActivation(state, 0.51 + 0.49 * unit(random));
            }
            if (m.getMuscle().hasFiberLengthState()) {
                m.setFiberLength(state, m.getFiberLength(state) * (1.0 + 0.15 * unit(random)));
            }
        }
        for (int z = 0; z < state.getNZ(); ++z) { // lag states (and no other) past the muscles'
            bool a_muscle_state = false;
            for (const MuscleForce& m : model.getMuscles()) {
                const int first = m.getFirstZIndex(state);
                const int muscle_only = (m.getMuscle().hasActivationState() ? 1 : 0) +
                                        (m.getMuscle().hasFiberLengthState() ? 1 : 0);
                a_muscle_state |= z >= first && z < first + muscle_only;
            }
            if (!a_muscle_state) {
                state.updZ()[z] = 0.5 + 0.5 * unit(random);
            }
        }
        model.getSystem().realize(state, Stage::Acceleration);
        const SimTK::Vector& expected = state.getYDot();
        SimTK::Vector ydot(state.getNY(), NAN);
        plain->calcDerivative(state.getTime(), state.getY().getContiguousScalarData(),
                              ydot.updContiguousScalarData());
        for (int i = 0; i < state.getNY(); ++i) {
            const double difference =
                std::abs(ydot[i] - expected[i]) / (1.0 + std::abs(expected[i]));
            EXPECT_FALSE(std::isnan(difference)) << "y[" << i << "] at sample " << sample;
            largest = std::max(largest, difference);
        }
        // The sampled row (every muscle output, the moment arms, the reflexes' parts) by plain
        // code at an unrealized copy of the state, against the row of the realized state.
        const std::vector<double> row = sampleRow(model, state);
        State unrealized = model.getSystem().getDefaultState();
        unrealized.updTime() = state.getTime();
        unrealized.updY() = state.getY();
        const std::vector<double> plain_row = sampleRow(model, *plain, unrealized);
        EXPECT_EQ(plain_row.size(), row.size());
        for (std::size_t c = 0; c < std::min(row.size(), plain_row.size()); ++c) {
            const double difference = std::abs(plain_row[c] - row[c]) / (1.0 + std::abs(row[c]));
            EXPECT_FALSE(std::isnan(difference)) << "column " << c << " at sample " << sample;
            largest = std::max(largest, difference);
        }
    }
    return largest;
}

// Simbody's forward dynamics and this one round differently; measured differences are 1.2e-15
// to 1.2e-14 (below). 1e-13 is ~8x the worst, and a wrong term (a missing velocity product, a
// gravity moment about the wrong point) is of order 1 at these speeds.
constexpr double kRounding = 1e-13;

// OpenSim's arm26: six muscles with stiff tendons, stretched up to 30 % in the sampled states
// (1e4 N each), whose torques about the shoulder cancel to a few N m: the rounding of those
// terms is 1.4e-12 of the acceleration left (measured). 1e-11 is ~7x that; a wrong term is
// still of order 1.
constexpr double kRoundingOfCancellingTorques = 1e-11;

void expectSameAsSimbody(const std::string& what, const BuiltModel& model,
                         double bound = kRounding) {
    const double largest = largestDifference(model, 40, 7u);
    std::cout << "[ measured ] " << what << ": largest relative difference " << largest << "\n";
    EXPECT_LT(largest, bound) << what;
}

TEST(PinTreeDynamics, TheStudyArmsDerivativeIsSimbodys) {
    expectSameAsSimbody("study arm", BuiltModel(makeArmModel(studyArmParameters())));
}

TEST(PinTreeDynamics, TwoFreeJointsCoupleAsInSimbody) {
    // The shoulder free too: off-diagonal mass-matrix terms and velocity products across joints.
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.joints[0].locked = false;
    spec.joints[0].default_speed_radps = 1.0;
    expectSameAsSimbody("free shoulder and elbow", BuiltModel(spec));
}

TEST(PinTreeDynamics, JointFramesTurnedOutOfThePlaneAsInSimbody) {
    // Both joints' axes off z and not parallel, gravity along no axis: a three-dimensional tree.
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.joints[0].locked = false;
    spec.joints[0].parent_frame.orientation_rad = {0.3, -0.5, 0.2};
    spec.joints[1].parent_frame.orientation_rad = {-0.4, 0.25, 0.1};
    spec.joints[1].child_frame.orientation_rad = {0.2, 0.6, -0.3};
    spec.joints[1].child_frame.translation_m = {0.01, 0.02, -0.03};
    spec.bodies[1].mass_center_m = {0.02, 0.1, -0.01};
    spec.bodies[1].inertia_kgm2 = {0.02, 0.01, 0.015, 0.002, -0.001, 0.003};
    spec.gravity_mps2 = {1.0, -9.0, 2.0};
    expectSameAsSimbody("turned frames", BuiltModel(spec));
}

TEST(PinTreeDynamics, TwoMusclesViaPointsAndALimitAsInSimbody) {
    // The flexor-extensor arm with an elbow limit that acts inside the sampled range and a limit
    // on the locked shoulder (a pin held by Motion::Steady: its q̈ stays 0).
    ModelSpec spec = io::readOsimFile(kModels + "/flexor_extensor_arm.osim");
    CoordinateLimitParameters elbow;
    elbow.lower_limit = 20.0;
    elbow.upper_limit = 100.0;
    elbow.lower_stiffness = elbow.upper_stiffness = 5.0;
    elbow.damping = 0.1;
    spec.coordinate_limits.push_back({"elbow_limit", spec.joints[1].coordinate_name, elbow});
    CoordinateLimitParameters shoulder;
    spec.coordinate_limits.push_back({"shoulder_limit", spec.joints[0].coordinate_name, shoulder});
    const BuiltModel model(spec);
    ASSERT_FALSE(model.getCoordinates().at(0).welded);
    expectSameAsSimbody("flexor and extensor with limits", model);
}

TEST(PinTreeDynamics, RigidTendonAndNoActivationDynamicsAsInSimbody) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].parameters.ignore_tendon_compliance = true;
    spec.muscles[0].parameters.ignore_activation_dynamics = true;
    expectSameAsSimbody("rigid tendon, no activation dynamics", BuiltModel(spec));
}

TEST(PinTreeDynamics, ALaggedReflexOnTheElbowAsInSimbody) {
    // Two undelayed reflexes: a stretch threshold reading the elbow through a first-order lag,
    // and SCONE's muscle reflex reading the fiber and tendon; the summed excitation bounded.
    ModelSpec spec = makeArmModel(studyArmParameters());
    StretchThresholdLaw::Parameters law;
    law.coordinate = spec.joints[1].coordinate_name;
    law.stretch_sign = -1.0;
    law.gain = 2.0;
    law.threshold_rad = 1.0;
    law.velocity_sensitivity_s = 0.1;
    spec.muscles[0].reflexes.push_back(
        {"stretch", std::make_shared<StretchThresholdLaw>(law), 0.0, 0.03});
    MuscleReflexLaw::Parameters scone;
    scone.KL = 0.5;
    scone.KV = 0.2;
    scone.KF = 0.3;
    spec.muscles[0].reflexes.push_back(
        {"scone", std::make_shared<MuscleReflexLaw>(scone), 0.0, 0.0});
    spec.muscles[0].excitation_clamp = ExcitationClamp::ZeroToOne;
    expectSameAsSimbody("lagged reflex", BuiltModel(spec));
}

/// True if some reflex of `spec` senses through a transmission delay (its history lives in the
/// State, which PinTreeDynamics does not keep).
bool hasDelayedReflex(const ModelSpec& spec) {
    for (const MuscleSpec& muscle : spec.muscles) {
        for (const ReflexSpec& reflex : muscle.reflexes) {
            if (reflex.delay_s > 0.0) {
                return true;
            }
        }
    }
    return false;
}

TEST(PinTreeDynamics, EveryModelFileRunsAlikeThroughBothEngines) {
    // Every model musclesim ships or compares with OpenSim (every force element and controller
    // kind the reader builds: muscles, joint limits, each function, controls files, reflexes),
    // through the plain-code derivative and Simbody's realization. A model it cannot compute
    // must be one PinTreeDynamics documents refusing (a delayed reflex), never a silent gap.
    const std::vector<std::string> files = test::everyModelFile();
    ASSERT_GE(files.size(), 14u); // models/ (4) and data/ (osim, simulations_t2, reflex)
    int compared = 0;
    for (const std::string& file : files) {
        const ModelSpec spec = io::readOsimFile(file);
        const BuiltModel model(spec);
        if (!PinTreeDynamics::make(model)) {
            EXPECT_TRUE(hasDelayedReflex(spec)) << file << ": refused without a documented reason";
            continue;
        }
        const bool arm26 = std::filesystem::path(file).filename().string().rfind("arm26", 0) == 0;
        expectSameAsSimbody(file, model, arm26 ? kRoundingOfCancellingTorques : kRounding);
        ++compared;
    }
    EXPECT_GE(compared, static_cast<int>(files.size()) - 1) << "only spastic_arm.osim is delayed";
}

TEST(PinTreeDynamics, WhatItDoesNotComputeIsLeftToSimbody) {
    ModelSpec delayed = makeArmModel(studyArmParameters());
    StretchThresholdLaw::Parameters law;
    law.coordinate = delayed.joints[1].coordinate_name;
    delayed.muscles[0].reflexes.push_back(
        {"reflex", std::make_shared<StretchThresholdLaw>(law), 0.03, 0.0});
    EXPECT_EQ(PinTreeDynamics::make(BuiltModel(delayed)), nullptr);
}

TEST(PinTreeDynamics, AFailedMuscleSolveIsAFailedEvaluation) {
    // A non-finite fiber length: Simbody's realization throws (MuscleSolveError), and the plain
    // code's evaluation fails the same way (the integrator then rejects the step).
    const BuiltModel model(makeArmModel(studyArmParameters()));
    std::unique_ptr<PinTreeDynamics> plain = PinTreeDynamics::make(model);
    ASSERT_NE(plain, nullptr);
    State state = model.makeInitialState(true);
    SimTK::Vector y = state.getY();
    SimTK::Vector ydot(y.size());
    const int fiber = state.getZStart() + model.getMuscles()[0].getFirstZIndex(state) + 1;
    y[fiber] = NAN; // what a trial stage that diverged hands the muscle
    state.updY() = y;
    bool simbody_ok = true;
    try {
        model.getSystem().realize(state, Stage::Acceleration);
    } catch (const std::exception&) {
        simbody_ok = false;
    }
    EXPECT_FALSE(simbody_ok); // what this test is about
    EXPECT_FALSE(plain->evaluate(0.0, y.getContiguousScalarData(), ydot.updContiguousScalarData()));
    EXPECT_THROW(
        plain->calcDerivative(0.0, y.getContiguousScalarData(), ydot.updContiguousScalarData()),
        MuscleSolveError);
}

TEST(PinTreeDynamics, ASampleAtTheLastEvaluatedPointIsThatPointsAndNoOther) {
    // calcOutputs reuses the last evaluation only at exactly its (t, y): a sample there reads the
    // same solution as one computed afresh, and a sample anywhere else is recomputed.
    const BuiltModel model(makeArmModel(studyArmParameters()));
    std::unique_ptr<PinTreeDynamics> plain = PinTreeDynamics::make(model);
    ASSERT_NE(plain, nullptr);
    const State state = model.makeInitialState(true);
    SimTK::Vector y1 = state.getY(), y2 = state.getY(), ydot(y1.size());
    const int fiber = state.getZStart() + model.getMuscles()[0].getFirstZIndex(state) + 1;
    y2[fiber] *= 1.05; // a stretched tendon: a different tendon force
    const double* p1 = y1.getContiguousScalarData();
    const double* p2 = y2.getContiguousScalarData();
    plain->calcOutputs(0.5, p1);
    const double fresh_N = plain->getMuscleSolution(0).outputs.tendon_force_N;
    plain->calcDerivative(0.5, p2, ydot.updContiguousScalarData());
    const double at_y2_N = plain->getMuscleSolution(0).outputs.tendon_force_N;
    ASSERT_NE(at_y2_N, fresh_N);
    plain->calcOutputs(0.5, p1); // after an evaluation elsewhere: recomputed
    EXPECT_EQ(plain->getMuscleSolution(0).outputs.tendon_force_N, fresh_N);
    plain->calcDerivative(0.5, p1, ydot.updContiguousScalarData());
    plain->calcOutputs(0.5, p1); // at the evaluated point: the same solution
    EXPECT_EQ(plain->getMuscleSolution(0).outputs.tendon_force_N, fresh_N);
    plain->calcDerivative(0.5, p2, ydot.updContiguousScalarData());
    const double excitation_at_0_5 = plain->getMuscleSolution(0).excitation;
    plain->calcOutputs(0.6, p2); // the same y at another time: recomputed (the step has begun)
    EXPECT_GT(plain->getMuscleSolution(0).excitation, excitation_at_0_5);
    plain->calcOutputs(0.5, p1);
    y1[fiber] = NAN; // a failed evaluation (its solution half-written) leaves nothing to reuse
    EXPECT_FALSE(plain->evaluate(0.5, p1, ydot.updContiguousScalarData()));
    y1[fiber] = state.getY()[fiber];
    plain->calcOutputs(0.5, p1);
    EXPECT_EQ(plain->getMuscleSolution(0).outputs.tendon_force_N, fresh_N);
    EXPECT_EQ(plain->getMuscleSolution(0).outputs.fiber_length_m, y1[fiber]); // (NaN if reused)
}

/// The largest differences in elbow angle [rad] and fiber force [N] between study simulation 1
/// by plain code and by realization, with `kind` at the default accuracy, and both runs'
/// evaluation counts.
struct RunDifference {
    double angle_rad, force_N;
    int plain_evaluations, realized_evaluations;
};
RunDifference compareStudyRuns(IntegratorKind kind) {
    const ModelSpec spec = io::readOsimFile(kModels + "/study_arm.osim");
    const BuiltModel model(spec);
    SimulationOptions options;
    options.integrator = kind;
    const SimulationResult plain = simulate(model, options);
    options.evaluate_by_pin_tree_dynamics = false;
    const SimulationResult realized = simulate(model, options);
    EXPECT_TRUE(plain.completed);
    EXPECT_TRUE(realized.completed);
    const Trajectory& a = plain.trajectory;
    const Trajectory& b = realized.trajectory;
    EXPECT_EQ(a.getNumRows(), b.getNumRows());
    RunDifference d{0.0, 0.0, plain.statistics.derivative_evaluations,
                    realized.statistics.derivative_evaluations};
    const std::size_t angle_column = a.findColumn("elbow_angle");
    const std::size_t force_column = a.findColumn("fiber_force");
    for (std::size_t r = 0; r < std::min(a.getNumRows(), b.getNumRows()); ++r) {
        d.angle_rad =
            std::max(d.angle_rad, std::abs(a.get(r, angle_column) - b.get(r, angle_column)));
        d.force_N = std::max(d.force_N, std::abs(a.get(r, force_column) - b.get(r, force_column)));
    }
    std::cout << "[ measured ] " << toString(kind) << ": largest differences: elbow angle "
              << d.angle_rad << " rad, fiber force " << d.force_N << " N; evaluations "
              << d.plain_evaluations << " vs " << d.realized_evaluations << "\n";
    return d;
}

TEST(PinTreeDynamics, AStudyRunMatchesTheRealizingRun) {
    // Study simulation 1 at the default settings both ways: the derivatives agree to rounding,
    // and so do the runs, step for step (the same evaluations). Bounds: ~10x the measured
    // differences (2.8e-12 rad, 4e-8 N); OpenSim's own error at this setting is 1.1e-7 rad.
    const RunDifference d = compareStudyRuns(IntegratorKind::Automatic);
    EXPECT_LT(d.angle_rad, 3e-11);
    EXPECT_LT(d.force_N, 4e-7);
    EXPECT_EQ(d.plain_evaluations, d.realized_evaluations);
}

TEST(PinTreeDynamics, ABs23RunStaysWithinItsErrorOfTheRealizingRun) {
    // bs23 alone takes ~2,100 steps at the edge of its stability: there a rounding difference
    // can turn one step's accept into a reject (measured: 7,024 against 6,970 evaluations), and
    // the runs then part by their integration error. Bounds: the angle ~10x the measured
    // 1.8e-9 rad; the force twice bs23's own error from OpenSim's exact run (1.1e-4 N, each run
    // is within it; measured 7.9e-5 N).
    const RunDifference d = compareStudyRuns(IntegratorKind::BogackiShampine);
    EXPECT_LT(d.angle_rad, 2e-8);
    EXPECT_LT(d.force_N, 2.2e-4);
}

} // namespace
} // namespace musclesim
