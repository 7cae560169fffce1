// What a reflex costs: one stretch-test run of the study's arm (the elbow moved from 120° to 20°
// at 90°/s, relaxed, gravity off, the app's default bs23-rosw at 1e-7, outputs every 5 ms), with
// no reflex, with a TSRT reflex (λ 60°, μ 0.25 s, 1 per rad) undelayed, and with the same reflex
// delayed by 30 ms. benchmarks/run_benchmarks.sh reports each against the run without reflex.
//
//   build/bin/musclesim_reflex_benchmark --benchmark_repetitions=5

#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace musclesim;

constexpr double kDeg = M_PI / 180.0;

/// The study's arm with its elbow moved by the stretch test's ramp and `delay_s` < 0: no reflex.
ModelSpec stretchedArm(double delay_s) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.gravity_mps2 = {0.0, 0.0, 0.0};
    spec.setEveryExcitation(std::make_shared<const ConstantExcitation>(0.0));
    for (MuscleSpec& muscle : spec.muscles) {
        muscle.parameters.default_activation = muscle.parameters.activation.minimum_activation;
    }
    RampAndHoldParameters ramp;
    ramp.from_rad = 120.0 * kDeg;
    ramp.to_rad = 20.0 * kDeg;
    ramp.speed_radps = 90.0 * kDeg;
    ramp.start_s = 0.5;
    for (PinJointSpec& joint : spec.joints) {
        if (!joint.locked) {
            joint.prescribed_angle = std::make_shared<const RampAndHold>(ramp);
            if (delay_s >= 0.0) {
                StretchThresholdLaw::Parameters p;
                p.coordinate = joint.coordinate_name;
                p.stretch_sign = -1.0;
                p.threshold_rad = 60.0 * kDeg;
                p.velocity_sensitivity_s = 0.25;
                p.gain = 1.0;
                spec.muscles[0].reflexes.push_back(
                    {"tsrt", std::make_shared<StretchThresholdLaw>(p), delay_s});
            }
        }
    }
    return spec;
}

void BM_StretchRun(benchmark::State& state) {
    const double delay_s = static_cast<double>(state.range(0)) / 1000.0; // -1: no reflex
    const BuiltModel model(stretchedArm(delay_s));
    SimulationOptions options;
    options.t_end_s = 0.5 + 100.0 / 90.0 + 0.05 + 1.0;
    options.output_interval_s = 0.005;
    options.accuracy = 1e-7;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    SimulationResult result;
    for (auto _ : state) {
        result = simulate(model, options);
    }
    state.counters["steps"] = result.statistics.steps_taken;
    state.counters["evaluations"] = result.statistics.derivative_evaluations;
}

// Argument: the reflex delay in ms (-1: no reflex, 0: undelayed).
BENCHMARK(BM_StretchRun)->Arg(-1)->Arg(0)->Arg(30)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
