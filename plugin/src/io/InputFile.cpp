#include "musclesim/io/InputFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace musclesim::io {

std::string readInputFile(const std::string& path, const std::string& what) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (std::filesystem::is_directory(status)) {
        throw InputFileError(path + ": a folder, not the " + what + " (give the file itself)");
    }
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        throw InputFileError(path + ": not a regular file (a device or a pipe), so not the " +
                             what);
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw InputFileError(path + ": cannot open the " + what);
    }
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

} // namespace musclesim::io
