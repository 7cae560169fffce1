#include "CsvTable.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace musclesim::test {

namespace {
std::vector<std::string> splitComma(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) {
        fields.push_back(field);
    }
    return fields;
}
} // namespace

CsvTable CsvTable::read(const std::string& path) {
    std::ifstream file(path);
    if (!file) {
        throw std::runtime_error("cannot open reference table " + path);
    }
    CsvTable table;
    table.m_path = path;
    std::string line;
    if (!std::getline(file, line)) {
        throw std::runtime_error(path + ": empty file, expected a header line");
    }
    table.m_names = splitComma(line);
    int line_number = 1;
    while (std::getline(file, line)) {
        ++line_number;
        if (line.empty()) {
            continue;
        }
        const std::vector<std::string> fields = splitComma(line);
        if (fields.size() != table.m_names.size()) {
            throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " +
                                     std::to_string(fields.size()) + " fields, header has " +
                                     std::to_string(table.m_names.size()));
        }
        std::vector<double> row;
        row.reserve(fields.size());
        for (const std::string& field : fields) {
            char* end = nullptr;
            const double value = std::strtod(field.c_str(), &end);
            if (end == field.c_str() || *end != '\0') {
                throw std::runtime_error(path + ":" + std::to_string(line_number) +
                                         ": not a number: '" + field + "'");
            }
            row.push_back(value);
        }
        table.m_rows.push_back(std::move(row));
    }
    return table;
}

std::vector<double> CsvTable::getColumn(const std::string& name) const {
    for (std::size_t c = 0; c < m_names.size(); ++c) {
        if (m_names[c] == name) {
            std::vector<double> column;
            column.reserve(m_rows.size());
            for (const auto& row : m_rows) {
                column.push_back(row[c]);
            }
            return column;
        }
    }
    throw std::out_of_range(m_path + ": no column '" + name + "'");
}

std::string dataPath(const std::string& relative) {
    return std::string(MUSCLESIM_DATA_DIR) + "/" + relative;
}

std::string modelPath(const std::string& relative) {
    return std::string(MUSCLESIM_MODELS_DIR) + "/" + relative;
}

} // namespace musclesim::test
