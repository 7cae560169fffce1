#pragma once
// Running gnuplot (internal to the io library): the figure and animation writers' common part.

#include <functional>
#include <string>

namespace musclesim::io::detail {

/// `text` as a gnuplot single-quoted string ('' stands for one quote).
std::string gnuplotQuoted(const std::string& text);

/// Runs gnuplot on `script(partial_path)`, which must draw into `partial_path` (a temporary
/// file beside `path`), then moves the result to `path`. Throws PlotError naming `path` and
/// `what` ("figure", "animation") if gnuplot is missing, fails or stops reading.
void runGnuplotInto(const std::string& path, const char* what,
                    const std::function<std::string(const std::string&)>& script);

} // namespace musclesim::io::detail
