#include "musclesim/io/CsvWriter.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace musclesim::io {

void writeCsv(const Trajectory& trajectory, const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"),
                                                         &std::fclose);
    if (!file) {
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    const auto& names = trajectory.getColumnNames();
    for (std::size_t c = 0; c < names.size(); ++c) {
        std::fprintf(file.get(), c ? ",%s" : "%s", names[c].c_str());
    }
    std::fputc('\n', file.get());
    for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
        for (std::size_t c = 0; c < names.size(); ++c) {
            std::fprintf(file.get(), c ? ",%.17g" : "%.17g", trajectory.get(r, c));
        }
        std::fputc('\n', file.get());
    }
    if (std::ferror(file.get())) {
        throw std::runtime_error("error while writing " + path);
    }
}

} // namespace musclesim::io
