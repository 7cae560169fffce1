#pragma once
/** @file
What OpenSim's tabulated functions share (docs/EXCITATIONS.md): the validation of their
x and y arrays and OpenSim's interval search. OpenSim evaluates these with its own operation order
and tie rules; musclesim reproduces both, so its values agree with OpenSim's to the last bit where
the formulas are the same.
*/

#include <cstddef>
#include <vector>

namespace musclesim {

/// OpenSim's absolute "equal within roundoff" for knot times (SimmMacros.h ROUNDOFF_ERROR).
constexpr double kOpenSimRoundoff = 2e-13;
/// OpenSim's floor on a knot spacing in divided differences (TINY_NUMBER).
constexpr double kOpenSimTinySpacing = 1e-7;

namespace detail {

/// Throws InvalidParameterError naming `function`'s property unless x and y have the same size,
/// at least `min_points` entries, finite values and strictly increasing x (OpenSim tolerates
/// repeated or decreasing x in some of these functions and then divides by a floored spacing or
/// returns a value decided by its search; musclesim refuses them).
void validateFunctionData(const char* function, const std::vector<double>& x,
                          const std::vector<double>& y, std::size_t min_points,
                          const char* why_min_points);

/// OpenSim's bisection for the interval of t among n >= 2 knots, for x_0 < t < x_{n-1}: the k with
/// x_k <= t <= x_{k+1}, and at an interior knot whichever of its two intervals the search path
/// reaches first (the knot's side depends on n, not on a rule).
std::size_t findOpenSimInterval(const std::vector<double>& x, double t);

} // namespace detail
} // namespace musclesim
