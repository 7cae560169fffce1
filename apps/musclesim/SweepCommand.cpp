#include "SweepCommand.h"

#include "Outputs.h"
#include "musclesim/TrajectoryStatistics.h"
#include "musclesim/io/CsvWriter.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/physics/ParameterError.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace musclesim::app {

namespace {

/// Splits one CSV line, honouring double quotes (a field like "step:0.5,3,0.3,1").
std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.emplace_back();
        } else if (c != '\r') {
            fields.back() += c;
        }
    }
    return fields;
}

double parseNumber(const std::string& text, const std::string& where) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value)) {
        throw std::invalid_argument(where + ": '" + text + "' is not a finite number");
    }
    return value;
}

std::vector<SweepRun> readRunsFile(const std::string& path) {
    std::ifstream file(path);
    if (!file) {
        throw std::invalid_argument("--runs " + path + ": cannot open the file");
    }
    std::string line;
    if (!std::getline(file, line)) {
        throw std::invalid_argument(path + ":1: empty; expected a header of --set names, "
                                           "excitation and t_end");
    }
    const std::vector<std::string> header = splitCsv(line);
    for (const std::string& name : header) {
        if (name != "excitation" && name != "t_end" && name.find('.') == std::string::npos) {
            throw std::invalid_argument(path + ":1: column '" + name +
                                        "' is neither excitation, t_end nor a --set name "
                                        "COMPONENT.PROPERTY");
        }
    }
    std::vector<SweepRun> runs;
    for (int line_number = 2; std::getline(file, line); ++line_number) {
        if (line.empty() || line == "\r") {
            continue;
        }
        const std::vector<std::string> fields = splitCsv(line);
        const std::string where = path + ":" + std::to_string(line_number);
        if (fields.size() != header.size()) {
            throw std::invalid_argument(where + ": " + std::to_string(fields.size()) +
                                        " fields, the header has " + std::to_string(header.size()));
        }
        SweepRun run{0, {}, std::nullopt, std::nullopt};
        for (std::size_t c = 0; c < header.size(); ++c) {
            if (header[c] == "excitation") {
                run.excitation = fields[c];
                parseExcitation(fields[c]); // refuse a malformed one now, not mid-sweep
            } else if (header[c] == "t_end") {
                run.t_end_s = parseNumber(fields[c], where + " (t_end)");
            } else {
                run.settings.emplace_back(header[c], fields[c]);
            }
        }
        runs.push_back(std::move(run));
    }
    return runs;
}

/// NAME=START:STOP:COUNT -> (NAME, values).
std::pair<std::string, std::vector<std::string>> parseGrid(const std::string& text) {
    const std::string form = "--grid " + text +
                             ": expected NAME=START:STOP:COUNT, e.g. "
                             "biceps.max_isometric_force=50:200:4";
    const auto equals = text.find('=');
    if (equals == std::string::npos || text.find('.') > equals) {
        throw std::invalid_argument(form);
    }
    std::vector<std::string> parts;
    std::stringstream stream(text.substr(equals + 1));
    for (std::string part; std::getline(stream, part, ':');) {
        parts.push_back(part);
    }
    if (parts.size() != 3) {
        throw std::invalid_argument(form);
    }
    const double start = parseNumber(parts[0], "--grid " + text + " (START)");
    const double stop = parseNumber(parts[1], "--grid " + text + " (STOP)");
    const double count_value = parseNumber(parts[2], "--grid " + text + " (COUNT)");
    if (count_value < 1 || count_value != std::floor(count_value) ||
        (count_value == 1 && start != stop)) {
        throw std::invalid_argument("--grid " + text +
                                    ": COUNT must be a whole number >= 1 (1 "
                                    "only when START equals STOP)");
    }
    const int count = static_cast<int>(count_value);
    std::vector<std::string> values;
    for (int i = 0; i < count; ++i) {
        values.push_back(
            formatNumber(count == 1 ? start : start + (stop - start) * i / (count - 1)));
    }
    return {text.substr(0, equals), values};
}

struct Outcome {
    bool completed = false;
    std::string message;
    ColumnExtremes angle{}, force{};
    double final_angle_rad = 0.0;
};

} // namespace

std::vector<SweepRun> planSweep(const std::optional<std::string>& runs_file,
                                const std::vector<std::string>& grids) {
    std::vector<SweepRun> runs = runs_file
                                     ? readRunsFile(*runs_file)
                                     : std::vector<SweepRun>{{0, {}, std::nullopt, std::nullopt}};
    for (const std::string& text : grids) {
        const auto [name, values] = parseGrid(text);
        std::vector<SweepRun> crossed;
        for (const SweepRun& run : runs) {
            for (const std::string& value : values) {
                SweepRun next = run;
                next.settings.emplace_back(name, value);
                crossed.push_back(std::move(next));
            }
        }
        runs = std::move(crossed);
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
        runs[k].number = k;
    }
    return runs;
}

