// 200 random arms across physiological ranges (tests/support/RandomArms.h; the full 10,000-case
// sweep is build/bin/musclesim_robustness_sweep): each must run to its end with finite outputs, or
// stop with a reported error giving the time and state. No crash, no NaN, no stray exception.

#include "support/RandomArms.h"

#include <gtest/gtest.h>

namespace musclesim {
namespace {

TEST(RobustnessSweep, TwoHundredRandomArmsRunOrReportWhyNot) {
    setLogSink([](LogLevel, const std::string&) {}); // warnings are expected here, not shown
    int completed = 0, reported = 0;
    for (unsigned k = 0; k < 200; ++k) {
        const bench::RandomCase c = bench::randomCase(/*seed=*/1, k);
        bench::CaseOutcome outcome;
        ASSERT_NO_THROW(outcome = bench::runCase(c, 0.5)) << "case " << k;
        EXPECT_TRUE(outcome.finite) << "case " << k;
        if (outcome.completed) {
            ++completed;
        } else {
            ++reported;
            EXPECT_NE(outcome.failure.find("stopped at t = "), std::string::npos)
                << "case " << k << ": " << outcome.failure;
            EXPECT_NE(outcome.failure.find("biceps.activation = "), std::string::npos)
                << "case " << k << ": " << outcome.failure;
        }
    }
    setLogSink(nullptr);
    std::cout << "[ measured ] 200 random arms: " << completed << " completed, " << reported
              << " stopped with a reported error\n";
    EXPECT_GT(completed, 150); // the ranges are physiological: most cases simply run
}

} // namespace
} // namespace musclesim
