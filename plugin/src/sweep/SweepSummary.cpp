#include "musclesim/sweep/SweepSummary.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

namespace musclesim::sweep {

namespace {
std::string number(double value) {
    return formatNumber(value, 17);
}
} // namespace

std::string sweepSummaryHeader(const std::vector<std::string>& muscles) {
    std::string header = "run,settings,excitation,t_end,status,min_angle_rad,min_angle_time_s,"
                         "max_angle_rad,max_angle_time_s,final_angle_rad";
    for (const std::string& muscle : muscles) {
        const std::string prefix = muscles.size() > 1 ? muscle + "." : "";
        header += "," + prefix + "max_fiber_force_N," + prefix + "max_fiber_force_time_s";
    }
    return header + ",message\n";
}

std::string sweepSummaryLine(const SweepRun& run, const SweepOutcome& o,
                             const std::vector<std::string>& muscles, const SweepOptions& options) {
    std::string settings;
    for (const auto& [name, value] : run.settings) {
        settings += (settings.empty() ? "" : " ") + name + "=" + value;
    }
    std::string message = o.message;
    for (char& c : message) {
        c = c == '"' ? '\'' : (c == '\n' || c == '\r') ? ' ' : c;
    }
    std::string line = std::to_string(run.number) + ",\"" + settings + "\",\"" +
                       run.excitation.value_or(options.excitation.value_or("")) + "\"," +
                       formatNumber(run.t_end_s.value_or(options.simulation.t_end_s)) + "," +
                       (o.completed ? "completed" : "failed");
    if (o.has_angle) {
        line += "," + number(o.angle_rad.minimum) + "," + number(o.angle_rad.minimum_time_s) + "," +
                number(o.angle_rad.maximum) + "," + number(o.angle_rad.maximum_time_s) + "," +
                number(o.final_angle_rad);
    } else {
        line += ",,,,,";
    }
    for (std::size_t m = 0; m < muscles.size(); ++m) {
        if (m < o.fiber_force_N.size()) {
            line += "," + number(o.fiber_force_N[m].maximum) + "," +
                    number(o.fiber_force_N[m].maximum_time_s);
        } else {
            line += ",,";
        }
    }
    return line + ",\"" + message + "\"\n";
}

std::string sweepSummaryLineStatus(const std::string& line) {
    // The fifth field; the settings and excitation before it are quoted and may hold commas.
    int field = 0;
    bool quoted = false;
    std::string status;
    for (const char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            if (++field > 4) {
                break;
            }
        } else if (field == 4) {
            status += c;
        }
    }
    return status;
}

void writeSweepSummary(const std::string& path, const std::vector<SweepRun>& runs,
                       const std::vector<SweepOutcome>& outcomes,
                       const std::vector<std::string>& muscles, const SweepOptions& options) {
    io::writeFileAtomically(path, [&](std::FILE* file) {
        std::fputs(sweepSummaryHeader(muscles).c_str(), file);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            std::fputs(sweepSummaryLine(runs[i], outcomes[i], muscles, options).c_str(), file);
        }
    });
}

std::size_t sweepSummaryMuscleCount(const std::string& header) {
    const std::size_t fields =
        static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
    return fields > 11 ? (fields - 11) / 2 : 0; // 11: the columns before and after the forces
}

namespace {

/// The fields of a CSV line whose quoted fields hold no quotes (sweepSummaryLine replaces them);
/// the quotes are removed.
std::vector<std::string> splitSummaryFields(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (const char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.emplace_back();
        } else if (c != '\n' || quoted) {
            fields.back() += c;
        }
    }
    return fields;
}

} // namespace

SweepSummaryRow parseSweepSummaryLine(const std::string& line, std::size_t num_muscles) {
    const std::string shown = line.substr(0, line.find('\n'));
    const std::vector<std::string> fields = splitSummaryFields(line);
    const std::size_t expected = 11 + 2 * num_muscles;
    if (fields.size() != expected) {
        throw std::invalid_argument("summary line '" + shown +
                                    "': " + std::to_string(fields.size()) +
                                    " fields where a run of a " + std::to_string(num_muscles) +
                                    "-muscle model has " + std::to_string(expected));
    }
    auto fail = [&](std::size_t field, const std::string& what) -> void {
        throw std::invalid_argument("summary line '" + shown + "': field " +
                                    std::to_string(field + 1) + " '" + fields[field] + "' " + what);
    };
    auto numberAt = [&](std::size_t field) -> std::optional<double> {
        if (fields[field].empty()) {
            return std::nullopt;
        }
        const std::optional<double> value = parseNumber(fields[field]);
        if (!value) {
            fail(field, "is not a number");
        }
        return value;
    };
    SweepSummaryRow row;
    const std::string& run = fields[0];
    if (run.empty() || run.size() > 18 ||
        run.find_first_not_of("0123456789") != std::string::npos) {
        fail(0, "is not a run number");
    }
    row.run_number = std::stoull(run);
    row.settings = fields[1];
    row.excitation = fields[2];
    const std::optional<double> t_end = numberAt(3);
    if (!t_end) {
        fail(3, "is not a number");
    }
    row.t_end_s = *t_end;
    SweepOutcome& o = row.outcome;
    o.run_number = row.run_number;
    if (fields[4] != "completed" && fields[4] != "failed") {
        fail(4, "is neither completed nor failed");
    }
    o.completed = fields[4] == "completed";
    std::optional<double> angle[5];
    for (std::size_t k = 0; k < 5; ++k) {
        angle[k] = numberAt(5 + k);
        if (angle[k].has_value() != angle[0].has_value()) {
            fail(5 + k, "breaks the angle columns (all five are given or none)");
        }
    }
    if (angle[0]) {
        o.has_angle = true;
        o.angle_rad = {*angle[0], *angle[1], *angle[2], *angle[3]};
        o.final_angle_rad = *angle[4];
    }
    for (std::size_t m = 0; m < num_muscles; ++m) {
        const std::optional<double> maximum = numberAt(10 + 2 * m);
        const std::optional<double> when = numberAt(11 + 2 * m);
        if (maximum.has_value() != when.has_value() ||
            (m > 0 && maximum.has_value() != !o.fiber_force_N.empty())) {
            fail(10 + 2 * m, "breaks the fiber force columns (every muscle's or none)");
        }
        if (maximum) {
            constexpr double nan = std::numeric_limits<double>::quiet_NaN();
            o.fiber_force_N.push_back({nan, nan, *maximum, *when});
        }
    }
    o.message = fields.back();
    return row;
}

} // namespace musclesim::sweep
