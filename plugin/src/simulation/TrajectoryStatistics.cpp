#include "musclesim/simulation/TrajectoryStatistics.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <stdexcept>

namespace musclesim {

ColumnExtremes findExtremes(const Trajectory& trajectory, const std::string& column) {
    const std::size_t c = trajectory.findColumn(column);
    const std::size_t t = trajectory.findColumn("time");
    if (trajectory.getNumRows() == 0) {
        throw std::out_of_range("trajectory is empty: no extremes of '" + column + "'");
    }
    ColumnExtremes e{trajectory.get(0, c), trajectory.get(0, t), trajectory.get(0, c),
                     trajectory.get(0, t)};
    for (std::size_t r = 1; r < trajectory.getNumRows(); ++r) {
        const double v = trajectory.get(r, c);
        if (v < e.minimum) {
            e.minimum = v;
            e.minimum_time_s = trajectory.get(r, t);
        }
        if (v > e.maximum) {
            e.maximum = v;
            e.maximum_time_s = trajectory.get(r, t);
        }
    }
    return e;
}

double valueAtTime(const Trajectory& trajectory, const std::string& column, double time_s) {
    const std::size_t c = trajectory.findColumn(column);
    const std::size_t t = trajectory.findColumn("time");
    for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
        if (std::abs(trajectory.get(r, t) - time_s) <= 1e-9) {
            return trajectory.get(r, c);
        }
    }
    throw std::out_of_range("trajectory has no row at t = " + formatNumber(time_s) + " s");
}

} // namespace musclesim
