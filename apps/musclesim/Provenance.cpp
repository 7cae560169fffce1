#include "Provenance.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace musclesim::app {

namespace {

std::string& commandLine() {
    static std::string text;
    return text;
}

/// A word as a POSIX shell would need it to read it back as one argument.
std::string shellQuoted(const std::string& word) {
    const bool plain = !word.empty() &&
                       word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+=/.,:@%") == std::string::npos;
    if (plain) {
        return word;
    }
    std::string quoted = "'";
    for (char c : word) {
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return quoted + "'";
}

std::string fnv1a64OfFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::uint64_t hash = 14695981039346656037ull; // FNV-1a offset basis
    for (std::istreambuf_iterator<char> it(file), end; it != end; ++it) {
        hash ^= static_cast<unsigned char>(*it);
        hash *= 1099511628211ull; // FNV prime
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

} // namespace

void recordCommandLine(int argc, char** argv) {
    std::string& text = commandLine();
    text.clear();
    for (int i = 0; i < argc; ++i) {
        text += (i ? " " : "") + shellQuoted(argv[i]);
    }
    for (char& c : text) { // one header line, whatever the arguments held
        c = (c == '\n' || c == '\r') ? ' ' : c;
    }
}

std::vector<std::pair<std::string, std::string>> describeProvenance(const std::string& model_path) {
    return {{"musclesim_version", MUSCLESIM_VERSION},
            {"musclesim_model", model_path},
            {"musclesim_model_fnv1a64", fnv1a64OfFile(model_path)},
            {"musclesim_command", commandLine()}};
}

} // namespace musclesim::app
