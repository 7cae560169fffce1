#include "musclesim/io/ControlsFile.h"

#include "OsimElement.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/io/Sto.h"
#include "musclesim/physics/functions/ControlLinear.h"
#include "musclesim/physics/functions/PiecewiseFunctions.h"
#include "musclesim/simbody/GcvSpline.h"

#include <filesystem>
#include <functional>

namespace musclesim::io {

namespace {

using ColumnFunction = std::function<std::shared_ptr<const ExcitationSource>(
    std::vector<double> time, std::vector<double> values)>;

/// Reads `path` and builds a function of each non-time column with `make`.
ControlsByActuator readColumns(const std::string& path, const ColumnFunction& make,
                               const std::function<std::string(const std::string&)>& actuator) {
    StoTable table;
    try {
        table = readSto(path);
    } catch (const std::exception& e) {
        throw ControlsFileError(std::string("controls file ") + e.what());
    }
    // readSto has checked that the first column is "time".
    if (table.labels.size() < 2) {
        throw ControlsFileError(path + ": controls file with a time column only; it needs a "
                                       "column per actuator");
    }
    std::vector<double> time;
    for (const auto& row : table.rows) {
        time.push_back(row[0]);
    }
    ControlsByActuator controls;
    for (std::size_t c = 1; c < table.labels.size(); ++c) {
        std::vector<double> values;
        for (const auto& row : table.rows) {
            values.push_back(row[c]);
        }
        const std::string name = actuator(table.labels[c]);
        if (controls.count(name)) {
            throw ControlsFileError(path + ": column '" + table.labels[c] + "' controls '" + name +
                                    "', which an earlier column already controls");
        }
        try {
            controls[name] = make(time, values);
        } catch (const InvalidParameterError& e) {
            // The function's x is the time column, its y this column.
            throw ControlsFileError(path + ": column '" + table.labels[c] +
                                    "' (x = time, y = " + "its values): " + e.what());
        }
    }
    return controls;
}

} // namespace

std::string resolveControlsFile(const std::string& name, const std::string& model_path) {
    namespace fs = std::filesystem;
    const fs::path given(name);
    if (given.is_absolute() || fs::exists(given)) {
        if (!fs::exists(given)) {
            throw ControlsFileError("controls file " + name + " does not exist");
        }
        return name;
    }
    const fs::path beside = fs::path(model_path).parent_path() / given;
    if (fs::exists(beside)) {
        return beside.string();
    }
    throw ControlsFileError("controls file '" + name + "' is neither in the working folder (" +
                            fs::current_path().string() + ") nor beside the model (" +
                            beside.string() + ")");
}

ControlsByActuator readPrescribedControls(const std::string& path, int interpolation_method) {
    if (interpolation_method < 0 || interpolation_method > 7) {
        throw ControlsFileError(
            path + ": interpolation_method = " + std::to_string(interpolation_method) +
            " is out of range; allowed: 0 (piecewise constant), 1 (linear, OpenSim's default), "
            "3 (cubic), 5 (quintic) (2, 4, 6, 7: splines of half order (method + 1) / 2)");
    }
    const ColumnFunction make =
        [&](std::vector<double> time,
            std::vector<double> values) -> std::shared_ptr<const ExcitationSource> {
        if (interpolation_method == 0) {
            return std::make_shared<PiecewiseConstantFunction>(std::move(time), std::move(values));
        }
        return std::make_shared<GcvSpline>((interpolation_method + 1) / 2, std::move(time),
                                           std::move(values), 0.0);
    };
    return readColumns(path, make, detail::lastPathComponent);
}

ControlsByActuator readControlSetControls(const std::string& path) {
    if (path.find(".sto") == std::string::npos) {
        return readControlSetFile(path); // OpenSim's own test: any other name is a ControlSet
    }
    const ColumnFunction make =
        [](std::vector<double> time,
           std::vector<double> values) -> std::shared_ptr<const ExcitationSource> {
        return std::make_shared<ControlLinear>(std::move(time), std::move(values),
                                               ControlLinear::Options{});
    };
    const auto actuator = [](const std::string& label) {
        const std::string suffix = ".excitation";
        std::string name = detail::lastPathComponent(label);
        if (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            name.erase(name.size() - suffix.size());
        }
        return name;
    };
    return readColumns(path, make, actuator);
}

} // namespace musclesim::io
