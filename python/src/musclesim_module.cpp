// The musclesim Python module: a model file read as `musclesim run` reads it (same --set names,
// same excitation and reflex forms, same messages), simulated with the GIL released, its result as
// NumPy arrays that view the C++ table without copying.

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ControlsFile.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ReflexText.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/simulation/AccuracyCalibration.h"
#include "musclesim/simulation/ClinicalStretch.h"
#include "musclesim/simulation/PendulumDrop.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/sweep/SweepPlan.h"
#include "musclesim/sweep/SweepRunner.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace py = pybind11;

namespace musclesim::python {

namespace {

/// A model file and the settings applied to it, re-read on every change so a bad setting fails
/// where it is made, with the reader's message.
class Model {
public:
    explicit Model(std::string path) : m_path(std::move(path)) {
        m_spec = io::readOsimFile(m_path);
    }

    void set(const std::string& name, const py::object& value) {
        std::string text = py::str(value);
        if (py::isinstance<py::bool_>(value)) {
            text = value.cast<bool>() ? "true" : "false";
        } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
            text.clear();
            for (const py::handle item : value) {
                text += (text.empty() ? "" : " ") + std::string(py::str(item));
            }
        }
        std::vector<io::PropertySetting> settings = m_settings;
        settings.push_back(io::parsePropertySetting(name + "=" + text));
        m_spec = io::readOsimFile(m_path, settings); // throws, naming the setting, if it is bad
        m_settings = std::move(settings);
    }

    /// The value `musclesim model` lists for `name`, typed: a float, a bool, a str, a list of
    /// floats (a vector), or None (a curve property derived from the curve's others).
    py::object get(const std::string& name) const {
        for (const io::ListedProperty& property : io::listModelPropertyValues(m_spec)) {
            if (property.name == name) {
                return std::visit(
                    [](const auto& value) -> py::object {
                        using Value = std::decay_t<decltype(value)>;
                        if constexpr (std::is_same_v<Value, std::monostate>) {
                            return py::none();
                        } else {
                            return py::cast(value);
                        }
                    },
                    property.value);
            }
        }
        throw std::invalid_argument("model '" + m_spec.name + "' has no property '" + name +
                                    "' (`musclesim model " + m_path + "` lists them all)");
    }

    std::string listing() const { return io::listModelProperties(m_spec); }
    /// The settings made so far, as a sweep run's (--set name, value) pairs.
    std::vector<std::pair<std::string, std::string>> settingPairs() const {
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const io::PropertySetting& setting : m_settings) {
            const auto equals = setting.text.find('=');
            pairs.emplace_back(setting.text.substr(0, equals), setting.text.substr(equals + 1));
        }
        return pairs;
    }
    const std::string& path() const { return m_path; }
    const ModelSpec& spec() const { return m_spec; }

private:
    std::string m_path;
    std::vector<io::PropertySetting> m_settings;
    ModelSpec m_spec;
};

/// A run's outputs, shared with the arrays that view them.
struct Result {
    SimulationResult run;
};

py::array columnView(const std::shared_ptr<Result>& result, std::size_t column) {
    const Trajectory& t = result->run.trajectory;
    const auto rows = static_cast<py::ssize_t>(t.getNumRows());
    const auto stride = static_cast<py::ssize_t>(t.getNumColumns() * sizeof(double));
    // The array keeps the result alive; it is read-only (the table is the run's record).
    py::array view(py::dtype::of<double>(), {rows}, {stride}, t.getValues().data() + column,
                   py::cast(result));
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
}

py::object g_simulation_error;

