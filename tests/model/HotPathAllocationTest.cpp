// The hot path allocates nothing: after a first evaluation, the derivative musclesim's
// integrators call (model/PinTreeDynamics.h) and the muscles' solve make no heap allocation, for
// the study arm (one Millard muscle) and OpenSim's arm26 (six Thelen muscles, two joints). Every
// operator new of this test program is counted.

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/model/PinTreeDynamics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
    ++g_allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace musclesim {
namespace {

void expectNoAllocationPerEvaluation(const std::string& model_file) {
    const BuiltModel model(io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/" + model_file));
    std::unique_ptr<PinTreeDynamics> dynamics = PinTreeDynamics::make(model);
    ASSERT_NE(dynamics, nullptr) << model_file;
    const SimTK::State initial = model.makeInitialState(true);
    const SimTK::Vector& y0 = initial.getY();
    SimTK::Vector y1 = y0;
    for (int i = 0; i < y1.size(); ++i) {
        y1[i] += 1e-6 * (1 + i % 3);
    }
    std::vector<double> ydot(static_cast<std::size_t>(y0.size()));
    ASSERT_TRUE(dynamics->evaluate(0.0, y0.getContiguousScalarData(), ydot.data()));
    const long before = g_allocations.load();
    for (int k = 0; k < 1000; ++k) {
        const SimTK::Vector& y = k % 2 ? y1 : y0;
        ASSERT_TRUE(dynamics->evaluate(1e-4 * k, y.getContiguousScalarData(), ydot.data()));
    }
    EXPECT_EQ(g_allocations.load() - before, 0)
        << model_file << ": allocations in 1000 evaluations";
}

TEST(HotPath, TheStudyArmsDerivativeAllocatesNothing) {
    expectNoAllocationPerEvaluation("study_arm.osim");
}

TEST(HotPath, Arm26sDerivativeAllocatesNothing) {
    expectNoAllocationPerEvaluation("arm26_nowrap_steps.osim");
}

TEST(HotPath, TheCounterSeesAnAllocation) {
    // The replaced operator new is the one in use: a vector's growth is counted.
    const long before = g_allocations.load();
    std::vector<int> grown(1000, 1);
    EXPECT_GT(g_allocations.load() - before, 0);
    EXPECT_EQ(grown.size(), 1000u);
}

} // namespace
} // namespace musclesim
