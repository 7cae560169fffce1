#include "musclesim/io/Motion.h"

#include "TableRowBuffer.h"
#include "musclesim/io/AtomicFile.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace musclesim::io {

namespace {

constexpr double kDegreesPerRadian = 180.0 / M_PI;

/// "/jointset/elbow/elbow_coord_0/value" -> "elbow_coord_0"; "" for any other label.
std::string coordinateOf(const std::string& label) {
    const std::string prefix = "/jointset/", suffix = "/value";
    if (label.rfind(prefix, 0) != 0 || label.size() <= prefix.size() + suffix.size() ||
        label.compare(label.size() - suffix.size(), suffix.size(), suffix) != 0) {
        return "";
    }
    const std::string path = label.substr(0, label.size() - suffix.size());
    return path.substr(path.rfind('/') + 1);
}

} // namespace

void writeMotion(const Trajectory& trajectory, const std::string& path, const std::string& name) {
    const auto& labels = trajectory.getOpenSimLabels();
    std::vector<std::size_t> columns;
    std::vector<std::string> coordinates;
    for (std::size_t c = 0; c < labels.size(); ++c) {
        const std::string coordinate = coordinateOf(labels[c]);
        if (!coordinate.empty()) {
            columns.push_back(c);
            coordinates.push_back(coordinate);
        }
    }
    if (coordinates.empty()) {
        throw std::invalid_argument(path + ": the run has no coordinate to write as a motion");
    }
    writeFileAtomically(path, [&](std::FILE* f) {
        std::fprintf(f, "%s\nversion=1\nnRows=%zu\nnColumns=%zu\ninDegrees=yes\nendheader\ntime",
                     name.c_str(), trajectory.getNumRows(), coordinates.size() + 1);
        for (const std::string& coordinate : coordinates) {
            std::fprintf(f, "\t%s", coordinate.c_str());
        }
        std::fputc('\n', f);
        detail::TableRowBuffer line('\t');
        for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
            line.add(trajectory.get(r, 0));
            for (std::size_t c : columns) {
                line.add(trajectory.get(r, c) * kDegreesPerRadian);
            }
            line.writeTo(f);
        }
    });
}

} // namespace musclesim::io
