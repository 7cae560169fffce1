#pragma once
// The largest absolute difference of two columns of equal length, and its row: what a whole-run
// comparison with a reference table reports.

#include <cmath>
#include <cstddef>
#include <vector>

namespace musclesim::test {

struct WorstDifference {
    double value = 0.0;
    std::size_t row = 0;
};

inline WorstDifference worstDifference(const std::vector<double>& ours,
                                       const std::vector<double>& theirs) {
    WorstDifference worst;
    for (std::size_t i = 0; i < ours.size() && i < theirs.size(); ++i) {
        if (std::abs(ours[i] - theirs[i]) > worst.value) {
            worst = {std::abs(ours[i] - theirs[i]), i};
        }
    }
    return worst;
}

} // namespace musclesim::test
