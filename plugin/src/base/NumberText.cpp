#include "musclesim/base/NumberText.h"

#include <array>
#include <charconv>
#include <limits>

namespace musclesim {

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string formatNumber(double value, int significant_digits) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::general, significant_digits);
    return std::string(buffer.data(), result.ptr);
}

namespace {
/// `text` without the leading '+' that from_chars does not take (strtod and OpenSim's files do).
std::string_view withoutPlusSign(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') {
        text.remove_prefix(1);
    }
    return text;
}
} // namespace

std::optional<double> parseNumber(std::string_view text) {
    text = withoutPlusSign(text);
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    if (text.empty() || result.ec != std::errc() || result.ptr != end) {
        return std::nullopt;
    }
    return value;
}

std::string whyNotANumber(std::string_view text) {
    const std::string_view digits = withoutPlusSign(text);
    double value = 0.0;
    const char* end = digits.data() + digits.size();
    const auto result = std::from_chars(digits.data(), end, value);
    if (result.ec != std::errc::result_out_of_range || result.ptr != end) {
        return "not a number";
    }
    // Out of range either way: the exponent's sign says which.
    const auto e = digits.find_first_of("eE");
    const bool small = e != std::string_view::npos && e + 1 < digits.size() && digits[e + 1] == '-';
    return small ? "too small for a double: a magnitude must be 0 or at least " +
                       formatNumber(std::numeric_limits<double>::denorm_min(), 2)
                 : "too large for a double: its magnitude must be at most " +
                       formatNumber(std::numeric_limits<double>::max(), 2);
}

std::string describeNotANumber(std::string_view text) {
    return "'" + std::string(text) + "' is " + whyNotANumber(text);
}

} // namespace musclesim
