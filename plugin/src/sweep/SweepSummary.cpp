#include "musclesim/sweep/SweepSummary.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"

#include <cstdio>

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

} // namespace musclesim::sweep
