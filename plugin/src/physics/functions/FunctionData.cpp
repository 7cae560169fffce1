#include "musclesim/physics/functions/FunctionData.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <string>

namespace musclesim::detail {

void validateFunctionData(const char* function, const std::vector<double>& x,
                          const std::vector<double>& y, std::size_t min_points,
                          const char* why_min_points) {
    if (x.size() != y.size()) {
        throw InvalidParameterError(std::string(function) + ": x has " + std::to_string(x.size()) +
                                    " values and y has " + std::to_string(y.size()) +
                                    "; they must have the same number");
    }
    if (x.size() < min_points) {
        throw InvalidParameterError(std::string(function) + ": " + std::to_string(x.size()) +
                                    " points; it needs at least " + std::to_string(min_points) +
                                    " (" + why_min_points + ")");
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::string index = "[" + std::to_string(i) + "]";
        requireParameter(std::isfinite(x[i]), function, ("x" + index).c_str(), x[i],
                         "a finite time in s");
        requireParameter(std::isfinite(y[i]), function, ("y" + index).c_str(), y[i],
                         "a finite value");
        if (i > 0) {
            requireParameter(x[i] > x[i - 1], function, ("x" + index).c_str(), x[i],
                             "x strictly increasing: greater than x[" + std::to_string(i - 1) +
                                 "] = " + formatNumber(x[i - 1]));
        }
    }
}

std::size_t findOpenSimInterval(const std::vector<double>& x, double t) {
    std::size_t lo = 0, hi = x.size();
    for (;;) {
        const std::size_t k = (lo + hi) / 2;
        if (t < x[k]) {
            hi = k;
        } else if (t > x[k + 1]) {
            lo = k;
        } else {
            return k;
        }
    }
}

} // namespace musclesim::detail
