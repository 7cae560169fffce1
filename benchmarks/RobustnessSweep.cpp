// Random robustness sweep: N random arms (seeded) across physiological ranges, each a short
// simulation. Every case must run to the end with finite outputs or stop with a reported error
// that gives the time and state; nothing may crash or produce NaN. Prints a summary; exit code 1
// if any case broke that rule.
//
//   build/bin/musclesim_robustness_sweep [CASES=10000] [SEED=1] [T_END_S=0.5]
//       [INTEGRATOR=rk-merson] [ACCURACY=1e-5]

#include "support/RandomArms.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

int main(int argc, char** argv) {
    const unsigned cases = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 10000u;
    const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
    const double t_end = argc > 3 ? std::atof(argv[3]) : 0.5;
    // Optional: an integrator by its app name and an accuracy (default OpenSim's settings).
    musclesim::IntegratorKind integrator = musclesim::IntegratorKind::RungeKuttaMerson;
    if (argc > 4) {
        try {
            integrator = musclesim::parseIntegratorKind(argv[4]);
        } catch (const std::invalid_argument& error) {
            std::fprintf(stderr, "%s\n", error.what());
            return 2;
        }
    }
    const double accuracy = argc > 5 ? std::atof(argv[5]) : 1e-5;
    musclesim::setLogSink([](musclesim::LogLevel, const std::string&) {}); // counted, not printed
    unsigned completed = 0, reported = 0, broken = 0;
    const auto start = std::chrono::steady_clock::now();
    for (unsigned k = 0; k < cases; ++k) {
        const auto c = musclesim::bench::randomCase(seed, k);
        std::string problem;
        try {
            const auto outcome = musclesim::bench::runCase(c, t_end, integrator, accuracy);
            if (!outcome.finite) {
                problem = "non-finite output";
            } else if (outcome.completed) {
                ++completed;
            } else if (outcome.failure.find("t = ") != std::string::npos) {
                ++reported;
                std::fprintf(stderr, "case %u (seed %u) stopped: %s\n", k, seed,
                             outcome.failure.c_str());
            } else {
                problem = "failure without time and state: " + outcome.failure;
            }
        } catch (const std::exception& e) {
            problem = std::string("exception: ") + e.what();
        }
        if (!problem.empty()) {
            ++broken;
            std::fprintf(stderr, "case %u (seed %u): %s\n", k, seed, problem.c_str());
        }
        if ((k + 1) % 500 == 0) {
            std::fprintf(stderr, "[%u/%u]\n", k + 1, cases);
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%u cases (seed %u, %.2f s each, %s at %g): %u completed, %u stopped with a "
                "reported error, %u broke the rules; %.1f s\n",
                cases, seed, t_end, musclesim::toString(integrator), accuracy, completed, reported,
                broken, seconds);
    return broken == 0 ? 0 : 1;
}
