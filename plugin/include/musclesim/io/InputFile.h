#pragma once
/** @file
Reading a whole input file (a model, a runs file, a table), refusing before it opens it what is
not a regular file: a pipe would block the read and a device never ends.
*/

#include <stdexcept>
#include <string>

namespace musclesim::io {

/// An input file musclesim cannot read; the message names the file and why.
class InputFileError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// The bytes of the file at `path`, the `what` of the messages ("model file", "runs file").
/// Throws InputFileError "<path>: a folder, not the <what> ...", "<path>: not a regular file (a
/// device or a pipe), so not the <what>" or "<path>: cannot open the <what>".
std::string readInputFile(const std::string& path, const std::string& what);

} // namespace musclesim::io