std::shared_ptr<Result> simulateModel(const Model& model, double t_end,
                                      const py::object& excitation,
                                      const std::vector<std::string>& reflexes,
                                      const std::string& integrator, double accuracy,
                                      double output_interval, const std::string& clamp,
                                      bool calibrate_accuracy) {
    ModelSpec spec = model.spec();
    if (py::isinstance<py::str>(excitation)) {
        io::applyExcitationText(spec, excitation.cast<std::string>(), "excitation", model.path());
    } else if (!excitation.is_none()) {
        // (times, values): a piecewise-linear function, as OpenSim's PiecewiseLinearFunction.
        const auto pair = excitation.cast<std::pair<std::vector<double>, std::vector<double>>>();
        std::string text = "linear:";
        char point[64];
        for (std::size_t k = 0; k < pair.first.size(); ++k) {
            std::snprintf(point, sizeof point, "%s%.17g,%.17g", k ? ";" : "", pair.first[k],
                          k < pair.second.size() ? pair.second[k] : 0.0);
            text += point;
        }
        if (pair.first.size() != pair.second.size()) {
            throw std::invalid_argument("excitation: " + std::to_string(pair.first.size()) +
                                        " times but " + std::to_string(pair.second.size()) +
                                        " values; give one value per time");
        }
        io::applyExcitationText(spec, text, "excitation", model.path());
    }
    for (const std::string& reflex : reflexes) {
        io::applyReflexText(spec, reflex, "reflex");
    }
    spec.setEveryExcitationClamp(parseExcitationClamp(clamp));
    spec.validate();
    SimulationOptions options;
    options.t_end_s = t_end;
    options.integrator = parseIntegratorKind(integrator);
    options.accuracy = accuracy;
    options.calibrate_accuracy = calibrate_accuracy;
    options.output_interval_s = output_interval;
    auto result = std::make_shared<Result>();
    {
        py::gil_scoped_release release; // another Python thread runs meanwhile
        const BuiltModel built(spec);
        result->run = simulate(built, options);
    }
    if (!result->run.completed) {
        py::object error = g_simulation_error(py::str(result->run.failure_message));
        error.attr("result") = py::cast(result);
        PyErr_SetObject(g_simulation_error.ptr(), error.ptr());
        throw py::error_already_set();
    }
    return result;
}

/// One grid axis: (start, stop, count) as `sweep --grid NAME=START:STOP:COUNT`, or a list of
/// values.
sweep::SweepGrid gridAxis(const std::string& name, const py::handle& axis) {
    if (py::isinstance<py::tuple>(axis) && py::len(axis) == 3) {
        const auto t = axis.cast<std::tuple<double, double, double>>();
        char text[256];
        std::snprintf(text, sizeof text, "%s=%.17g:%.17g:%.17g", name.c_str(), std::get<0>(t),
                      std::get<1>(t), std::get<2>(t));
        return sweep::parseSweepGrid(text);
    }
    sweep::SweepGrid grid{name, {}};
    for (const py::handle value : axis) {
        grid.values.push_back(py::str(value));
    }
    if (grid.values.empty()) {
        throw std::invalid_argument("grid '" + name + "': no values");
    }
    return grid;
}

/// The runs given as a list of dicts: --set names, and optionally "excitation" and "t_end", as a
/// runs file's columns (`musclesim sweep --runs`).
std::vector<sweep::SweepRun> listedRuns(const std::optional<py::list>& listed) {
    if (!listed) {
        return {sweep::SweepRun{}};
    }
    std::vector<sweep::SweepRun> runs;
    for (std::size_t k = 0; k < listed->size(); ++k) {
        const std::string where = "runs[" + std::to_string(k) + "]";
        const py::handle item = (*listed)[k];
        if (!py::isinstance<py::dict>(item)) {
            throw std::invalid_argument(where + ": expected a dict of --set names (and optionally "
                                                "excitation and t_end) to values");
        }
        sweep::SweepRun run;
        for (const auto& entry : item.cast<py::dict>()) {
            const std::string name = py::str(entry.first);
            const std::string value = py::str(entry.second);
            if (name == "excitation") {
                io::checkExcitationText(value, where + ": excitation");
                run.excitation = value;
            } else if (name == "t_end") {
                // As a runs file's t_end: a finite number (the run refuses one <= 0 itself).
                const std::optional<double> t_end = parseNumber(value);
                if (!t_end || !std::isfinite(*t_end)) {
                    throw std::invalid_argument(where + ": t_end '" + value +
                                                "' is not a finite number of seconds");
                }
                run.t_end_s = *t_end;
            } else if (name.find('.') == std::string::npos) {
                throw std::invalid_argument(where + ": '" + name +
                                            "' is neither excitation, t_end nor a --set name "
                                            "COMPONENT.PROPERTY");
            } else {
                run.settings.emplace_back(name, value);
            }
        }
        runs.push_back(std::move(run));
    }
    if (runs.empty()) {
        throw std::invalid_argument("runs: an empty list; give at least one run (or None)");
    }
    return runs;
}

