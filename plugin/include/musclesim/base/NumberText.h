#pragma once
/** @file
Numbers as text, the same in every locale: formatting with std::to_chars and parsing with
std::from_chars, never printf/strtod, whose decimal separator follows the process's LC_NUMERIC (an
embedder that calls setlocale would otherwise get "0,5" in files and misread "0.5"). Every
musclesim reader, writer and message uses these.
*/

#include <optional>
#include <string>
#include <string_view>

namespace musclesim {

/// The fewest digits that read back as the same double (e.g. "0.1", not "0.10000000000000001"),
/// so messages show what the user wrote and files round-trip exactly. "inf", "-inf", "nan" for
/// non-finite values.
std::string formatNumber(double value);

/// `value` with `significant_digits` significant digits (printf's %.<n>g without its locale).
std::string formatNumber(double value, int significant_digits);

/// The number `text` spells, or nothing unless all of it is one number: an optional sign,
/// digits with an optional '.', an optional exponent; "inf", "infinity" and "nan" (any case) too.
/// No surrounding blanks.
std::optional<double> parseNumber(std::string_view text);

/// Why parseNumber refuses `text`, for messages: "too large for a double: its magnitude must be
/// at most 1.8e+308" (or too small), or "not a number".
std::string whyNotANumber(std::string_view text);

/// "'<text>' is " + whyNotANumber(text).
std::string describeNotANumber(std::string_view text);

} // namespace musclesim
