#pragma once
// One row of a table, built in a reused buffer and written with a single fwrite (internal to the
// io library): each number in the fewest digits that read back as the same double
// (formatNumber(value)'s bytes: "0.3", not "0.29999999999999999"). A run's table is ~26,000
// numbers, so formatting them one string and one printf call each would cost more than the
// simulation (benchmarks/run_instructions.md measures the writing).

#include <cstddef>
#include <cstdio>
#include <vector>

namespace musclesim::io::detail {

class TableRowBuffer {
public:
    /// `separator` goes between numbers (',' for CSV, '\t' for OpenSim's tables).
    explicit TableRowBuffer(char separator) : m_separator(separator), m_text(1024) {}

    /// Appends `value` (after the separator unless it is the line's first).
    void add(double value);

    /// Writes the line and a newline to `file` and starts a new line. Write errors are left to
    /// the caller's ferror() check (AtomicFile.h does it).
    void writeTo(std::FILE* file);

private:
    char m_separator;
    std::vector<char> m_text; // grown, never shrunk: its first m_length chars are the line
    std::size_t m_length = 0;
};

} // namespace musclesim::io::detail