/// A summary column of a setting: its value in each run, NaN where the run does not set it.
py::array_t<double> settingColumn(const std::vector<sweep::SweepRun>& runs,
                                  const std::string& name) {
    py::array_t<double> values(static_cast<py::ssize_t>(runs.size()));
    auto out = values.mutable_unchecked<1>();
    for (std::size_t k = 0; k < runs.size(); ++k) {
        double value = std::numeric_limits<double>::quiet_NaN();
        for (const auto& [setting, text] : runs[k].settings) {
            if (setting == name) { // a value that is not a number (a flag, a curve) shows as NaN
                value = parseNumber(text).value_or(std::numeric_limits<double>::quiet_NaN());
            }
        }
        out(static_cast<py::ssize_t>(k)) = value;
    }
    return values;
}

py::dict runPythonSweep(const Model& model, const std::optional<py::dict>& grid,
                        const std::optional<py::list>& listed, double t_end,
                        const std::optional<std::string>& excitation, int threads,
                        const std::string& integrator, double accuracy, double output_interval,
                        const std::optional<std::string>& out_dir,
                        const std::optional<std::string>& save,
                        const std::vector<std::string>& columns) {
    std::vector<sweep::SweepGrid> axes;
    if (grid) {
        for (const auto& item : *grid) {
            axes.push_back(gridAxis(py::str(item.first), item.second));
        }
    }
    // As `musclesim sweep --runs --grid` orders them: the listed runs slowest, the last axis
    // fastest, numbered from 0.
    std::vector<sweep::SweepRun> runs = sweep::crossWithGrids(listedRuns(listed), axes);
    // Names whose values the summary lists: the listed runs' settings, then the grid's.
    std::vector<std::string> varied;
    for (const sweep::SweepRun& run : runs) {
        for (const auto& setting : run.settings) {
            if (std::find(varied.begin(), varied.end(), setting.first) == varied.end()) {
                varied.push_back(setting.first);
            }
        }
    }
    const auto base = model.settingPairs();
    for (sweep::SweepRun& run : runs) {
        run.settings.insert(run.settings.begin(), base.begin(), base.end());
    }
    sweep::SweepOptions options;
    options.model_path = model.path();
    options.simulation.t_end_s = t_end;
    options.simulation.integrator = parseIntegratorKind(integrator);
    options.simulation.accuracy = accuracy;
    options.simulation.output_interval_s = output_interval;
    options.excitation = excitation;
    options.threads = threads;
    // Without out_dir no run's table is written at all (the summary comes back as arrays); with
    // it, every run's table unless save='summary', as the app's --save.
    const bool temporary = !out_dir;
    options.save = temporary ? sweep::SaveMode::Summary : sweep::SaveMode::Full;
    if (save) {
        options.save = sweep::parseSaveMode(*save);
        if (temporary && options.save == sweep::SaveMode::Full) {
            throw std::invalid_argument("save='full' needs out_dir: the runs' tables go there");
        }
    }
    options.columns = columns;
    if (!columns.empty() && options.save == sweep::SaveMode::Summary) {
        throw std::invalid_argument("columns with save='summary' (or without out_dir): no run "
                                    "table is written to keep columns of");
    }
    options.output_directory =
        out_dir
            ? *out_dir
            : (std::filesystem::temp_directory_path() /
               ("musclesim-sweep-" + std::to_string(reinterpret_cast<std::uintptr_t>(&options))))
                  .string();
    std::vector<sweep::SweepOutcome> outcomes;
    {
        py::gil_scoped_release release;
        outcomes = sweep::runSweep(runs, options);
        if (temporary) {
            std::error_code ignored;
            std::filesystem::remove_all(options.output_directory, ignored);
        }
    }
    const std::vector<std::string> muscles = sweep::readSweepMuscleNames(model.path());
    const std::size_t n = outcomes.size();
    py::dict summary;
    auto column = [&](const std::string& name, auto value_of) {
        py::array_t<double> values(static_cast<py::ssize_t>(n));
        auto out = values.mutable_unchecked<1>();
        for (std::size_t k = 0; k < n; ++k) {
            out(static_cast<py::ssize_t>(k)) = value_of(k);
        }
        summary[py::str(name)] = values;
    };
    column("run", [&](std::size_t k) { return static_cast<double>(outcomes[k].run_number); });
    column("completed", [&](std::size_t k) { return outcomes[k].completed ? 1.0 : 0.0; });
    for (const std::string& name : varied) {
        summary[py::str(name)] = settingColumn(runs, name);
    }
    if (listed) {
        column("t_end", [&](std::size_t k) { return runs[k].t_end_s.value_or(t_end); });
        py::list excitations;
        for (const sweep::SweepRun& run : runs) {
            excitations.append(run.excitation.value_or(excitation.value_or("")));
        }
        summary["excitation"] = excitations;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    column("min_angle", [&](std::size_t k) {
        return outcomes[k].has_angle ? outcomes[k].angle_rad.minimum : nan;
    });
    column("max_angle", [&](std::size_t k) {
        return outcomes[k].has_angle ? outcomes[k].angle_rad.maximum : nan;
    });
    column("final_angle", [&](std::size_t k) {
        return outcomes[k].has_angle ? outcomes[k].final_angle_rad : nan;
    });
    for (std::size_t m = 0; m < muscles.size(); ++m) {
        column((muscles.size() > 1 ? muscles[m] + "." : std::string()) + "max_fiber_force",
               [&](std::size_t k) {
                   return m < outcomes[k].fiber_force_N.size()
                              ? outcomes[k].fiber_force_N[m].maximum
                              : nan;
               });
    }
    py::list messages;
    for (const sweep::SweepOutcome& outcome : outcomes) {
        messages.append(outcome.message);
    }
    summary["message"] = messages;
    return summary;
}

/// A model with the run-specific changes a clinical test takes from Python (as simulate).
ModelSpec withReflexes(const Model& model, const std::vector<std::string>& reflexes,
                       const std::string& clamp) {
    ModelSpec spec = model.spec();
    for (const std::string& reflex : reflexes) {
        io::applyReflexText(spec, reflex, "reflex");
    }
    spec.setEveryExcitationClamp(parseExcitationClamp(clamp));
    spec.validate();
    return spec;
}

SimulationOptions clinicalOptions(const std::string& integrator, double accuracy,
                                  double output_interval) {
    SimulationOptions options;
    options.integrator = parseIntegratorKind(integrator);
    options.accuracy = accuracy;
    options.output_interval_s = output_interval;
    return options;
}

py::array_t<double> arrayOf(const std::vector<double>& values) {
    return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

constexpr double kDeg = M_PI / 180.0;

py::dict runPythonClinicalStretch(const Model& model, const std::vector<double>& speeds_degps,
                                  double from_deg, double to_deg,
                                  const std::vector<std::string>& reflexes, double hold_before,
                                  double hold_after, double corner, bool gravity,
                                  double onset_threshold, const std::string& integrator,
                                  double accuracy, double output_interval,
                                  const std::string& clamp) {
    const ModelSpec spec = withReflexes(model, reflexes, clamp);
    ClinicalStretchOptions options;
    options.speeds_radps.clear();
    for (double speed : speeds_degps) {
        options.speeds_radps.push_back(speed * kDeg);
    }
    options.from_rad = from_deg * kDeg;
    options.to_rad = to_deg * kDeg;
    options.hold_before_s = hold_before;
    options.hold_after_s = hold_after;
    options.corner_s = corner;
    options.keep_gravity = gravity;
    options.onset_threshold = onset_threshold;
    options.simulation = clinicalOptions(integrator, accuracy, output_interval);
    ClinicalStretchResult test;
    {
        py::gil_scoped_release release;
        test = runClinicalStretch(spec, options);
    }
    std::vector<double> speed, onset_time, onset_angle, in_constant, peak, peak_angle, plateau,
        resistance, passive;
    py::list trials;
    for (StretchTrial& trial : test.trials) {
        speed.push_back(trial.speed_radps / kDeg);
        onset_time.push_back(trial.onset_time_s);
        onset_angle.push_back(trial.onset_angle_rad / kDeg);
        in_constant.push_back(trial.onset_in_constant_speed ? 1.0 : 0.0);
        peak.push_back(trial.peak_reflex_torque_Nm);
        peak_angle.push_back(trial.peak_reflex_torque_angle_rad / kDeg);
        plateau.push_back(trial.plateau_reflex_torque_Nm);
        resistance.push_back(trial.peak_resistance_Nm);
        passive.push_back(trial.peak_passive_resistance_Nm);
        py::dict runs;
        runs["reflex_torque"] = arrayOf(trial.reflex_torque_Nm);
        runs["resistance"] = arrayOf(trial.reflex_resistance_Nm);
        runs["passive_resistance"] = arrayOf(trial.passive_resistance_Nm);
        runs["passive"] = std::make_shared<Result>(Result{std::move(trial.passive)});
        runs["reflex"] = std::make_shared<Result>(Result{std::move(trial.reflex)});
        trials.append(runs);
    }
    py::dict summary;
    summary["speed_degps"] = arrayOf(speed);
    summary["onset_time"] = arrayOf(onset_time);
    summary["onset_angle_deg"] = arrayOf(onset_angle);
    summary["onset_in_constant_speed"] = arrayOf(in_constant);
    summary["peak_reflex_torque"] = arrayOf(peak);
    summary["peak_reflex_torque_angle_deg"] = arrayOf(peak_angle);
    summary["plateau_reflex_torque"] = arrayOf(plateau);
    summary["peak_resistance"] = arrayOf(resistance);
    summary["peak_passive_resistance"] = arrayOf(passive);
    summary["tsrt_deg"] = test.regression.intercept_rad / kDeg;
    summary["slope_s"] = test.regression.slope_s;
    summary["r_squared"] = test.regression.r_squared;
    summary["regression_trials"] = test.regression.num_trials;
    summary["trials"] = trials;
    return summary;
}

py::dict runPythonPendulumDrop(const Model& model, double release_deg, double duration,
                               const std::vector<std::string>& reflexes, double swing_threshold_deg,
                               const std::string& integrator, double accuracy,
                               double output_interval, const std::string& clamp) {
    const ModelSpec spec = withReflexes(model, reflexes, clamp);
    PendulumDropOptions options;
    options.release_rad = release_deg * kDeg;
    options.duration_s = duration;
    options.swing_threshold_rad = swing_threshold_deg * kDeg;
    options.simulation = clinicalOptions(integrator, accuracy, output_interval);
    PendulumDropResult test;
    {
        py::gil_scoped_release release;
        test = runPendulumDrop(spec, options);
    }
    py::dict result;
    for (auto* run : {&test.passive, &test.reflex}) {
        py::dict measures;
        measures["first_swing_deg"] = run->first_swing_rad / kDeg;
        measures["first_reversal_deg"] = run->first_reversal_angle_rad / kDeg;
        measures["swings"] = run->num_swings;
        measures["resting_angle_deg"] = run->resting_angle_rad / kDeg;
        measures["result"] = std::make_shared<Result>(Result{std::move(run->result)});
        result[run == &test.passive ? "passive" : "reflex"] = measures;
    }
    return result;
}

} // namespace

} // namespace musclesim::python

