#pragma once
// What produced a result file, written into each .sto's header so a result can be reproduced from
// its file: musclesim's version, the model file and a hash of its bytes, the command line.

#include <string>
#include <utility>
#include <vector>

namespace musclesim::app {

/// Remembers the command line (called once from main).
void recordCommandLine(int argc, char** argv);

/// The header lines: musclesim_version, musclesim_model (the path as given),
/// musclesim_model_fnv1a64 (FNV-1a 64-bit of the file's bytes, 16 hex digits: enough to tell
/// whether a model file changed, not a cryptographic hash), musclesim_command.
std::vector<std::pair<std::string, std::string>> describeProvenance(const std::string& model_path);

} // namespace musclesim::app
