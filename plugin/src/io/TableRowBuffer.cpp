#include "TableRowBuffer.h"

#include <charconv>

namespace musclesim::io::detail {

namespace {

/// Room for one number: sign, 17 digits, point, exponent ("e-308"), and the separator.
constexpr std::size_t kNumberChars = 32;

} // namespace

void TableRowBuffer::add(double value) {
    if (m_text.size() < m_length + kNumberChars + 1) { // + 1: the newline writeTo adds
        m_text.resize(2 * (m_length + kNumberChars + 1));
    }
    char* out = m_text.data() + m_length;
    if (m_length > 0) {
        *out++ = m_separator;
    }
    // As formatNumber(value): to_chars, so the decimal point does not follow the locale. The
    // shortest form round-trips as 17 digits do, in fewer instructions (the default run's .sto:
    // 13.6 M against 18.7 M at 17 digits, benchmarks/run_instructions.md) and ~4% fewer bytes.
    const auto result = std::to_chars(out, m_text.data() + m_text.size(), value);
    m_length = static_cast<std::size_t>(result.ptr - m_text.data());
}

void TableRowBuffer::writeTo(std::FILE* file) {
    m_text[m_length++] = '\n'; // add() left room for it
    std::fwrite(m_text.data(), 1, m_length, file);
    m_length = 0;
}

} // namespace musclesim::io::detail
