#pragma once
/** @file
The runs of a sweep: the rows of a runs file (a header of `--set` names such as
biceps.max_isometric_force, and optionally `excitation` and `t_end`; one run per row, an empty
field leaving the model's value or the sweep's option) crossed with every grid
NAME=START:STOP:COUNT (COUNT evenly spaced values from START to STOP), numbered 0..R-1 in that
order; and the K-th of N contiguous slices of them (a shard, for job arrays).
*/

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace musclesim::sweep {

/// At most this many runs in one sweep (a grid typo such as COUNT 1e10 is refused, not
/// attempted). Larger studies are several sweeps.
inline constexpr std::size_t kMaxSweepRuns = 10'000'000;

/// One run of a sweep: its number, its settings and overrides.
struct SweepRun {
    std::size_t number = 0;
    std::vector<std::pair<std::string, std::string>> settings; ///< --set name -> value
    std::optional<std::string> excitation;                     ///< "step:..." or "constant:..."
    std::optional<double> t_end_s;
};

/// A grid: a --set name and its values as text.
struct SweepGrid {
    std::string name;
    std::vector<std::string> values;
};

/// Parses NAME=START:STOP:COUNT; throws std::invalid_argument naming the option and the rule.
SweepGrid parseSweepGrid(const std::string& text);

/// Reads a runs file; throws std::invalid_argument naming the file and line at the first problem
/// (a malformed excitation is refused here, not mid-sweep).
std::vector<SweepRun> readSweepRunsFile(const std::string& path);

/// A sweep as defined, not expanded: listed runs (a runs file's rows; one run with no settings
/// without a file) crossed with grids. Run n is row n / G with the grids' values picked by
/// n mod G as mixed-radix digits, the last grid fastest (G: the product of the grids' sizes).
/// What a task of a large sweep holds instead of every run: a million-run grid of two settings
/// is two lists of a thousand values, and a shard expands only its own slice.
class SweepDefinition {
public:
    /// Throws std::invalid_argument naming the grid when it has no values or the sweep would
    /// exceed kMaxSweepRuns, and when `rows` is empty.
    SweepDefinition(std::vector<SweepRun> rows, std::vector<SweepGrid> grids);
    std::size_t size() const { return m_rows.size() * m_per_row; }
    /// Run `number` (< size()), numbered.
    SweepRun run(std::size_t number) const;
    /// Runs [first, end), in order.
    std::vector<SweepRun> runs(std::size_t first, std::size_t end) const;
    const std::vector<SweepRun>& getRows() const { return m_rows; }
    const std::vector<SweepGrid>& getGrids() const { return m_grids; }

private:
    std::vector<SweepRun> m_rows;
    std::vector<SweepGrid> m_grids;
    std::size_t m_per_row = 1; ///< G
};

/// The runs file (if any) and grids (NAME=START:STOP:COUNT) of `musclesim sweep`. Throws
/// std::invalid_argument naming the file, line or option at the first problem.
SweepDefinition defineSweep(const std::optional<std::string>& runs_file,
                            const std::vector<std::string>& grids);

/// Each run crossed with every value of each grid in turn (the last grid fastest), numbered
/// 0..R-1 in that order. Throws std::invalid_argument naming the grid when the sweep would exceed
/// kMaxSweepRuns.
std::vector<SweepRun> crossWithGrids(std::vector<SweepRun> runs,
                                     const std::vector<SweepGrid>& grids);

/// A slice "K/N" (1 <= K <= N).
struct Shard {
    long index = 1; ///< K
    long count = 1; ///< N
};
/// Parses "K/N"; throws std::invalid_argument for anything else.
Shard parseShard(const std::string& text);

/// The numbers [first, end) of the runs of one slice: [floor((K-1) R / N), floor(K R / N)).
std::pair<std::size_t, std::size_t> shardRange(std::size_t total, const Shard& shard);
/// The runs of one slice, in order, expanded from the definition (the others never are).
std::vector<SweepRun> selectShard(const SweepDefinition& sweep, const Shard& shard);

} // namespace musclesim::sweep
