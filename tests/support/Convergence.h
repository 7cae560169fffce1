#pragma once
// Shared measurements of the integrator tests: the observed order of convergence and the worst
// difference of two sampled columns.

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

namespace musclesim::test {

/// Richardson: with errors C h^p, (q(h) − q(h/2)) / (q(h/2) − q(h/4)) = 2^p, for h = 0.02 s.
/// `result_with_step(h)` is the quantity after a fixed time with every step h [s].
inline double observedOrder(const std::function<double(double)>& result_with_step) {
    const double q1 = result_with_step(0.02);
    const double q2 = result_with_step(0.01);
    const double q4 = result_with_step(0.005);
    const double order = std::log2((q1 - q2) / (q2 - q4));
    std::cout << "[ measured ] observed order " << order << "\n";
    return order;
}

/// The largest |a_i − b_i| over the common length.
inline double worstDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        worst = std::max(worst, std::abs(a[i] - b[i]));
    }
    return worst;
}

} // namespace musclesim::test
