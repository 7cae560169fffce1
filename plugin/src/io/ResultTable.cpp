#include "musclesim/io/ResultTable.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/CsvWriter.h"
#include "musclesim/io/Sto.h"

#include <cstdio>
#include <stdexcept>

namespace musclesim::io {

namespace {
bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
void requireTableExtension(const std::string& path, const std::string& option) {
    if (!endsWith(path, ".sto") && !endsWith(path, ".csv")) {
        throw std::invalid_argument(option + " " + path + ": the extension must be .sto or .csv");
    }
}
} // namespace

void requireWritableTablePath(const std::string& path, const std::string& option) {
    requireTableExtension(path, option);
    requireOutputFolder(path, option);
}

void writeResultTable(const SimulationResult& result, const std::string& path,
                      const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& provenance) {
    requireTableExtension(path, "output");
    const std::string marker = result.completed
                                   ? ""
                                   : "stopped at t = " + formatNumber(result.stopped_at_s) +
                                         " s: " + result.failure_message;
    const std::string sidecar = path + ".error";
    if (endsWith(path, ".sto")) {
        std::vector<std::pair<std::string, std::string>> metadata = provenance;
        if (!result.completed) {
            metadata.emplace_back("musclesim_incomplete", marker);
        }
        writeSto(result.trajectory, path, name, metadata);
    } else {
        writeCsv(result.trajectory, path);
        if (!result.completed) {
            writeFileAtomically(sidecar,
                                [&](std::FILE* f) { std::fprintf(f, "%s\n", marker.c_str()); });
        }
    }
    if (result.completed) {
        std::remove(sidecar.c_str());
    }
}

} // namespace musclesim::io
