#include "musclesim/io/CsvWriter.h"

#include "TableRowBuffer.h"
#include "musclesim/io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace musclesim::io {

void writeCsv(const Trajectory& trajectory, const std::string& path) {
    writeFileAtomically(path, [&](std::FILE* file) {
        const auto& names = trajectory.getColumnNames();
        for (std::size_t c = 0; c < names.size(); ++c) {
            std::fprintf(file, c ? ",%s" : "%s", names[c].c_str());
        }
        std::fputc('\n', file);
        detail::TableRowBuffer line(',');
        for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
            for (std::size_t c = 0; c < names.size(); ++c) {
                line.add(trajectory.get(r, c));
            }
            line.writeTo(file);
        }
    });
}

} // namespace musclesim::io
