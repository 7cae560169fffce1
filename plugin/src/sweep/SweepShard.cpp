#include "musclesim/sweep/SweepShard.h"

#include "ShardLock.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/sweep/SweepIdentity.h"
#include "musclesim/sweep/SweepSummary.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

namespace musclesim::sweep {

namespace {

std::string recordTitle(const std::string& hash, const Shard& shard, std::size_t first,
                        std::size_t end, std::size_t total) {
    return "# musclesim sweep " + hash + " shard " + std::to_string(shard.index) + "/" +
           std::to_string(shard.count) + " runs " + std::to_string(first) + " to " +
           std::to_string(end) + " of " + std::to_string(total) + "\n";
}

/// The run number a summary line starts with, if it is a whole number.
bool lineRunNumber(const std::string& line, std::size_t& number) {
    const auto comma = line.find(',');
    if (comma == 0 || comma == std::string::npos) {
        return false;
    }
    number = 0;
    for (std::size_t i = 0; i < comma; ++i) {
        if (line[i] < '0' || line[i] > '9') {
            return false;
        }
        number = number * 10 + static_cast<std::size_t>(line[i] - '0');
    }
    return true;
}

/// The summary lines of a record by run number. A last line without its line end (the process
/// was killed while writing it) is dropped and cut from the file, so appending continues cleanly.
std::map<std::size_t, std::string> readRecord(const std::string& path, const std::string& title,
                                              const std::string& header, std::size_t first,
                                              std::size_t end) {
    std::map<std::size_t, std::string> lines;
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        return lines; // nothing recorded yet
    }
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    file.close();
    if (text.compare(0, title.size(), title) != 0) {
        throw std::invalid_argument(
            path + ": the record of another sweep or shard (its first line is '" +
            text.substr(0, text.find('\n')) + "', this one's '" +
            title.substr(0, title.size() - 1) +
            "'); give another --out-dir, or run without --resume to start this shard afresh");
    }
    std::size_t position = title.size();
    if (text.compare(position, header.size(), header) != 0) {
        throw std::invalid_argument(path + ": its second line is not this sweep's summary header");
    }
    position += header.size();
    const std::size_t num_muscles = sweepSummaryMuscleCount(header);
    while (position < text.size()) {
        const auto line_end = text.find('\n', position);
        if (line_end == std::string::npos) {
            std::filesystem::resize_file(path, position); // a line cut short: run it again
            break;
        }
        const std::string line = text.substr(position, line_end + 1 - position);
        std::size_t number = 0;
        if (!lineRunNumber(line, number) || number < first || number >= end) {
            throw std::invalid_argument(path + ": line '" + line.substr(0, line.size() - 1) +
                                        "' is not a summary line of a run of this shard");
        }
        try {
            parseSweepSummaryLine(line, num_muscles);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(path + ": " + e.what() +
                                        "; the record is damaged: run without --resume to start "
                                        "this shard afresh");
        }
        lines.emplace(number, line);
        position = line_end + 1;
    }
    return lines;
}

/// A kill while a table was being written leaves its temporary file (io/AtomicFile.h) beside
/// where the table goes: removed before those runs run again. Only this shard's runs' files are
/// touched; a neighbouring shard may be writing into the same folder.
void removeTablesCutShort(const std::vector<SweepRun>& to_run, const std::string& folder) {
    std::set<std::string> prefixes; // "run_<n>.csv.partial-" of each run to run
    std::set<std::filesystem::path> folders;
    for (const SweepRun& run : to_run) {
        const std::filesystem::path table(runTablePath(folder, run.number));
        prefixes.insert(table.filename().string() + ".partial-");
        folders.insert(table.parent_path());
    }
    for (const std::filesystem::path& runs : folders) {
        std::error_code error;
        for (const auto& entry : std::filesystem::directory_iterator(runs, error)) {
            const std::string name = entry.path().filename().string();
            const auto partial = name.find(".partial-");
            if (partial != std::string::npos && prefixes.count(name.substr(0, partial + 9)) > 0) {
                std::filesystem::remove(entry.path(), error);
            }
        }
    }
}

std::string clockTime(std::chrono::system_clock::time_point when) {
    const std::time_t t = std::chrono::system_clock::to_time_t(when);
    std::tm utc{};
    gmtime_r(&t, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%H:%M:%S UTC", &utc);
    return text;
}

std::string seconds(double s) {
    char text[32];
    if (s < 120) {
        std::snprintf(text, sizeof text, "%.0f s", s);
    } else if (s < 7200) {
        std::snprintf(text, sizeof text, "%.0f min", s / 60);
    } else {
        std::snprintf(text, sizeof text, "%.1f h", s / 3600);
    }
    return text;
}

/// The shard's completion record opened for appending, one flushed write per summary line (a
/// kill loses at most the line being written); closed when it goes.
class RecordAppender {
public:
    explicit RecordAppender(const std::string& path)
        : m_path(path), m_file(std::fopen(path.c_str(), "ab")) {
        if (!m_file) {
            throw std::runtime_error(m_path + ": cannot append to the record");
        }
    }
    ~RecordAppender() { std::fclose(m_file); }
    RecordAppender(const RecordAppender&) = delete;
    RecordAppender& operator=(const RecordAppender&) = delete;

    void append(const std::string& line) {
        if (std::fputs(line.c_str(), m_file) < 0 || std::fflush(m_file) != 0) {
            throw std::runtime_error(m_path + ": cannot append to the record");
        }
    }

private:
    std::string m_path;
    std::FILE* m_file;
};

/// A progress line every twentieth of the runs and at the end: done, failed, rate and the time
/// left (with the clock time it ends).
class ShardProgress {
public:
    explicit ShardProgress(std::string who)
        : m_who(std::move(who)), m_started(std::chrono::steady_clock::now()) {}

    /// The line to log after `done` of `total` runs, or "" between twentieths.
    std::string update(std::size_t done, std::size_t total, bool completed) {
        m_failed += completed ? 0 : 1;
        const int twentieth = static_cast<int>(20 * done / total);
        if (twentieth <= m_last_twentieth && done != total) {
            return "";
        }
        m_last_twentieth = twentieth;
        const double elapsed_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
        const double rate = static_cast<double>(done) / std::max(elapsed_s, 1e-9);
        const double left_s = static_cast<double>(total - done) / rate;
        char text[160];
        std::snprintf(text, sizeof text, "%zu/%zu runs (%d%%), %zu failed, %.1f runs/s, ", done,
                      total, static_cast<int>(100 * done / total), m_failed, rate);
        if (done == total) {
            return m_who + text + "done";
        }
        const auto ends = std::chrono::system_clock::now() +
                          std::chrono::duration_cast<std::chrono::system_clock::duration>(
                              std::chrono::duration<double>(left_s));
        return m_who + text + "about " + seconds(left_s) + " left (ends ~" + clockTime(ends) + ")";
    }

private:
    std::string m_who;
    std::chrono::steady_clock::time_point m_started;
    std::size_t m_failed = 0;
    int m_last_twentieth = 0;
};

/// "2 thread(s)", with why when fewer than asked: "2 thread(s) (of --threads 64: 12 runs, 2
/// hardware threads)".
std::string threadsText(int requested, std::size_t num_runs) {
    const int used = sweepThreads(requested, num_runs);
    std::string text = std::to_string(used) + " thread(s)";
    if (used < requested) {
        text += " (of --threads " + std::to_string(requested) + ": " + std::to_string(num_runs) +
                " run(s), " + std::to_string(std::thread::hardware_concurrency()) +
                " hardware threads)";
    }
    return text;
}

/// The runs of `runs` with no line in `lines` yet, in run order.
std::vector<SweepRun> runsNotRecorded(const std::vector<SweepRun>& runs,
                                      const std::map<std::size_t, std::string>& lines) {
    std::vector<SweepRun> to_run;
    for (const SweepRun& run : runs) {
        if (lines.count(run.number) == 0) {
            to_run.push_back(run);
        }
    }
    return to_run;
}

/// The shard's summary: the header and every recorded line in run order. Returns how many runs
/// failed.
std::size_t writeShardSummary(const std::string& path, const std::string& header,
                              const std::map<std::size_t, std::string>& lines) {
    std::size_t failed = 0;
    io::writeFileAtomically(path, [&](std::FILE* file) {
        std::fputs(header.c_str(), file);
        for (const auto& [number, line] : lines) {
            std::fputs(line.c_str(), file);
            failed += sweepSummaryLineStatus(line) == "failed" ? 1 : 0;
        }
    });
    return failed;
}

/// The manifest that says the shard is complete (sweep-merge reads it).
void writeShardManifest(const std::string& path, const ShardReport& report, const Shard& shard,
                        const ShardFiles& names, std::size_t first, std::size_t end,
                        std::size_t sweep_size) {
    std::ostringstream manifest;
    manifest << "musclesim sweep shard\n"
             << "sweep " << report.sweep_hash << "\n"
             << "shard " << shard.index << "/" << shard.count << "\n"
             << "runs " << first << " " << end << " " << sweep_size << "\n"
             << "summary " << names.summary << "\n"
             << "failed " << report.failed << "\n";
    io::writeTextFileAtomically(path, manifest.str());
}

} // namespace

ShardFiles shardFiles(const Shard& shard) {
    if (shard.count == 1) {
        return {"progress_shard_1_of_1.csv", "summary.csv", "sweep.txt"};
    }
    const std::string tag =
        "shard_" + std::to_string(shard.index) + "_of_" + std::to_string(shard.count);
    return {"progress_" + tag + ".csv", "summary_" + tag + ".csv", "sweep_" + tag + ".txt"};
}

ShardReport runSweepShard(const SweepDefinition& sweep, const Shard& shard,
                          const SweepOptions& options, bool resume,
                          const std::function<void(const std::string&)>& log) {
    const std::vector<SweepRun> runs = selectShard(sweep, shard);
    const std::size_t sweep_size = sweep.size();
    const std::size_t first = runs.empty() ? 0 : runs.front().number;
    const std::size_t end = runs.empty() ? 0 : runs.back().number + 1;
    const std::vector<std::string> muscles = readSweepMuscleNames(options.model_path);
    ShardReport report;
    report.runs_in_shard = runs.size();
    report.sweep_hash = computeSweepHash(io::readOsimFileText(options.model_path), sweep, options);

    checkSweep(runs, options); // bad input is refused before anything is written
    const std::filesystem::path folder(options.output_directory);
    std::filesystem::create_directories(folder);
    const ShardFiles names = shardFiles(shard);
    const std::string tag =
        "shard_" + std::to_string(shard.index) + "_of_" + std::to_string(shard.count);
    const detail::ShardLock lock((folder / ("." + tag + ".lock")).string(),
                                 "shard " + std::to_string(shard.index) + "/" +
                                     std::to_string(shard.count) + " in " + folder.string());
    const std::string record_path = (folder / names.record).string();
    const std::string manifest_path = (folder / names.manifest).string();
    report.summary_path = (folder / names.summary).string();
    const std::string title = recordTitle(report.sweep_hash, shard, first, end, sweep_size);
    const std::string header = sweepSummaryHeader(muscles);

    std::map<std::size_t, std::string> lines;
    if (resume) {
        lines = readRecord(record_path, title, header, first, end);
    }
    // Until the shard is complete again, no manifest says it is.
    std::filesystem::remove(manifest_path);
    if (lines.empty()) {
        io::writeTextFileAtomically(record_path, title + header);
    }
    report.done_before = lines.size();
    const std::vector<SweepRun> to_run = runsNotRecorded(runs, lines);
    if (resume && options.save == SaveMode::Full) {
        removeTablesCutShort(to_run, options.output_directory);
    }

    auto say = [&](const std::string& line) {
        if (log && !line.empty()) {
            log(line);
        }
    };
    const std::string who = "musclesim sweep shard " + std::to_string(shard.index) + "/" +
                            std::to_string(shard.count) + ": ";
    say(who +
        (runs.empty() ? std::string("no runs")
                      : "runs " + std::to_string(first) + " to " + std::to_string(end - 1)) +
        " of " + std::to_string(sweep_size) + ", " + std::to_string(runs.size()) +
        " in this shard" +
        (resume ? ", " + std::to_string(lines.size()) + " already recorded" : std::string()) +
        ", " + std::to_string(to_run.size()) + " to run on " +
        threadsText(options.threads, to_run.size()) + ", sweep " + report.sweep_hash);

    {
        RecordAppender record(record_path);
        ShardProgress progress(who);
        SweepOptions run_options = options;
        run_options.progress = [&](std::size_t done, std::size_t total,
                                   const SweepOutcome& outcome) {
            // to_run is in run order (selectShard keeps it).
            const SweepRun& run =
                *std::lower_bound(to_run.begin(), to_run.end(), outcome.run_number,
                                  [](const SweepRun& r, std::size_t n) { return r.number < n; });
            const std::string line = sweepSummaryLine(run, outcome, muscles, options);
            record.append(line);
            lines.emplace(outcome.run_number, line);
            say(progress.update(done, total, outcome.completed));
        };
        runCheckedSweep(to_run, run_options); // checked above, with the shard's runs
    }
    report.ran = to_run.size();
    report.failed = writeShardSummary(report.summary_path, header, lines);
    writeShardManifest(manifest_path, report, shard, names, first, end, sweep_size);
    return report;
}

} // namespace musclesim::sweep
