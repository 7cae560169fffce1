#include "musclesim/sweep/SweepMerge.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/sweep/SweepShard.h"
#include "musclesim/sweep/SweepSummary.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace musclesim::sweep {

namespace fs = std::filesystem;

namespace {

/// A complete shard, as its manifest describes it.
struct ShardManifest {
    std::string path; ///< the manifest
    std::string hash;
    std::string shard; ///< "K/N"
    std::size_t first = 0, end = 0, total = 0;
    std::string summary_path;
    bool merged = false; ///< written by a merge: a result, not a shard to merge again
};

ShardManifest readManifest(const fs::path& path) {
    std::ifstream file(path);
    ShardManifest m;
    m.path = path.string();
    std::string line;
    if (!std::getline(file, line) || line != "musclesim sweep shard") {
        throw std::invalid_argument(m.path + ": not a musclesim sweep manifest (its first line "
                                             "should be 'musclesim sweep shard')");
    }
    bool has_runs = false;
    std::string summary;
    while (std::getline(file, line)) {
        std::istringstream fields(line);
        std::string key;
        fields >> key;
        if (key == "sweep") {
            fields >> m.hash;
        } else if (key == "shard") {
            fields >> m.shard;
        } else if (key == "runs") {
            has_runs = static_cast<bool>(fields >> m.first >> m.end >> m.total);
        } else if (key == "summary") {
            fields >> summary;
        } else if (key == "merged") {
            m.merged = true;
        }
    }
    if (m.hash.empty() || m.shard.empty() || !has_runs || summary.empty() || m.first > m.end ||
        m.end > m.total) {
        throw std::invalid_argument(m.path + ": a manifest cut short or damaged (it needs sweep, "
                                             "shard, runs FIRST END TOTAL and summary lines)");
    }
    m.summary_path = (path.parent_path() / summary).string();
    return m;
}

std::string describe(const ShardManifest& m) {
    return m.summary_path + " (shard " + m.shard + ", runs " + std::to_string(m.first) + " to " +
           std::to_string(m.end) + ")";
}

std::string rangeText(std::size_t first, std::size_t end) {
    return end == first + 1 ? "run " + std::to_string(first)
                            : "runs " + std::to_string(first) + " to " + std::to_string(end - 1);
}

/// Appends the summary lines of one shard to `out`, checking each: the header as the first
/// shard's, one line per run of the shard in run order, each with its line end.
void appendShardSummary(const ShardManifest& m, std::string& header, std::string& out,
                        std::size_t& failed) {
    std::ifstream file(m.summary_path, std::ios::binary);
    if (!file) {
        throw std::invalid_argument(m.summary_path + ": missing (its manifest " + m.path +
                                    " names it)");
    }
    const std::string text((std::istreambuf_iterator<char>(file)),
                           std::istreambuf_iterator<char>());
    const auto header_end = text.find('\n');
    if (header_end == std::string::npos) {
        throw std::invalid_argument(m.summary_path + ": cut short before the end of its header");
    }
    const std::string this_header = text.substr(0, header_end + 1);
    if (header.empty()) {
        header = this_header;
    } else if (this_header != header) {
        throw std::invalid_argument(m.summary_path +
                                    ": its header differs from the other shards' (another model)");
    }
    const std::size_t num_muscles = sweepSummaryMuscleCount(this_header);
    std::size_t expected = m.first;
    std::size_t position = header_end + 1;
    for (int line_number = 2; position < text.size(); ++line_number) {
        const auto line_end = text.find('\n', position);
        const std::string where = m.summary_path + ":" + std::to_string(line_number);
        if (line_end == std::string::npos) {
            throw std::invalid_argument(where +
                                        ": cut short (no line end): the file is "
                                        "truncated; run shard " +
                                        m.shard + " again with --resume");
        }
        const std::string line = text.substr(position, line_end + 1 - position);
        const std::string number = line.substr(0, line.find(','));
        if (number != std::to_string(expected)) {
            throw std::invalid_argument(where + ": run " + number + " where run " +
                                        std::to_string(expected) + " should be" +
                                        (expected >= m.end ? " (past the shard's last run " +
                                                                 std::to_string(m.end - 1) +
                                                                 ": a duplicated or foreign line)"
                                                           : ""));
        }
        try {
            failed += parseSweepSummaryLine(line, num_muscles).outcome.completed ? 0 : 1;
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(where + ": " + e.what() + "; run shard " + m.shard +
                                        " again (without --resume)");
        }
        out += line;
        ++expected;
        position = line_end + 1;
    }
    if (expected != m.end) {
        throw std::invalid_argument(
            m.summary_path + ": ends after " +
            (expected == m.first ? "its header" : "run " + std::to_string(expected - 1)) +
            ", its shard " + m.shard + " holds " + rangeText(m.first, m.end) +
            ": the file is truncated; run the shard again with --resume");
    }
}

/// The shard K/N of a file named <prefix>shard_K_of_N<suffix>, if `name` is one.
std::optional<Shard> shardInName(const std::string& name, const std::string& prefix,
                                 const std::string& suffix) {
    const std::string head = prefix + "shard_";
    if (name.size() <= head.size() + suffix.size() || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
        return std::nullopt;
    }
    const std::string middle =
        name.substr(head.size(), name.size() - head.size() - suffix.size()); // K_of_N
    const auto of = middle.find("_of_");
    const auto digits = [](const std::string& text) {
        return !text.empty() && text.size() < 10 &&
               text.find_first_not_of("0123456789") == std::string::npos;
    };
    if (of == std::string::npos || !digits(middle.substr(0, of)) ||
        !digits(middle.substr(of + 4))) {
        return std::nullopt;
    }
    return Shard{std::stol(middle.substr(0, of)), std::stol(middle.substr(of + 4))};
}

/// The complete shards' manifests in `folder`, appended to `shards`. A record without its
/// manifest (a shard stopped or still running) is refused, as is a folder with no complete shard.
void readShardsOfFolder(const std::string& folder, std::vector<ShardManifest>& shards) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        throw std::invalid_argument(folder + ": not a folder");
    }
    std::size_t found = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        const auto record_shard = shardInName(name, "progress_", ".csv");
        if (name == "sweep.txt" || shardInName(name, "sweep_", ".txt")) {
            ShardManifest m = readManifest(entry.path());
            if (!m.merged) {
                shards.push_back(std::move(m));
                ++found;
            }
        } else if (record_shard) {
            const fs::path manifest =
                entry.path().parent_path() / shardFiles(*record_shard).manifest;
            if (!fs::exists(manifest)) {
                throw std::invalid_argument(
                    entry.path().string() + ": shard " + std::to_string(record_shard->index) + "/" +
                    std::to_string(record_shard->count) +
                    " is not complete (a record without its manifest " +
                    manifest.filename().string() +
                    "): it was stopped or is still running; run it again with --resume");
            }
        }
    }
    if (found == 0) {
        throw std::invalid_argument(folder +
                                    ": no complete sweep shard (no sweep_shard_K_of_N.txt or "
                                    "sweep.txt written by musclesim sweep)");
    }
}

