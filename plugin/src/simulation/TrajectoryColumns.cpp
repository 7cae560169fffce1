#include "musclesim/simulation/TrajectoryColumns.h"

#include "musclesim/simbody/PrescribedAngleMotion.h"

#include <cstddef>
#include <vector>

namespace musclesim {

using SimTK::State;

namespace {

/// How a muscle column is labelled in OpenSim.
enum class LabelKind { Output, PathOutput };

using Getter = double (*)(const MuscleSolution&);

struct MuscleColumn {
    const char* name; // the short (CSV) name
    LabelKind kind;
    const char* opensim_name; // the output's name in OpenSim
    Getter get;
};

// Before the coordinates (the reference data's order).
const MuscleColumn kLeadingColumns[] = {
    {"excitation", LabelKind::Output, "excitation",
     [](const MuscleSolution& s) { return s.excitation; }},
    {"activation", LabelKind::Output, "activation",
     [](const MuscleSolution& s) { return s.outputs.activation; }},
};

// After the coordinates; the moment arms follow tendon_force.
const MuscleColumn kColumnsBeforeMomentArm[] = {
    {"mtu_length", LabelKind::PathOutput, "length",
     [](const MuscleSolution& s) { return s.path.length_m; }},
    {"fiber_length", LabelKind::Output, "fiber_length",
     [](const MuscleSolution& s) { return s.outputs.fiber_length_m; }},
    {"normalized_fiber_length", LabelKind::Output, "normalized_fiber_length",
     [](const MuscleSolution& s) { return s.outputs.normalized_fiber_length; }},
    {"fiber_velocity", LabelKind::Output, "fiber_velocity",
     [](const MuscleSolution& s) { return s.outputs.fiber_velocity_mps; }},
    {"normalized_fiber_velocity", LabelKind::Output, "normalized_fiber_velocity",
     [](const MuscleSolution& s) { return s.outputs.normalized_fiber_velocity; }},
    {"pennation_angle", LabelKind::Output, "pennation_angle",
     [](const MuscleSolution& s) { return s.outputs.pennation_angle_rad; }},
    {"tendon_length", LabelKind::Output, "tendon_length",
     [](const MuscleSolution& s) { return s.outputs.tendon_length_m; }},
    {"tendon_strain", LabelKind::Output, "tendon_strain",
     [](const MuscleSolution& s) { return s.outputs.tendon_strain; }},
    {"active_force_length_multiplier", LabelKind::Output, "active_force_length_multiplier",
     [](const MuscleSolution& s) { return s.outputs.active_force_length_multiplier; }},
    {"force_velocity_multiplier", LabelKind::Output, "force_velocity_multiplier",
     [](const MuscleSolution& s) { return s.outputs.force_velocity_multiplier; }},
    {"passive_force_multiplier", LabelKind::Output, "passive_force_multiplier",
     [](const MuscleSolution& s) { return s.outputs.passive_force_multiplier; }},
    {"active_fiber_force", LabelKind::Output, "active_fiber_force",
     [](const MuscleSolution& s) { return s.outputs.active_fiber_force_N; }},
    {"passive_fiber_force", LabelKind::Output, "passive_fiber_force",
     [](const MuscleSolution& s) { return s.outputs.passive_fiber_force_N; }},
    {"fiber_force", LabelKind::Output, "fiber_force",
     [](const MuscleSolution& s) { return s.outputs.fiber_force_N; }},
    {"tendon_force", LabelKind::Output, "tendon_force",
     [](const MuscleSolution& s) { return s.outputs.tendon_force_N; }},
};

// After the moment arms.
const MuscleColumn kColumnsAfterMomentArm[] = {
    {"passive_fiber_elastic_force", LabelKind::Output, "passive_fiber_elastic_force",
     [](const MuscleSolution& s) { return s.outputs.passive_fiber_elastic_force_N; }},
    {"passive_fiber_damping_force", LabelKind::Output, "passive_fiber_damping_force",
     [](const MuscleSolution& s) { return s.outputs.passive_fiber_damping_force_N; }},
    {"activation_derivative", LabelKind::Output, "activation_derivative",
     [](const MuscleSolution& s) { return s.activation_derivative_per_s; }},
    {"mtu_lengthening_speed", LabelKind::PathOutput, "lengthening_speed",
     [](const MuscleSolution& s) { return s.path.lengthening_speed_mps; }},
    {"fiber_force_along_tendon", LabelKind::Output, "fiber_force_along_tendon",
     [](const MuscleSolution& s) { return s.outputs.fiber_force_along_tendon_N; }},
};

std::vector<const BuiltCoordinate*> unlockedCoordinates(const BuiltModel& model) {
    std::vector<const BuiltCoordinate*> result;
    for (const BuiltCoordinate& c : model.getCoordinates()) {
        if (!c.locked) {
            result.push_back(&c);
        }
    }
    return result;
}

struct Columns {
    std::vector<std::string> names, labels;
    void add(std::string name, std::string label) {
        names.push_back(std::move(name));
        labels.push_back(std::move(label));
    }
};

template <std::size_t N>
void addMuscleColumns(Columns& columns, const std::string& prefix, const std::string& muscle,
                      const MuscleColumn (&list)[N]) {
    for (const MuscleColumn& c : list) {
        columns.add(prefix + c.name, c.kind == LabelKind::PathOutput
                                         ? "/forceset/" + muscle + "/path|" + c.opensim_name
                                         : "/forceset/" + muscle + "|" + c.opensim_name);
    }
}

template <std::size_t N>
void appendMuscleValues(std::vector<double>& row, const MuscleSolution& solution,
                        const MuscleColumn (&list)[N]) {
    for (const MuscleColumn& c : list) {
        row.push_back(c.get(solution));
    }
}

} // namespace

Trajectory makeTrajectory(const BuiltModel& model) {
    const auto coordinates = unlockedCoordinates(model);
    const bool several_muscles = model.getMuscles().size() > 1;
    auto prefixOf = [&](const MuscleForce& m) {
        return several_muscles ? m.getName() + "." : std::string();
    };
    Columns columns;
    columns.add("time", "time");
    for (const MuscleForce& m : model.getMuscles()) {
        addMuscleColumns(columns, prefixOf(m), m.getName(), kLeadingColumns);
    }
    for (const BuiltCoordinate* c : coordinates) {
        const std::string base = "/jointset/" + c->joint_name + "/" + c->coordinate_name;
        columns.add(c->joint_name + "_angle", base + "/value");
        columns.add(c->joint_name + "_speed", base + "/speed");
    }
    for (const MuscleForce& m : model.getMuscles()) {
        addMuscleColumns(columns, prefixOf(m), m.getName(), kColumnsBeforeMomentArm);
        for (const BuiltCoordinate* c : coordinates) {
            columns.add(prefixOf(m) + "moment_arm" +
                            (coordinates.size() > 1 ? "_" + c->joint_name : std::string()),
                        "/forceset/" + m.getName() + "|moment_arm_" + c->coordinate_name);
        }
        addMuscleColumns(columns, prefixOf(m), m.getName(), kColumnsAfterMomentArm);
    }
    // Each reflex's part of its muscle's excitation, after OpenSim's columns (the excitation
    // column is the total).
    for (const MuscleForce& m : model.getMuscles()) {
        for (int k = 0; k < m.getNumReflexes(); ++k) {
            const std::string& reflex = m.getReflex(k).name;
            columns.add(prefixOf(m) + "reflex_" + reflex,
                        "/forceset/" + m.getName() + "|reflex_" + reflex);
        }
    }
    // The torque a prescribed angle's motor applies (musclesim's, OpenSim has no such output).
    for (const BuiltCoordinate* c : coordinates) {
        if (c->prescribed) {
            columns.add(c->joint_name + "_motion_torque",
                        "/jointset/" + c->joint_name + "/" + c->coordinate_name + "|motion_torque");
        }
    }
    return Trajectory(columns.names, columns.labels);
}

std::vector<double> sampleRow(const BuiltModel& model, const State& state) {
    return RowSampler(model, nullptr).sample(state);
}

std::vector<double> sampleRow(const BuiltModel& model, PinTreeDynamics& dynamics,
                              const State& state) {
    return RowSampler(model, &dynamics).sample(state);
}

RowSampler::RowSampler(const BuiltModel& model, PinTreeDynamics* dynamics)
    : m_model(model), m_dynamics(dynamics), m_coordinates(unlockedCoordinates(model)) {}

const std::vector<double>& RowSampler::sample(const State& state) {
    SampleValues& values = m_values;
    values.time_s = state.getTime();
    values.angles_rad.clear();
    values.speeds_radps.clear();
    values.solutions.clear();
    values.moment_arms_m.clear();
    values.motion_torques_Nm.clear();
    if (m_dynamics) {
        m_dynamics->calcOutputs(state.getTime(), state.getY().getContiguousScalarData());
    }
    for (const BuiltCoordinate* c : m_coordinates) {
        values.angles_rad.push_back(c->body.getOneQ(state, 0));
        values.speeds_radps.push_back(c->body.getOneU(state, 0));
        if (c->prescribed) { // (never with plain code: PinTreeDynamics::make refuses it)
            values.motion_torques_Nm.push_back(calcPrescribedMotionTorque(c->body, state));
        }
    }
    for (std::size_t k = 0; k < m_model.getMuscles().size(); ++k) {
        const MuscleForce& m = m_model.getMuscles()[k];
        const int muscle = static_cast<int>(k);
        values.solutions.push_back(m_dynamics ? &m_dynamics->getMuscleSolution(muscle)
                                              : &m.getSolution(state)); // solves unless realized
        for (const BuiltCoordinate* c : m_coordinates) {
            values.moment_arms_m.push_back(m_dynamics ? m_dynamics->getMomentArm(muscle, *c)
                                                      : m.calcMomentArm(state, c->body));
        }
    }
    assembleRow(m_model, values, m_row);
    return m_row;
}

void assembleRow(const BuiltModel& model, const SampleValues& values, std::vector<double>& row) {
    const std::size_t num_coordinates = values.angles_rad.size();
    row.clear();
    row.push_back(values.time_s);
    for (const MuscleSolution* solution : values.solutions) {
        appendMuscleValues(row, *solution, kLeadingColumns);
    }
    for (std::size_t c = 0; c < num_coordinates; ++c) {
        row.push_back(values.angles_rad[c]);
        row.push_back(values.speeds_radps[c]);
    }
    for (std::size_t k = 0; k < values.solutions.size(); ++k) {
        appendMuscleValues(row, *values.solutions[k], kColumnsBeforeMomentArm);
        for (std::size_t c = 0; c < num_coordinates; ++c) {
            row.push_back(values.moment_arms_m[k * num_coordinates + c]);
        }
        appendMuscleValues(row, *values.solutions[k], kColumnsAfterMomentArm);
    }
    for (std::size_t k = 0; k < values.solutions.size(); ++k) {
        for (int r = 0; r < model.getMuscles()[k].getNumReflexes(); ++r) {
            row.push_back(values.solutions[k]->reflex_excitations[static_cast<std::size_t>(r)]);
        }
    }
    row.insert(row.end(), values.motion_torques_Nm.begin(), values.motion_torques_Nm.end());
}

SimTK::Stage getSampleStage(const BuiltModel& model) {
    for (const BuiltCoordinate* c : unlockedCoordinates(model)) {
        if (c->prescribed) {
            return SimTK::Stage::Acceleration; // sampleRow's calcPrescribedMotionTorque
        }
    }
    return SimTK::Stage::Velocity; // the muscles are solved by sampleRow (realizeOutputs)
}

std::vector<std::string> findJointNames(const Trajectory& trajectory) {
    const auto& names = trajectory.getColumnNames();
    const auto& labels = trajectory.getOpenSimLabels();
    const std::string kSuffix = "_angle";
    std::vector<std::string> joints;
    for (std::size_t c = 0; c < names.size(); ++c) {
        const std::string& label = labels[c];
        const bool coordinate = label.rfind("/jointset/", 0) == 0 && label.size() > 6 &&
                                label.compare(label.size() - 6, 6, "/value") == 0;
        const std::string& name = names[c];
        if (coordinate && name.size() > kSuffix.size() &&
            name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0) {
            joints.push_back(name.substr(0, name.size() - kSuffix.size()));
        }
    }
    return joints;
}

std::string findFirstJointName(const Trajectory& trajectory) {
    const std::vector<std::string> joints = findJointNames(trajectory);
    return joints.empty() ? "" : joints.front();
}

std::vector<std::string> findMuscleColumns(const Trajectory& trajectory,
                                           const std::string& output) {
    std::vector<std::string> columns;
    const auto& names = trajectory.getColumnNames();
    const auto& labels = trajectory.getOpenSimLabels();
    for (std::size_t c = 0; c < names.size(); ++c) {
        const std::string& name = names[c];
        const bool muscle_output = labels[c].rfind("/forceset/", 0) == 0;
        const bool prefixed =
            name.size() > output.size() + 1 &&
            name.compare(name.size() - output.size(), output.size(), output) == 0 &&
            name[name.size() - output.size() - 1] == '.';
        if (muscle_output && (name == output || prefixed)) {
            columns.push_back(name);
        }
    }
    return columns;
}

} // namespace musclesim
