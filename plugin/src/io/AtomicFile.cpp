#include "musclesim/io/AtomicFile.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/types.h>
#include <unistd.h>

namespace musclesim::io {

namespace {

std::string hostName() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') {
        return "host";
    }
    for (char* c = name; *c; ++c) {
        *c = *c == '/' || *c == '-' ? '_' : *c; // one file-name part, split at its last '-'
    }
    return name;
}

} // namespace

std::string partialPathFor(const std::string& path) {
    return path + ".partial-" + hostName() + "-" + std::to_string(getpid());
}

void removeStalePartials(const std::string& path) {
    const std::filesystem::path target(path);
    const std::string prefix = target.filename().string() + ".partial-" + hostName() + "-";
    std::error_code error;
    const std::filesystem::path folder =
        target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (name.compare(0, prefix.size(), prefix) != 0) {
            continue;
        }
        const std::string pid_text = name.substr(prefix.size());
        if (pid_text.empty() || pid_text.size() > 9 ||
            pid_text.find_first_not_of("0123456789") != std::string::npos) {
            continue;
        }
        const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
        if (pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) {
            std::filesystem::remove(entry.path(), error);
        }
    }
}

void requireReplaceableFile(const std::string& path, const std::string& option) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        throw std::invalid_argument(option + " " + path +
                                    ": not a regular file (a folder, a device or a pipe); an "
                                    "output replaces only a file: give a file name");
    }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
    requireReplaceableFile(path, "cannot write");
    // Same directory, so the rename is atomic.
    removeStalePartials(path);
    const std::string temporary = partialPathFor(path);
    std::FILE* file = std::fopen(temporary.c_str(), "w");
    if (!file) {
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    try {
        write(file);
    } catch (...) {
        std::fclose(file);
        std::remove(temporary.c_str());
        throw;
    }
    const bool failed = std::ferror(file) != 0;
    if (std::fclose(file) != 0 || failed) {
        std::remove(temporary.c_str());
        throw std::runtime_error("error while writing " + path);
    }
    try {
        requireReplaceableFile(path, "cannot write"); // it may have become one meanwhile
    } catch (...) {
        std::remove(temporary.c_str());
        throw;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw std::runtime_error("cannot move the finished file into place at " + path + ": " +
                                 reason);
    }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
    writeFileAtomically(path,
                        [&](std::FILE* file) { std::fwrite(text.data(), 1, text.size(), file); });
}

void requireOutputFolder(const std::string& path, const std::string& option) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code error;
    if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
        throw std::invalid_argument(option + " " + path + ": the folder " + folder.string() +
                                    " does not exist; create it first");
    }
    requireReplaceableFile(path, option);
}

namespace {

/// The path as the file system resolves it (links and '..' followed), for comparing.
std::filesystem::path resolved(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical =
        std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
    return error ? std::filesystem::absolute(path) : canonical;
}

} // namespace

void requireDistinctFiles(const std::vector<NamedPath>& outputs,
                          const std::vector<NamedPath>& inputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::filesystem::path output = resolved(outputs[i].path);
        for (const NamedPath& input : inputs) {
            if (output == resolved(input.path)) {
                throw std::invalid_argument(outputs[i].option + " " + outputs[i].path +
                                            ": the same file as " + input.option + " " +
                                            input.path +
                                            ", which it would replace; an output "
                                            "never replaces what the run reads");
            }
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (output == resolved(outputs[j].path)) {
                throw std::invalid_argument(outputs[i].option + " " + outputs[i].path +
                                            ": the same file as " + outputs[j].option + " " +
                                            outputs[j].path + "; give each output its own file");
            }
        }
    }
}

} // namespace musclesim::io
