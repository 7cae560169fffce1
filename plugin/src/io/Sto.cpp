#include "musclesim/io/Sto.h"

#include "TableRowBuffer.h"
#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/InputFile.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

namespace musclesim::io {

std::string StoTable::getMetadata(const std::string& key) const {
    for (const auto& [k, v] : metadata) {
        if (k == key) {
            return v;
        }
    }
    return "";
}

std::size_t StoTable::findColumn(const std::string& label) const {
    const auto it = std::find(labels.begin(), labels.end(), label);
    if (it == labels.end()) {
        throw std::out_of_range("table has no column '" + label + "'");
    }
    return static_cast<std::size_t>(it - labels.begin());
}

std::vector<double> StoTable::getColumn(const std::string& label) const {
    const std::size_t c = findColumn(label);
    std::vector<double> column;
    column.reserve(rows.size());
    for (const auto& row : rows) {
        column.push_back(row[c]);
    }
    return column;
}

namespace {
std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
        const auto tab = line.find('\t', start);
        fields.push_back(line.substr(start, tab - start));
        if (tab == std::string::npos) {
            return fields;
        }
        start = tab + 1;
    }
}

std::string withoutCarriageReturn(std::string line) {
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return line;
}
} // namespace

StoTable readSto(const std::string& path) {
    std::istringstream file;
    try {
        file.str(readInputFile(path, "table"));
    } catch (const InputFileError& e) {
        throw StoError(e.what());
    }
    StoTable table;
    std::string line;
    int line_number = 0;
    bool header_ended = false;
    while (std::getline(file, line)) {
        ++line_number;
        line = withoutCarriageReturn(line);
        if (line == "endheader") {
            header_ended = true;
            break;
        }
        const auto equals = line.find('=');
        if (equals == std::string::npos) {
            if (line_number == 1) {
                table.name = line;
                continue;
            }
            // A motion file's SIMM header (OpenSim's .mot): a blank line, a comment, then
            // "name N", "datacolumns N", "datarows N", "otherdata 1", "range T0 T1".
            const std::string word = line.substr(0, line.find(' '));
            if (line.empty() || line[0] == '#') {
                continue;
            }
            if (word == "name" || word == "datacolumns" || word == "datarows" ||
                word == "otherdata" || word == "range") {
                table.metadata.emplace_back(
                    word, line.size() > word.size() ? line.substr(word.size() + 1) : std::string());
                continue;
            }
            throw StoError(path + ":" + std::to_string(line_number) + ": header line '" + line +
                           "' is not key=value (and the header has not ended with 'endheader')");
        }
        table.metadata.emplace_back(line.substr(0, equals), line.substr(equals + 1));
    }
    if (!header_ended) {
        throw StoError(path + ": no 'endheader' line: not a .sto file");
    }
    if (!std::getline(file, line)) {
        throw StoError(path + ":" + std::to_string(line_number + 1) +
                       ": no column labels after endheader");
    }
    ++line_number;
    table.labels = splitTabs(withoutCarriageReturn(line));
    if (table.labels.empty() || table.labels[0] != "time") {
        throw StoError(path + ":" + std::to_string(line_number) + ": the first column label is '" +
                       (table.labels.empty() ? "" : table.labels[0]) + "', expected 'time'");
    }
    while (std::getline(file, line)) {
        ++line_number;
        line = withoutCarriageReturn(line);
        if (line.empty()) {
            continue;
        }
        const auto fields = splitTabs(line);
        if (fields.size() != table.labels.size()) {
            throw StoError(path + ":" + std::to_string(line_number) + ": " +
                           std::to_string(fields.size()) + " values, but " +
                           std::to_string(table.labels.size()) + " column labels");
        }
        std::vector<double> row;
        row.reserve(fields.size());
        for (const std::string& field : fields) {
            // OpenSim's Storage pads its numbers to a width ("%16.8lf"): the blanks around a
            // number are not part of it.
            const auto first = field.find_first_not_of(' ');
            const std::string number =
                first == std::string::npos
                    ? field
                    : field.substr(first, field.find_last_not_of(' ') - first + 1);
            const std::optional<double> value = parseNumber(number); // locale-independent
            if (!value) {
                throw StoError(path + ":" + std::to_string(line_number) + ": '" + field +
                               "' is not a number");
            }
            row.push_back(*value);
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

void writeSto(const Trajectory& trajectory, const std::string& path, const std::string& name,
              const std::vector<std::pair<std::string, std::string>>& extra_metadata) {
    writeFileAtomically(path, [&](std::FILE* f) {
        const auto& labels = trajectory.getOpenSimLabels();
        std::fprintf(f, "%s\ninDegrees=no\nnColumns=%zu\nnRows=%zu\nDataType=double\nversion=3\n",
                     name.c_str(), labels.size(), trajectory.getNumRows());
        for (const auto& [key, value] : extra_metadata) {
            std::fprintf(f, "%s=%s\n", key.c_str(), value.c_str());
        }
        std::fprintf(f, "endheader\n");
        for (std::size_t c = 0; c < labels.size(); ++c) {
            std::fprintf(f, c ? "\t%s" : "%s", labels[c].c_str());
        }
        std::fputc('\n', f);
        detail::TableRowBuffer line('\t'); // the shortest digits that read back exactly
        for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
            for (std::size_t c = 0; c < labels.size(); ++c) {
                line.add(trajectory.get(r, c));
            }
            line.writeTo(f);
        }
    });
}

} // namespace musclesim::io
