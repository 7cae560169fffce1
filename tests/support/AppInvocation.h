#pragma once
// Running the musclesim app from a test as a user would, in a shell: its exit code and what it
// printed. MUSCLESIM_APP is the app's path (the test target's compile definition).

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace musclesim::test {

struct Invocation {
    int exit_code;
    std::string output; // stdout and stderr together
};

/// Runs `musclesim <arguments>` in a shell (after `environment`, e.g. "PATH=...:$PATH ") and
/// captures its output and exit code.
inline Invocation runApp(const std::string& arguments, const std::string& environment = "") {
    const std::string command =
        environment + std::string(MUSCLESIM_APP) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    Invocation result{-1, ""};
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) {
        result.output.append(buffer, n);
    }
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

/// A file's bytes ("" if it cannot be read).
inline std::string fileText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace musclesim::test
