// Running a forward-tool setup (io/ForwardTool.h): the model with the tool's controllers, its
// initial state from the states file, every integrator step recorded, the three result files.

#include "ForwardSetupDocument.h"
#include "OsimDocument.h"

#include "musclesim/io/ForwardTool.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/Sto.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/support/Log.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace musclesim::io {

using SimTK::State;

namespace {

/// One state variable of the model as OpenSim names it and where musclesim keeps it.
struct StateVariable {
    std::string path; ///< "/jointset/r_elbow/r_elbow_flex/value"
    enum class Kind { CoordinateValue, CoordinateSpeed, MuscleState } kind;
    const BuiltCoordinate* coordinate = nullptr;
    const MuscleForce* muscle = nullptr;
    int muscle_state = 0; ///< 0 the first of the muscle's states (getFirstZIndex), 1 the next
    bool rotational = true;
};

/// The model's state variables in OpenSim's order: each joint's coordinate (value, speed) in
/// the JointSet's order, then each muscle's activation and fiber length in the ForceSet's.
std::vector<StateVariable> listStateVariables(const BuiltModel& model) {
    std::vector<StateVariable> states;
    for (const PinJointSpec& joint : model.getSpec().joints) {
        for (const BuiltCoordinate& c : model.getCoordinates()) {
            if (c.coordinate_name == joint.coordinate_name) {
                const std::string base = "/jointset/" + joint.name + "/" + c.coordinate_name;
                states.push_back({base + "/value", StateVariable::Kind::CoordinateValue, &c});
                states.push_back({base + "/speed", StateVariable::Kind::CoordinateSpeed, &c});
            }
        }
    }
    for (const MuscleForce& m : model.getMuscles()) {
        int index = 0;
        const std::string base = "/forceset/" + m.getName();
        if (m.getMuscle().hasActivationState()) {
            states.push_back(
                {base + "/activation", StateVariable::Kind::MuscleState, nullptr, &m, index++});
        }
        if (m.getMuscle().hasFiberLengthState()) {
            states.push_back(
                {base + "/fiber_length", StateVariable::Kind::MuscleState, nullptr, &m, index++});
        }
    }
    for (StateVariable& s : states) {
        s.rotational = s.kind != StateVariable::Kind::MuscleState;
    }
    return states;
}

double readState(const StateVariable& v, const State& state) {
    switch (v.kind) {
    case StateVariable::Kind::CoordinateValue:
        return v.coordinate->getAngle(state);
    case StateVariable::Kind::CoordinateSpeed:
        return v.coordinate->getSpeed(state);
    case StateVariable::Kind::MuscleState:
        break;
    }
    return state.getZ()[SimTK::ZIndex(v.muscle->getFirstZIndex(state) + v.muscle_state)];
}

/// Stores `value` as OpenSim's setStateVariableValue does: raw. A welded (locked) coordinate
/// has no state to set; a value other than its locked one is refused.
void writeState(const StateVariable& v, State& state, double value, const std::string& where) {
    switch (v.kind) {
    case StateVariable::Kind::CoordinateValue:
    case StateVariable::Kind::CoordinateSpeed: {
        const bool is_value = v.kind == StateVariable::Kind::CoordinateValue;
        if (v.coordinate->welded || v.coordinate->locked) {
            const double held = is_value ? v.coordinate->default_value_rad : 0.0;
            if (value != held) {
                throw ForwardSetupError(where + ": " + v.path + " = " + formatNumber(value) +
                                        ", but the coordinate is locked at " + formatNumber(held) +
                                        (is_value ? " rad" : " rad/s") +
                                        "; unlock it in the model or give the locked value");
            }
            return;
        }
        if (is_value) {
            v.coordinate->body.setOneQ(state, 0, value);
        } else {
            v.coordinate->body.setOneU(state, 0, value);
        }
        return;
    }
    case StateVariable::Kind::MuscleState:
        state.updZ()[SimTK::ZIndex(v.muscle->getFirstZIndex(state) + v.muscle_state)] = value;
        return;
    }
}

/// The states file's row a run starts from (OpenSim: the last at or before the initial time,
/// the first if the initial time precedes them all).
std::size_t startingRow(const StoTable& table, double initial_time_s) {
    std::size_t row = 0;
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
        if (table.rows[k][0] <= initial_time_s) {
            row = k;
        }
    }
    return row;
}

} // namespace