void requireOneSweep(const std::vector<ShardManifest>& shards) {
    for (const ShardManifest& m : shards) {
        if (m.hash != shards.front().hash) {
            throw std::invalid_argument(m.path + ": sweep " + m.hash + ", but " +
                                        shards.front().path + " is of sweep " +
                                        shards.front().hash +
                                        ": outputs of two different sweeps (model, runs or "
                                        "settings differ); merge each sweep's shards on their own");
        }
    }
}

/// The shards with runs, in run order, covering every run of the sweep exactly once; sorts
/// `shards`. A run twice or missing is refused, naming the runs and shards.
std::vector<const ShardManifest*> shardsCoveringTheSweep(std::vector<ShardManifest>& shards) {
    std::sort(shards.begin(), shards.end(), [](const ShardManifest& a, const ShardManifest& b) {
        return a.first != b.first ? a.first < b.first : a.end < b.end;
    });
    const std::size_t total = shards.front().total;
    std::size_t covered = 0;
    std::vector<const ShardManifest*> in_order;
    for (const ShardManifest& m : shards) {
        if (m.first == m.end) {
            continue; // a shard with no runs (more shards than runs)
        }
        if (m.first < covered) {
            const ShardManifest& other = *in_order.back();
            throw std::invalid_argument(rangeText(m.first, std::min(covered, m.end)) +
                                        " twice: in " + describe(other) + " and in " + describe(m) +
                                        "; merge the shards of one sharding only");
        }
        if (m.first > covered) {
            throw std::invalid_argument(rangeText(covered, m.first) + " of " +
                                        std::to_string(total) +
                                        " missing: no complete shard in the folders given holds "
                                        "them (next is " +
                                        describe(m) + "); run that shard and merge again");
        }
        in_order.push_back(&m);
        covered = m.end;
    }
    if (covered < total) {
        throw std::invalid_argument(rangeText(covered, total) + " of " + std::to_string(total) +
                                    " missing: no complete shard in the folders given holds "
                                    "them; run that shard and merge again");
    }
    return in_order;
}

/// The merged summary.csv and its manifest sweep.txt (which says it was merged).
void writeMergedSweep(const std::string& output_directory, const std::string& summary,
                      const MergeReport& report) {
    fs::create_directories(output_directory);
    io::writeTextFileAtomically(report.summary_path, summary);
    std::ostringstream manifest;
    manifest << "musclesim sweep shard\n"
             << "sweep " << report.sweep_hash << "\n"
             << "shard 1/1\n"
             << "runs 0 " << report.runs << " " << report.runs << "\n"
             << "summary summary.csv\n"
             << "failed " << report.failed << "\n"
             << "merged " << report.shards << " shards\n";
    io::writeTextFileAtomically((fs::path(output_directory) / "sweep.txt").string(),
                                manifest.str());
}

} // namespace

MergeReport mergeSweepShards(const std::vector<std::string>& folders,
                             const std::string& output_directory) {
    if (folders.empty()) {
        throw std::invalid_argument("sweep-merge: no folders given");
    }
    std::vector<ShardManifest> shards;
    for (const std::string& folder : folders) {
        readShardsOfFolder(folder, shards);
    }
    requireOneSweep(shards);
    const std::vector<const ShardManifest*> in_order = shardsCoveringTheSweep(shards);

    MergeReport report;
    report.sweep_hash = shards.front().hash;
    report.shards = in_order.size();
    report.runs = shards.front().total;
    std::string header, lines;
    for (const ShardManifest* m : in_order) {
        appendShardSummary(*m, header, lines, report.failed);
    }
    report.summary_path = (fs::path(output_directory) / "summary.csv").string();
    writeMergedSweep(output_directory, header + lines, report);
    return report;
}

} // namespace musclesim::sweep