/// Model.simulate's docstring; the auto integrator's switch point comes from the library.
const std::string& simulateDoc() {
    static const std::string kDoc = std::string(
        "Simulates as `musclesim run` does, muscles equilibrated at t = 0.\n\n"
        "t_end: simulated time [s]. excitation: every muscle's control, a form of run's "
        "--excitation ('step:T0,T1,U0,U1', 'constant:U', 'linear:T,U;...', 'spline:...', "
        "'sine:...', 'file:CONTROLS.sto', each with an optional 'MUSCLE=' prefix) or "
        "(times, values) for a piecewise-linear control; None keeps the model's. reflexes: "
        "run's --reflex forms. integrator: auto (default: bs23-rosw at accuracy " +
        musclesim::formatNumber(musclesim::kAutomaticTightestLowOrderAccuracy) +
        " and looser, rk-merson tighter), bs23-rosw, bs23, rk-merson (OpenSim's), "
        "rk-feldberg, rk3, cpodes. accuracy: relative, in (0, 1), what rk-merson reaches at "
        "that setting whichever integrator runs (see integrator_tolerance). output_interval: "
        "[s]. "
        "clamp_excitation: none, unit or controls. calibrate_accuracy=False gives the "
        "integrator the accuracy as its own tolerance (for calibrating).\n\n"
        "The GIL is released while it runs. Raises InputError for bad input and "
        "SimulationError (its `result` the rows so far) for a run that stops early.");
    return kDoc;
}