std::size_t findStateColumn(const std::vector<std::string>& labels, const std::string& state_path) {
    auto find = [&](const std::string& label) {
        return static_cast<std::size_t>(std::find(labels.begin(), labels.end(), label) -
                                        labels.begin());
    };
    std::size_t column = find(state_path);
    // The path with its leading components removed, one at a time.
    for (std::string rest = state_path; column == labels.size();) {
        const auto slash = rest.find('/');
        if (slash == std::string::npos) {
            break;
        }
        rest.erase(0, slash + 1);
        column = find(rest);
    }
    if (column != labels.size()) {
        return column;
    }
    // The 3.x names.
    const auto last_slash = state_path.rfind('/');
    if (last_slash == std::string::npos || last_slash == 0) {
        return labels.size();
    }
    const std::string last = state_path.substr(last_slash + 1);
    const auto before = state_path.rfind('/', last_slash - 1);
    const std::string owner = state_path.substr(before + 1, last_slash - before - 1);
    if (last == "value") {
        return find(owner);
    }
    if (last == "speed") {
        return find(owner + "_u");
    }
    return find(owner + "." + last);
}

ForwardToolRun runForwardTool(const ForwardSetup& setup, const ForwardToolOptions& options) {
    if (!setup.document) {
        throw ForwardSetupError("runForwardTool: the setup was not read by readForwardSetup");
    }
    const std::vector<detail::ControllerSetSource> added = {
        {setup.document->controllers, &setup.document->context}};
    const ModelSpec spec = detail::parseOsimTextWithControllers(
        readOsimFileText(setup.model_file), setup.model_file, options.settings, added);
    const auto model = std::make_unique<BuiltModel>(spec);

    ForwardToolRun run;
    const std::vector<StateVariable> variables = listStateVariables(*model);
    for (const StateVariable& v : variables) {
        run.state_names.push_back(v.path);
    }

    // The states file's row, checked before anything runs.
    run.initial_time_s = setup.initial_time_s;
    std::vector<std::pair<const StateVariable*, double>> given;
    if (!setup.states_file.empty()) {
        StoTable table;
        try {
            table = readSto(setup.states_file);
        } catch (const std::exception& e) {
            throw ForwardSetupError(setup.setup_file + ": states_file: " + e.what());
        }
        const std::string where = "states file " + setup.states_file;
        if (table.getMetadata("inDegrees") == "yes") {
            throw ForwardSetupError(where + ": inDegrees=yes; the forward tool takes states in "
                                            "radians (OpenSim refuses degrees too)");
        }
        if (table.rows.empty()) {
            throw ForwardSetupError(where + ": no rows; it needs a row of initial states");
        }
        const std::size_t row = startingRow(table, setup.initial_time_s);
        run.initial_time_s = table.rows[row][0];
        for (const StateVariable& v : variables) {
            const std::size_t column = findStateColumn(table.labels, v.path);
            if (column == table.labels.size()) {
                run.missing_states.push_back(v.path);
                continue;
            }
            const double value = table.rows[row][column];
            if (!std::isfinite(value)) {
                throw ForwardSetupError(where + ": " + table.labels[column] + " = " +
                                        formatNumber(value) +
                                        " at t = " + formatNumber(run.initial_time_s) +
                                        " s; an initial state must be a finite number");
            }
            given.push_back({&v, value});
        }
        if (!run.missing_states.empty()) {
            std::string list;
            for (const std::string& name : run.missing_states) {
                list += (list.empty() ? "" : ", ") + name;
            }
            if (!options.allow_missing_states) {
                throw ForwardSetupError(
                    where + " has no column for " + list +
                    " (looked up by path, by the path's last parts, and by the 3.x names "
                    "r_elbow_flex, r_elbow_flex_u, BRA.activation); add them, or let them "
                    "start from the model's defaults as OpenSim does (--allow-missing-states)");
            }
            logMessage(LogLevel::Warning, where + " has no column for " + list +
                                              ": they start from the model's defaults");
        }
        if (!(setup.final_time_s > run.initial_time_s)) {
            throw ForwardSetupError(
                where + ": its row at t = " + formatNumber(run.initial_time_s) +
                " s is not before final_time = " + formatNumber(setup.final_time_s) + " s");
        }
    }

    const double fewest_steps =
        std::ceil((setup.final_time_s - run.initial_time_s) / setup.maximum_step_s);
    if (!(fewest_steps + 1 <= static_cast<double>(kMaxForwardRows))) {
        throw ForwardSetupError(
            setup.setup_file + ": " + formatNumber(setup.final_time_s - run.initial_time_s) +
            " s in steps of at most " + formatNumber(setup.maximum_step_s) + " s is at least " +
            formatNumber(fewest_steps, 3) +
            " steps, and the forward tool records each: it keeps "
            "at most " +
            std::to_string(kMaxForwardRows) +
            " rows (give a shorter span or a larger maximum_integrator_step_size)");
    }

    std::vector<EquilibriumResult> equilibria;
    const State initial = model->makeInitialState(
        [&](State& state) {
            state.updTime() = run.initial_time_s;
            for (const auto& [variable, value] : given) {
                writeState(*variable, state, value, "states file " + setup.states_file);
            }
        },
        setup.solve_for_equilibrium, &equilibria);

    SimulationOptions simulation;
    simulation.t_end_s = setup.final_time_s;
    simulation.integrator = options.integrator;
    // OpenSim's Manager gives the tolerance to Runge-Kutta-Merson as it is; another integrator
    // reaches what Runge-Kutta-Merson reaches at it (AccuracyCalibration.h).
    simulation.calibrate_accuracy = options.integrator != IntegratorKind::RungeKuttaMerson;
    simulation.accuracy = setup.error_tolerance;
    simulation.equilibrate = false;
    simulation.record_every_step = true;
    simulation.max_step_s = setup.maximum_step_s;
    const bool simbody_integrator = options.integrator == IntegratorKind::RungeKuttaMerson ||
                                    options.integrator == IntegratorKind::RungeKuttaFeldberg ||
                                    options.integrator == IntegratorKind::RungeKutta3 ||
                                    options.integrator == IntegratorKind::CPodes;
    simulation.min_step_s = simbody_integrator ? setup.minimum_step_s : 0.0;
    simulation.progress = options.progress;

    run.states.name = setup.name + "_states";
    run.states.labels = {"time"};
    run.states.labels.insert(run.states.labels.end(), run.state_names.begin(),
                             run.state_names.end());
    run.controls.name = "controls";
    run.controls.labels = {"time"};
    for (const MuscleForce& m : model->getMuscles()) {
        run.controls.labels.push_back(m.getName());
    }
    simulation.keep_trajectory = false; // the states and controls are all it writes
    simulation.record_state = [&](const State& state) {
        if (run.states.rows.size() >= kMaxForwardRows) {
            throw std::runtime_error("the run reached " + std::to_string(kMaxForwardRows) +
                                     " recorded steps, the most the forward tool keeps");
        }
        std::vector<double> states = {state.getTime()};
        for (const StateVariable& v : variables) {
            states.push_back(readState(v, state));
        }
        run.states.rows.push_back(std::move(states));
        // A control that reads the state (a reflex) needs it realized; musclesim's own
        // integrators hand over states they have not realized.
        if (state.getSystemStage() < SimTK::Stage::Velocity) {
            model->getSystem().realize(state, SimTK::Stage::Velocity);
        }
        std::vector<double> controls = {state.getTime()};
        for (const MuscleForce& m : model->getMuscles()) {
            controls.push_back(m.calcExcitation(state));
        }
        run.controls.rows.push_back(std::move(controls));
    };
    run.simulation = simulateFrom(*model, initial, simulation);
    run.simulation.initial_equilibria = std::move(equilibria);
    return run;
}

