#include "musclesim/io/Storage.h"

#include "musclesim/io/AtomicFile.h"

#include <charconv>
#include <stdexcept>

namespace musclesim::io {

std::string formatFixed(double value, int precision, int width) {
    char digits[400]; // the longest fixed double (about 310 digits) and 20 decimals
    const auto [end, error] =
        std::to_chars(digits, digits + sizeof(digits), value, std::chars_format::fixed, precision);
    std::string text = error == std::errc() ? std::string(digits, end) : std::string("nan");
    if (static_cast<int>(text.size()) < width) {
        text.insert(0, static_cast<std::size_t>(width) - text.size(), ' ');
    }
    return text;
}

std::string formatStorage(const StorageTable& table, int precision, StorageLayout layout) {
    if (precision < 1 || precision > 20) {
        throw std::invalid_argument("output_precision = " + std::to_string(precision) +
                                    "; allowed: 1 to 20 decimals");
    }
    const int width = 8 + precision;
    std::string text = table.name + "\nversion=1\nnRows=" + std::to_string(table.rows.size()) +
                       "\nnColumns=" + std::to_string(table.labels.size()) +
                       "\ninDegrees=" + (table.in_degrees ? "yes" : "no") + "\n";
    if (layout == StorageLayout::SimmMotion) {
        // C's %lf: 6 decimals, no padding.
        const std::string range = table.rows.empty()
                                      ? "0.000000 0.000000"
                                      : formatFixed(table.rows.front().front(), 6, 0) + " " +
                                            formatFixed(table.rows.back().front(), 6, 0);
        text += "\n# SIMM Motion File Header:\nname " + table.name + "\ndatacolumns " +
                std::to_string(table.labels.size()) + "\ndatarows " +
                std::to_string(table.rows.size()) + "\notherdata 1\nrange " + range + "\n";
    }
    text += "endheader\n";
    for (std::size_t c = 0; c < table.labels.size(); ++c) {
        text += (c ? "\t" : "") + table.labels[c];
    }
    text += "\n";
    for (const std::vector<double>& row : table.rows) {
        if (row.size() != table.labels.size()) {
            throw std::invalid_argument(table.name + ": a row of " + std::to_string(row.size()) +
                                        " values under " + std::to_string(table.labels.size()) +
                                        " labels");
        }
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (c) {
                text += '\t';
            }
            text += formatFixed(row[c], precision, width);
        }
        text += '\n';
    }
    return text;
}

void writeStorageFile(const StorageTable& table, const std::string& path, int precision,
                      StorageLayout layout) {
    writeTextFileAtomically(path, formatStorage(table, precision, layout));
}

} // namespace musclesim::io
