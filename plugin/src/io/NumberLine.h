#pragma once
// A line of numbers for the table writers (internal to the io library): each number in the
// fewest digits that read back as the same double (formatNumber(value)'s bytes: "0.3", not
// "0.29999999999999999"), appended to one reused buffer and written with a single fwrite per
// line. A run's table is ~26,000 numbers; through fprintf("%s") of a 17-digit std::string each,
// writing the default run's .sto took 45.3 M instructions, more than simulating it; now 13.6 M
// (benchmarks/run_instructions.md).

#include <cstddef>
#include <cstdio>
#include <vector>

namespace musclesim::io::detail {

class NumberLine {
public:
    /// `separator` goes between numbers (',' for CSV, '\t' for OpenSim's tables).
    explicit NumberLine(char separator) : m_separator(separator), m_text(1024) {}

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
