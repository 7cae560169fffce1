// musclesim.sweep: a sweep of one model as `musclesim sweep` runs it, its summary as NumPy arrays.

#include "Bindings.h"
#include "Model.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/simulation/AccuracyCalibration.h"
#include "musclesim/sweep/SweepPlan.h"
#include "musclesim/sweep/SweepRunner.h"
#include "musclesim/sweep/SweepShard.h"
#include "musclesim/sweep/SweepSummary.h"

#include <pybind11/numpy.h>

#include <limits>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace musclesim::python {

namespace {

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

/// Names whose values the summary lists: the listed runs' settings, then the grid's, in the order
/// they first appear.
std::vector<std::string> variedSettingNames(const std::vector<sweep::SweepRun>& runs) {
    std::vector<std::string> varied;
    for (const sweep::SweepRun& run : runs) {
        for (const auto& setting : run.settings) {
            if (std::find(varied.begin(), varied.end(), setting.first) == varied.end()) {
                varied.push_back(setting.first);
            }
        }
    }
    return varied;
}

/// What every run of a Python sweep shares, checked as the app checks --save and --columns.
sweep::SweepOptions sweepOptions(const Model& model, double t_end,
                                 const std::optional<std::string>& excitation, int threads,
                                 const std::string& integrator, double accuracy,
                                 double output_interval, const std::optional<std::string>& out_dir,
                                 const std::optional<std::string>& save,
                                 const std::vector<std::string>& columns) {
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
    return options;
}

/// The outcomes a shard's summary holds, in run order (resumed runs included).
std::vector<sweep::SweepOutcome> readShardOutcomes(const std::string& summary_path,
                                                   std::size_t num_muscles) {
    std::ifstream file(summary_path, std::ios::binary);
    std::string line;
    std::getline(file, line); // the header
    std::vector<sweep::SweepOutcome> outcomes;
    while (std::getline(file, line)) {
        outcomes.push_back(sweep::parseSweepSummaryLine(line, num_muscles).outcome);
    }
    return outcomes;
}

/// The summary as NumPy arrays by name (musclesim.sweep's docstring lists them).
py::dict summaryArrays(const std::vector<sweep::SweepRun>& runs,
                       const std::vector<sweep::SweepOutcome>& outcomes,
                       const std::vector<std::string>& varied,
                       const std::vector<std::string>& muscles, bool listed, double t_end,
                       const std::optional<std::string>& excitation) {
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

/// A Python int as a thread count: one beyond a C++ int is as many as the machine has (the
/// sweep starts no more), not pybind11's cast error; below 1 the sweep refuses it by value.
int threadCount(const py::int_& threads) {
    int overflow = 0;
    const long long value = PyLong_AsLongLongAndOverflow(threads.ptr(), &overflow);
    if (overflow != 0 || value > std::numeric_limits<int>::max() ||
        value < std::numeric_limits<int>::min()) {
        return overflow < 0 || value < 0 ? std::numeric_limits<int>::min()
                                         : std::numeric_limits<int>::max();
    }
    return static_cast<int>(value);
}

py::dict runPythonSweep(const Model& model, const std::optional<py::dict>& grid,
                        const std::optional<py::list>& listed, double t_end,
                        const std::optional<std::string>& excitation, const py::int_& threads,
                        const std::string& integrator, double accuracy, double output_interval,
                        const std::optional<std::string>& out_dir,
                        const std::optional<std::string>& save,
                        const std::vector<std::string>& columns,
                        const std::optional<std::string>& shard_text, bool resume) {
    std::vector<sweep::SweepGrid> axes;
    if (grid) {
        for (const auto& item : *grid) {
            axes.push_back(gridAxis(py::str(item.first), item.second));
        }
    }
    const bool as_shard = shard_text.has_value() || resume;
    if (as_shard && !out_dir) {
        throw std::invalid_argument("shard and resume need out_dir: the shard's record, summary "
                                    "and manifest go there, as `musclesim sweep --shard K/N "
                                    "--out-dir DIR` writes them");
    }
    const sweep::Shard shard = sweep::parseShard(shard_text.value_or("1/1"));
    // As `musclesim sweep --runs --grid` orders them: the listed runs slowest, the last axis
    // fastest, numbered from 0; the model's own settings first in every run.
    std::vector<sweep::SweepRun> rows = listedRuns(listed);
    const std::vector<std::string> varied =
        variedSettingNames(sweep::selectShard(sweep::SweepDefinition(rows, axes), shard));
    const auto base = model.settingPairs();
    for (sweep::SweepRun& row : rows) {
        row.settings.insert(row.settings.begin(), base.begin(), base.end());
    }
    const sweep::SweepDefinition definition(std::move(rows), std::move(axes));
    const std::vector<sweep::SweepRun> runs = sweep::selectShard(definition, shard);
    const sweep::SweepOptions options =
        sweepOptions(model, t_end, excitation, threadCount(threads), integrator, accuracy,
                     output_interval, out_dir, save, columns);
    const std::vector<std::string> muscles = sweep::readSweepMuscleNames(model.path());
    std::vector<sweep::SweepOutcome> outcomes;
    {
        py::gil_scoped_release release;
        if (as_shard) {
            // Progress as the app prints it (a shard is cluster work), on the process's stderr.
            const sweep::ShardReport report = sweep::runSweepShard(
                definition, shard, options, resume,
                [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
            outcomes = readShardOutcomes(report.summary_path, muscles.size());
        } else {
            outcomes = sweep::runSweep(runs, options);
            if (!out_dir) {
                std::error_code ignored;
                std::filesystem::remove_all(options.output_directory, ignored);
            }
        }
    }
    return summaryArrays(runs, outcomes, varied, muscles, listed.has_value(), t_end, excitation);
}

} // namespace

void bindSweep(py::module_& m) {
    m.def(
        "sweep", &runPythonSweep, py::arg("model"), py::arg("grid") = py::none(),
        py::arg("runs") = py::none(), py::arg("t_end") = 10.0, py::arg("excitation") = py::none(),
        py::arg("threads") = 1, py::arg("integrator") = toString(kDefaultIntegrator),
        py::arg("accuracy") = kDefaultAccuracy, py::arg("output_interval") = 0.01,
        py::arg("out_dir") = py::none(), py::arg("save") = py::none(),
        py::arg("columns") = std::vector<std::string>{}, py::arg("shard") = py::none(),
        py::arg("resume") = false,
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
        "keeps, as --columns (default all); shard: 'K/N', run only the K-th of N slices as --shard "
        "does, writing its record, summary and manifest into out_dir for `musclesim "
        "sweep-merge` (progress on stderr); resume: run only the shard's runs missing from "
        "its record in out_dir, as --resume (the summary then holds every run of the shard). "
        "The model's own settings apply to every run.");
}

} // namespace musclesim::python
