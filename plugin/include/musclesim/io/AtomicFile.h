#pragma once
/** @file
Writing a file so that no reader ever sees it half-written: the content goes to a temporary file
beside the target, which is renamed over the target only when complete. A process killed
mid-write leaves at most the temporary file, never a truncated file under the final name.
*/

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace musclesim::io {

/// The temporary file beside `path` that this process writes it into:
/// `<path>.partial-<host>-<pid>` (host and pid keep concurrent writers apart, also on a cluster's
/// shared folder).
std::string partialPathFor(const std::string& path);

/// Removes the temporary files of `path` that processes of this host left when they were killed
/// (their pid no longer runs); another host's are left alone, as they may still be writing.
void removeStalePartials(const std::string& path);

/// Throws std::invalid_argument "<option> <path>: not a regular file ..." if `path` exists and is
/// not a regular file (a folder, a device, a pipe): an output replaces only a file. Every
/// writer checks it at the last moment, before it renames its finished file over `path`.
void requireReplaceableFile(const std::string& path, const std::string& option);

/// Calls `write` with a stream on a temporary file beside `path`, then renames it to `path`
/// (first removing what killed writers of `path` left, removeStalePartials).
/// Throws std::runtime_error naming `path` if the file cannot be written or renamed (the
/// temporary file is removed), and std::invalid_argument, writing nothing, if `path` is not a
/// regular file (requireReplaceableFile).
void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write);

/// Writes `text` to `path` the same way.
void writeTextFileAtomically(const std::string& path, const std::string& text);

/// Throws std::invalid_argument "<option> <path>: the folder ... does not exist" unless the
/// folder `path` would go into exists, and refuses a `path` that exists and is not a regular
/// file (a folder, a device, a pipe: an output replaces only a file): checked before a long
/// run, not after it.
void requireOutputFolder(const std::string& path, const std::string& option);

/// An output given by an option: the option's name and the path.
struct NamedPath {
    std::string option; ///< "--out", or "the model" for an input
    std::string path;
};

/// Throws std::invalid_argument naming both unless every output is a file of its own: none is
/// one of `inputs` (an output never replaces what the run reads) or another output.
void requireDistinctFiles(const std::vector<NamedPath>& outputs,
                          const std::vector<NamedPath>& inputs);

} // namespace musclesim::io