std::vector<std::string> writeForwardToolResults(const ForwardSetup& setup,
                                                 const ForwardToolRun& run) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::create_directories(setup.results_directory, error);
    if (error || !fs::is_directory(setup.results_directory)) {
        throw std::runtime_error("results_directory " + setup.results_directory +
                                 ": cannot create the folder (" + error.message() + ")");
    }
    const fs::path folder(setup.results_directory);
    const std::string states = (folder / (setup.name + "_states.sto")).string();
    const std::string controls = (folder / (setup.name + "_controls.sto")).string();
    const std::string degrees = (folder / (setup.name + "_states_degrees.mot")).string();
    writeStorageFile(run.states, states, setup.output_precision, StorageLayout::Storage);
    writeStorageFile(run.controls, controls, setup.output_precision, StorageLayout::Storage);
    // Every column of a rotational coordinate (its value and speed) in degrees.
    StorageTable in_degrees = run.states;
    in_degrees.in_degrees = true;
    for (std::size_t c = 1; c < in_degrees.labels.size(); ++c) {
        const std::string& label = in_degrees.labels[c];
        if (label.rfind("/jointset/", 0) == 0) {
            for (std::vector<double>& row : in_degrees.rows) {
                row[c] *= 180.0 / SimTK::Pi;
            }
        }
    }
    writeStorageFile(in_degrees, degrees, setup.output_precision, StorageLayout::SimmMotion);
    return {states, controls, degrees};
}

} // namespace musclesim::io
