// Cost per call of the physics the muscle evaluates at every derivative evaluation: each curve's
// value and derivatives, and the activation derivative. Inputs sweep the curve's domain so the
// segment search and the u-solve see representative work, not one cached point.
//
//   build/bin/musclesim_physics_benchmark

#include "musclesim/physics/ActivationDynamics.h"
#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace musclesim;

/// 1024 points spread over [start, end], visited in a scrambled order.
std::vector<double> inputs(double start, double end) {
    std::vector<double> xs(1024);
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const std::size_t j = (i * 389) % xs.size(); // 389 is coprime with 1024
        xs[i] = start + (end - start) * static_cast<double>(j) / static_cast<double>(xs.size() - 1);
    }
    return xs;
}

void benchmarkCurve(benchmark::State& state, const SegmentedQuinticBezierCurve& curve,
                    bool derivatives) {
    const std::vector<double> xs = inputs(curve.getDomainStart(), curve.getDomainEnd());
    std::size_t i = 0;
    for (auto _ : state) {
        const double x = xs[i++ & 1023];
        if (derivatives) {
            benchmark::DoNotOptimize(curve.calcValueAndDerivatives(x));
        } else {
            benchmark::DoNotOptimize(curve.calcValue(x));
        }
    }
}

void BM_ActiveForceLength_Value(benchmark::State& state) {
    benchmarkCurve(state, ActiveForceLengthCurve(), false);
}
void BM_ActiveForceLength_ValueAndDerivatives(benchmark::State& state) {
    benchmarkCurve(state, ActiveForceLengthCurve(), true);
}
void BM_ForceVelocity_ValueAndDerivatives(benchmark::State& state) {
    benchmarkCurve(state, ForceVelocityCurve(), true);
}
void BM_ForceVelocityInverse_ValueAndDerivatives(benchmark::State& state) {
    benchmarkCurve(state, ForceVelocityInverseCurve(ForceVelocityInverseCurve::forMuscle({})),
                   true);
}
void BM_FiberForceLength_ValueAndDerivatives(benchmark::State& state) {
    benchmarkCurve(state, FiberForceLengthCurve(), true);
}
void BM_TendonForceLength_ValueAndDerivatives(benchmark::State& state) {
    benchmarkCurve(state, TendonForceLengthCurve(), true);
}
void BM_TendonForceLength_Integral(benchmark::State& state) {
    const TendonForceLengthCurve curve;
    const std::vector<double> xs = inputs(curve.getDomainStart(), curve.getDomainEnd());
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(curve.calcIntegral(xs[i++ & 1023]));
    }
}

void BM_ActivationDerivative(benchmark::State& state) {
    const ActivationDynamics model;
    const std::vector<double> activations = inputs(0.0, 1.0);
    std::size_t i = 0;
    for (auto _ : state) {
        const double a = activations[i & 1023];
        const double u = activations[(i * 7 + 3) & 1023];
        ++i;
        benchmark::DoNotOptimize(model.calcDerivative(a, u));
    }
}

BENCHMARK(BM_ActiveForceLength_Value);
BENCHMARK(BM_ActiveForceLength_ValueAndDerivatives);
BENCHMARK(BM_ForceVelocity_ValueAndDerivatives);
BENCHMARK(BM_ForceVelocityInverse_ValueAndDerivatives);
BENCHMARK(BM_FiberForceLength_ValueAndDerivatives);
BENCHMARK(BM_TendonForceLength_ValueAndDerivatives);
BENCHMARK(BM_TendonForceLength_Integral);
BENCHMARK(BM_ActivationDerivative);

} // namespace

BENCHMARK_MAIN();