PYBIND11_MODULE(musclesim, m) {
    using namespace musclesim;
    using namespace musclesim::python;
    m.doc() = "musclesim: Millard 2012 equilibrium muscles with first-order activation dynamics on "
              "Simbody, matching OpenSim 4.5.2 (the musclesim app's physics, from Python).";

    static py::exception<std::invalid_argument> input_error(m, "InputError", PyExc_ValueError);
    input_error.doc() = "Bad input: a model file, property, value, excitation or option musclesim "
                        "refuses; the message is the app's.";
    g_simulation_error =
        py::exception<std::runtime_error>(m, "SimulationError", PyExc_RuntimeError);
    g_simulation_error.attr("__doc__") =
        "A run that stopped early (the integrator could not go on); its message says when and "
        "why, and its `result` attribute holds the rows computed so far.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) {
                std::rethrow_exception(p);
            }
        } catch (const io::OsimError& e) { // a model file musclesim does not read
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const io::ControlsFileError& e) { // a controls file it cannot use
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const std::invalid_argument& e) { // the parsers' and the checks'
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const MuscleCannotEquilibrateError& e) { // no run at all
            PyErr_SetString(g_simulation_error.ptr(), e.what());
        }
    });

    py::class_<Result, std::shared_ptr<Result>>(m, "Result", "A run's outputs, every sample.")
        .def_property_readonly(
            "columns", [](const Result& r) { return r.run.trajectory.getColumnNames(); },
            "The short column names (the .csv header).")
        .def_property_readonly(
            "opensim_labels", [](const Result& r) { return r.run.trajectory.getOpenSimLabels(); },
            "OpenSim's labels of the same columns (the .sto header).")
        .def_property_readonly(
            "time", [](const std::shared_ptr<Result>& r) { return columnView(r, 0); },
            "The sample times [s], a read-only NumPy view (no copy).")
        .def(
            "__getitem__",
            [](const std::shared_ptr<Result>& r, const std::string& name) {
                return columnView(r, r->run.trajectory.findColumn(name));
            },
            py::arg("column"), "A column by short name, a read-only NumPy view (no copy).")
        .def("__len__", [](const Result& r) { return r.run.trajectory.getNumRows(); })
        .def_property_readonly("completed", [](const Result& r) { return r.run.completed; })
        .def_property_readonly("failure_message",
                               [](const Result& r) { return r.run.failure_message; })
        .def(
            "write",
            [](const Result& r, const std::string& path) {
                io::requireWritableTablePath(path, "write");
                io::writeResultTable(r.run, path, "musclesim");
            },
            py::arg("path"), "Writes the table as the app does: .sto (OpenSim's) or .csv.")
        .def(
            "to_pandas",
            [](const std::shared_ptr<Result>& r) {
                py::module_ pandas = py::module_::import("pandas");
                py::dict columns;
                for (std::size_t c = 0; c < r->run.trajectory.getNumColumns(); ++c) {
                    columns[py::str(r->run.trajectory.getColumnNames()[c])] = columnView(r, c);
                }
                return pandas.attr("DataFrame")(columns);
            },
            "A pandas DataFrame of every column (needs pandas).");

    py::class_<Model>(m, "Model", "An OpenSim model file (.osim) as musclesim reads it.")
        .def(py::init<std::string>(), py::arg("path"),
             "Reads the model file; raises InputError naming the file, line and element for "
             "anything musclesim does not read.")
        .def("set", &Model::set, py::arg("name"), py::arg("value"),
             "Sets a property as `musclesim run --set NAME=VALUE` does (e.g. "
             "'biceps.max_isometric_force', 150); raises InputError with the app's message for "
             "an unknown name or a bad value, and keeps the model as it was.")
        .def("get", &Model::get, py::arg("name"),
             "The property's value as `musclesim model` lists it, typed: a float, a bool, a str, a "
             "list of floats (a vector such as model.gravity), or None (a curve property the "
             "curve derives from its others).")
        .def_property_readonly("properties", &Model::listing,
                               "Every property musclesim reads, one 'NAME = VALUE' a line.")
        .def_property_readonly("path", &Model::path)
        .def("simulate", &simulateModel, py::arg("t_end") = 10.0,
             py::arg("excitation") = py::none(), py::arg("reflexes") = std::vector<std::string>{},
             py::arg("integrator") = toString(kDefaultIntegrator),
             py::arg("accuracy") = kDefaultAccuracy, py::arg("output_interval") = 0.01,
             py::arg("clamp_excitation") = "none", py::arg("calibrate_accuracy") = true,
             simulateDoc().c_str());

    m.def(
        "integrator_tolerance",
        [](const std::string& integrator, double accuracy) {
            return calcIntegratorTolerance(parseIntegratorKind(integrator), accuracy);
        },
        py::arg("integrator"), py::arg("accuracy"),
        "The error tolerance the integrator is given for the accuracy setting: each "
        "integrator's is calibrated so that at every setting its errors are no larger than "
        "rk-merson's at the same setting (benchmarks/accuracy_study.md).");

    m.def("sweep", &runPythonSweep, py::arg("model"), py::arg("grid") = py::none(),
          py::arg("runs") = py::none(), py::arg("t_end") = 10.0, py::arg("excitation") = py::none(),
          py::arg("threads") = 1, py::arg("integrator") = toString(kDefaultIntegrator),
          py::arg("accuracy") = kDefaultAccuracy, py::arg("output_interval") = 0.01,
          py::arg("out_dir") = py::none(), py::arg("save") = py::none(),
          py::arg("columns") = std::vector<std::string>{},
          "Runs the model over listed runs crossed with a grid of --set values on `threads` "
          "threads, as `musclesim sweep --runs --grid` does, the GIL released; returns the "
          "summary as NumPy arrays by name: run (from 0, as the app numbers them), completed "
          "(1/0), each varied setting's values (NaN where a run leaves it), t_end and "
          "excitation (with runs), min_angle, max_angle, final_angle [rad], max_fiber_force [N] "
          "(per muscle, '<muscle>.' prefixed when several), and message (why a run failed).\n\n"
          "grid: {name: (start, stop, count)} or {name: [values]}, the first name slowest; "
          "runs: [{name: value, 'excitation': form, 't_end': s}, ...], a runs file's rows, "
          "crossed with the grid (each run slower than every grid name); "
          "excitation: every run's, a form of run's --excitation; out_dir: keep each run's "
          "table there, as runs/<n/1000>/run_<n>.csv (None: not written); save: 'full' or "
          "'summary' as --save (default: full with out_dir); columns: the outputs each table "
          "keeps, as --columns (default all). The model's own settings apply to every run.");

    m.def("stretch_test", &runPythonClinicalStretch, py::arg("model"),
          py::arg("speeds") = std::vector<double>(ClinicalStretchDefaults::speeds_degps.begin(),
                                                  ClinicalStretchDefaults::speeds_degps.end()),
          py::arg("from_") = ClinicalStretchDefaults::from_deg,
          py::arg("to") = ClinicalStretchDefaults::to_deg,
          py::arg("reflexes") = std::vector<std::string>{},
          py::arg("hold_before") = ClinicalStretchDefaults::hold_before_s,
          py::arg("hold_after") = ClinicalStretchDefaults::hold_after_s,
          py::arg("corner") = ClinicalStretchDefaults::corner_s, py::arg("gravity") = false,
          py::arg("onset_threshold") = ClinicalStretchDefaults::onset_threshold,
          py::arg("integrator") = toString(kDefaultIntegrator),
          py::arg("accuracy") = kDefaultAccuracy,
          py::arg("output_interval") = kClinicalTestOutputInterval_s,
          py::arg("clamp_excitation") = "none",
          "The virtual clinical stretch test, as `musclesim stretch` runs it (its --help says "
          "what each setting does); the GIL released. Returns per speed (arrays): speed_degps, "
          "onset_time [s], onset_angle_deg, onset_in_constant_speed, peak_reflex_torque, "
          "peak_reflex_torque_angle_deg, plateau_reflex_torque, peak_resistance, "
          "peak_passive_resistance [N m]; the regression: tsrt_deg, slope_s, r_squared, "
          "regression_trials; and trials: per speed the passive and reflex Results and the "
          "reflex_torque, resistance and passive_resistance per row.");
    m.def("pendulum_test", &runPythonPendulumDrop, py::arg("model"), py::arg("release"),
          py::arg("duration") = PendulumDropDefaults::duration_s,
          py::arg("reflexes") = std::vector<std::string>{},
          py::arg("swing_threshold") = PendulumDropDefaults::swing_threshold_deg,
          py::arg("integrator") = toString(kDefaultIntegrator),
          py::arg("accuracy") = kDefaultAccuracy,
          py::arg("output_interval") = kClinicalTestOutputInterval_s,
          py::arg("clamp_excitation") = "none",
          "The pendulum (drop) test, as `musclesim pendulum` runs it; the GIL released. Returns "
          "{'passive': ..., 'reflex': ...}, each with first_swing_deg, first_reversal_deg, "
          "swings, resting_angle_deg and its Result.");
}