std::vector<SweepRun> selectShard(const std::vector<SweepRun>& runs, const std::string& shard) {
    const auto slash = shard.find('/');
    char* end = nullptr;
    const long k = slash == std::string::npos ? 0 : std::strtol(shard.c_str(), &end, 10);
    const bool k_ok = slash != std::string::npos && end == shard.c_str() + slash;
    const long n = k_ok ? std::strtol(shard.c_str() + slash + 1, &end, 10) : 0;
    if (!k_ok || *end != '\0' || n < 1 || k < 1 || k > n) {
        throw std::invalid_argument("--shard " + shard +
                                    ": expected K/N with 1 <= K <= N, e.g. 2/8");
    }
    // Slice K of N: runs [floor((K-1) R / N), floor(K R / N)).
    const std::size_t total = runs.size();
    const std::size_t first = static_cast<std::size_t>(k - 1) * total / static_cast<std::size_t>(n);
    const std::size_t last = static_cast<std::size_t>(k) * total / static_cast<std::size_t>(n);
    return std::vector<SweepRun>(runs.begin() + static_cast<long>(first),
                                 runs.begin() + static_cast<long>(last));
}

int runSweep(const SweepOptions& options) {
    if (options.threads < 1) {
        throw std::invalid_argument("--threads " + std::to_string(options.threads) +
                                    ": must be >= 1");
    }
    const std::vector<SweepRun> all = planSweep(options.runs_file, options.grids);
    const std::vector<SweepRun> runs = selectShard(all, options.shard);
    std::ifstream model_file(options.model_path, std::ios::binary);
    if (!model_file) {
        throw std::invalid_argument(options.model_path + ": cannot open the model file");
    }
    std::ostringstream model_text;
    model_text << model_file.rdbuf();
    io::parseOsimText(model_text.str(), options.model_path); // refuse a bad model before starting

    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);
    std::vector<Outcome> outcomes(runs.size());
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::mutex progress_mutex;

    auto work = [&]() {
        for (std::size_t i = next++; i < runs.size(); i = next++) {
            const SweepRun& run = runs[i];
            Outcome& outcome = outcomes[i];
            try {
                std::vector<io::PropertySetting> settings;
                for (const auto& [name, value] : run.settings) {
                    settings.push_back(io::parsePropertySetting(name + "=" + value));
                }
                ModelSpec spec = io::parseOsimText(model_text.str(), options.model_path, settings);
                const auto excitation = run.excitation ? run.excitation : options.excitation;
                if (excitation) {
                    const auto source = parseExcitation(*excitation);
                    for (MuscleSpec& muscle : spec.muscles) {
                        muscle.excitation = source;
                    }
                }
                const BuiltModel model(spec);
                SimulationOptions simulation = options.simulation;
                simulation.t_end_s = run.t_end_s.value_or(simulation.t_end_s);
                const SimulationResult result = simulate(model, simulation);
                writeTable(result,
                           (directory / ("run_" + std::to_string(run.number) + ".csv")).string(),
                           "run_" + std::to_string(run.number));
                outcome.completed = result.completed;
                outcome.message = result.failure_message;
                const std::string joint = firstJointName(result.trajectory);
                if (!joint.empty() && result.trajectory.getNumRows() > 0) {
                    outcome.angle = findExtremes(result.trajectory, joint + "_angle");
                    outcome.final_angle_rad = result.trajectory.getColumn(joint + "_angle").back();
                }
                outcome.force = findExtremes(result.trajectory, "fiber_force");
            } catch (const std::exception& e) {
                outcome.completed = false;
                outcome.message = e.what();
            }
            const std::lock_guard<std::mutex> lock(progress_mutex);
            std::fprintf(stderr, "[%zu/%zu] run %zu %s\n", ++done, runs.size(), run.number,
                         outcome.completed ? "done" : "FAILED");
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < options.threads; ++t) {
        pool.emplace_back(work);
    }
    work();
    for (std::thread& thread : pool) {
        thread.join();
    }

    const std::string summary_name =
        options.shard == "1/1"
            ? "summary.csv"
            : "summary_shard_" + options.shard.substr(0, options.shard.find('/')) + "_of_" +
                  options.shard.substr(options.shard.find('/') + 1) + ".csv";
    std::ofstream summary(directory / summary_name);
    summary
        << "run,settings,excitation,t_end,status,min_angle_rad,min_angle_time_s,max_angle_rad,"
           "max_angle_time_s,final_angle_rad,max_fiber_force_N,max_fiber_force_time_s,message\n";
    int failures = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const SweepRun& run = runs[i];
        const Outcome& o = outcomes[i];
        std::string settings;
        for (const auto& [name, value] : run.settings) {
            settings += (settings.empty() ? "" : " ") + name + "=" + value;
        }
        std::string message = o.message;
        for (char& c : message) {
            c = c == '"' ? '\'' : c;
        }
        failures += o.completed ? 0 : 1;
        char numbers[512];
        std::snprintf(numbers, sizeof numbers, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g",
                      o.angle.minimum, o.angle.minimum_time_s, o.angle.maximum,
                      o.angle.maximum_time_s, o.final_angle_rad, o.force.maximum,
                      o.force.maximum_time_s);
        summary << run.number << ",\"" << settings << "\",\""
                << run.excitation.value_or(options.excitation.value_or("")) << "\","
                << formatNumber(run.t_end_s.value_or(options.simulation.t_end_s)) << ","
                << (o.completed ? "completed" : "failed") << "," << numbers << ",\"" << message
                << "\"\n";
    }
    std::printf("musclesim sweep: %zu run(s) of %zu (shard %s), %d failed; summary in %s\n",
                runs.size(), all.size(), options.shard.c_str(), failures,
                (directory / summary_name).c_str());
    return failures == 0 ? 0 : 3;
}

} // namespace musclesim::app
