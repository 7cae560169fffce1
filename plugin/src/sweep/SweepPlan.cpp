#include "musclesim/sweep/SweepPlan.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/InputFile.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace musclesim::sweep {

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

double parseFiniteNumber(const std::string& text, const std::string& where) {
    const std::optional<double> value = parseNumber(text);
    if (!value || !std::isfinite(*value)) {
        throw std::invalid_argument(where + ": '" + text + "' is not a finite number");
    }
    return *value;
}

} // namespace

std::vector<SweepRun> readSweepRunsFile(const std::string& path) {
    std::istringstream file(io::readInputFile(path, "runs file (--runs)"));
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
        SweepRun run;
        for (std::size_t c = 0; c < header.size(); ++c) {
            if (fields[c].empty()) {
                continue; // an empty field leaves the model's own value (or the sweep's option)
            }
            if (header[c] == "excitation") {
                run.excitation = fields[c];
                io::checkExcitationText(fields[c], where + ": excitation");
            } else if (header[c] == "t_end") {
                run.t_end_s = parseFiniteNumber(fields[c], where + " (t_end)");
            } else {
                run.settings.emplace_back(header[c], fields[c]);
            }
        }
        runs.push_back(std::move(run));
        if (runs.size() > kMaxSweepRuns) {
            throw std::invalid_argument(where + ": more than " + std::to_string(kMaxSweepRuns) +
                                        " runs in one file; split the sweep");
        }
    }
    return runs;
}

SweepGrid parseSweepGrid(const std::string& text) {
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
    const double start = parseFiniteNumber(parts[0], "--grid " + text + " (START)");
    const double stop = parseFiniteNumber(parts[1], "--grid " + text + " (STOP)");
    const double count_value = parseFiniteNumber(parts[2], "--grid " + text + " (COUNT)");
    if (count_value < 1 || count_value != std::floor(count_value) ||
        count_value > static_cast<double>(kMaxSweepRuns) || (count_value == 1 && start != stop)) {
        throw std::invalid_argument("--grid " + text + ": COUNT " + parts[2] +
                                    " is not allowed; it must be a whole number from 1 to " +
                                    std::to_string(kMaxSweepRuns) +
                                    " (1 only when START equals STOP)");
    }
    const auto count = static_cast<std::size_t>(count_value);
    SweepGrid grid{text.substr(0, equals), {}};
    grid.values.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        grid.values.push_back(formatNumber(count == 1
                                               ? start
                                               : start + (stop - start) * static_cast<double>(i) /
                                                             static_cast<double>(count - 1)));
    }
    return grid;
}

SweepDefinition::SweepDefinition(std::vector<SweepRun> rows, std::vector<SweepGrid> grids)
    : m_rows(std::move(rows)), m_grids(std::move(grids)) {
    if (m_rows.empty()) {
        throw std::invalid_argument("a sweep needs at least one run");
    }
    std::size_t total = m_rows.size();
    for (const SweepGrid& grid : m_grids) {
        if (grid.values.empty()) {
            throw std::invalid_argument("grid " + grid.name + ": no values");
        }
        if (total > kMaxSweepRuns / grid.values.size()) {
            throw std::invalid_argument(
                "grid " + grid.name + ": the sweep would have " + std::to_string(total) + " x " +
                std::to_string(grid.values.size()) + " runs, more than " +
                std::to_string(kMaxSweepRuns) + "; split it into several sweeps");
        }
        total *= grid.values.size();
        m_per_row *= grid.values.size();
    }
}

SweepRun SweepDefinition::run(std::size_t number) const {
    SweepRun run = m_rows[number / m_per_row];
    run.number = number;
    std::size_t rest = number % m_per_row;
    std::size_t place = m_per_row;
    for (const SweepGrid& grid : m_grids) {
        place /= grid.values.size(); // the runs one step of this grid spans
        run.settings.emplace_back(grid.name, grid.values[rest / place]);
        rest %= place;
    }
    return run;
}

std::vector<SweepRun> SweepDefinition::runs(std::size_t first, std::size_t end) const {
    std::vector<SweepRun> runs;
    runs.reserve(end - first);
    for (std::size_t number = first; number < end; ++number) {
        runs.push_back(run(number));
    }
    return runs;
}

SweepDefinition defineSweep(const std::optional<std::string>& runs_file,
                            const std::vector<std::string>& grids) {
    std::vector<SweepGrid> parsed;
    for (const std::string& text : grids) {
        parsed.push_back(parseSweepGrid(text));
    }
    return SweepDefinition(runs_file ? readSweepRunsFile(*runs_file)
                                     : std::vector<SweepRun>{SweepRun{}},
                           std::move(parsed));
}

std::vector<SweepRun> crossWithGrids(std::vector<SweepRun> runs,
                                     const std::vector<SweepGrid>& grids) {
    const SweepDefinition sweep(std::move(runs), grids);
    return sweep.runs(0, sweep.size());
}

Shard parseShard(const std::string& text) {
    const auto slash = text.find('/');
    const std::optional<double> k =
        slash == std::string::npos ? std::nullopt : parseNumber(text.substr(0, slash));
    const std::optional<double> n =
        slash == std::string::npos ? std::nullopt : parseNumber(text.substr(slash + 1));
    const bool whole = k && n && *k == std::floor(*k) && *n == std::floor(*n);
    if (!whole || *n < 1 || *k < 1 || *k > *n || *n > static_cast<double>(kMaxSweepRuns)) {
        throw std::invalid_argument("--shard " + text +
                                    ": expected K/N with whole numbers 1 <= K <= N, e.g. 2/8");
    }
    return {static_cast<long>(*k), static_cast<long>(*n)};
}

std::pair<std::size_t, std::size_t> shardRange(std::size_t total, const Shard& shard) {
    const auto k = static_cast<std::size_t>(shard.index);
    const auto n = static_cast<std::size_t>(shard.count);
    return {(k - 1) * total / n, k * total / n};
}

std::vector<SweepRun> selectShard(const SweepDefinition& sweep, const Shard& shard) {
    const auto [first, end] = shardRange(sweep.size(), shard);
    return sweep.runs(first, end);
}

} // namespace musclesim::sweep
