#include "DemoCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "musclesim/io/AtomicFile.h"
#include "musclesim/physics/ActivationDynamics.h"
#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"
#include "musclesim/physics/thelen/ThelenMuscle.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace musclesim::app {

namespace {

constexpr double kStep_s = 1e-5;    // RK4 step: the fastest time constant is 5 ms
constexpr double kStepOn_s = 0.05;  // excitation rises to 1 here
constexpr double kStepOff_s = 0.55; // and falls back to 0 here
constexpr double kDuration_s = 1.0;

double excitationAt(double t_s) {
    return t_s >= kStepOn_s && t_s < kStepOff_s ? 1.0 : 0.0;
}

/// Activation over time for one formulation, by classical RK4 at kStep_s.
std::vector<double> stepResponse(const ActivationDynamics& model) {
    const int steps = static_cast<int>(std::lround(kDuration_s / kStep_s));
    std::vector<double> a(steps + 1);
    a[0] = model.getParameters().minimum_activation;
    for (int i = 0; i < steps; ++i) {
        const double t = i * kStep_s, h = kStep_s;
        // The excitation is a step: hold the value at the start of each step (no straddling).
        const double u = excitationAt(t);
        const double k1 = model.calcDerivative(a[i], u);
        const double k2 = model.calcDerivative(a[i] + 0.5 * h * k1, u);
        const double k3 = model.calcDerivative(a[i] + 0.5 * h * k2, u);
        const double k4 = model.calcDerivative(a[i] + h * k3, u);
        a[i + 1] = a[i] + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return a;
}

/// First time [s] after `after_s` at which the response crosses `level`.
double crossing(const std::vector<double>& a, double after_s, double level) {
    for (std::size_t i = static_cast<std::size_t>(after_s / kStep_s) + 1; i < a.size(); ++i) {
        if ((a[i] - level) * (a[i - 1] - level) <= 0.0) {
            return (static_cast<double>(i - 1) + (level - a[i - 1]) / (a[i] - a[i - 1])) * kStep_s;
        }
    }
    return NAN;
}

void activationDemo(const std::filesystem::path& directory) {
    const ActivationFormulation formulations[] = {ActivationFormulation::OpenSim45,
                                                  ActivationFormulation::ClampedExcitation,
                                                  ActivationFormulation::NormalizedActivation};
    std::vector<std::vector<double>> responses;
    std::printf("Activation dynamics (tau_a 10 ms, tau_d 40 ms, a_min 0.01): excitation 0 -> 1 at "
                "%.2f s, 1 -> 0 at %.2f s\n",
                kStepOn_s, kStepOff_s);
    std::printf("  %-22s %14s %14s %16s\n", "formulation", "rise 10-90 ms", "fall 90-10 ms",
                "a at 1 s");
    for (ActivationFormulation formulation : formulations) {
        ActivationParameters p;
        p.formulation = formulation;
        const ActivationDynamics model(p);
        responses.push_back(stepResponse(model));
        const auto& a = responses.back();
        const double low = 0.01 + 0.1 * 0.99, high = 0.01 + 0.9 * 0.99;
        std::printf("  %-22s %14.3f %14.3f %16.6f\n", toString(formulation),
                    1e3 * (crossing(a, kStepOn_s, high) - crossing(a, kStepOn_s, low)),
                    1e3 * (crossing(a, kStepOff_s, low) - crossing(a, kStepOff_s, high)), a.back());
    }
    std::printf("  (opensim45 keeps excitation raw: at zero excitation the state drifts below "
                "a_min while the muscle uses a_min)\n\n");

    std::ostringstream out;
    out << "time,excitation";
    for (ActivationFormulation formulation : formulations) {
        out << ",activation_" << toString(formulation);
    }
    out << "\n";
    char line[256];
    for (std::size_t i = 0; i < responses[0].size(); i += 100) { // every millisecond
        const double t_s = static_cast<double>(i) * kStep_s;
        std::snprintf(line, sizeof line, "%.3f,%g,%.12g,%.12g,%.12g\n", t_s, excitationAt(t_s),
                      responses[0][i], responses[1][i], responses[2][i]);
        out << line;
    }
    io::writeTextFileAtomically((directory / "demo_activation.csv").string(), out.str());
}

void curveDemo(const std::filesystem::path& directory) {
    // As the default (damped) muscle resolves them: active force-length floor 0, force-velocity
    // end slopes 0, the inverse with end slopes half the near-vmax slopes (docs/PHYSICS.md §1.2).
    ActiveForceLengthParameters active_parameters;
    active_parameters.minimum_value = 0.0;
    const ActiveForceLengthCurve active(active_parameters);
    const ForceVelocityCurve velocity;
    const ForceVelocityInverseCurve inverse(ForceVelocityInverseCurve::forMuscle({}));
    const FiberForceLengthCurve passive;
    const TendonForceLengthCurve tendon;

    std::printf("Millard 2012 curves (OpenSim 4.5.2 defaults, as the damped muscle uses them)\n");
    std::printf("  %-46s %10s %12s\n", "curve at x", "value", "slope");
    auto row = [](const char* label, const SegmentedQuinticBezierCurve& curve, double x) {
        const CurveValue v = curve.calcValueAndDerivatives(x);
        std::printf("  %-46s %10.6f %12.6f\n", label, v.value, v.first_derivative);
    };
    row("active force-length at l/l_o = 0.8", active, 0.8);
    row("active force-length at l/l_o = 1 (optimal)", active, 1.0);
    row("active force-length at l/l_o = 1.2", active, 1.2);
    row("force-velocity at v/v_max = -0.5 (shortening)", velocity, -0.5);
    row("force-velocity at v/v_max = 0 (isometric)", velocity, 0.0);
    row("force-velocity at v/v_max = 0.5 (lengthening)", velocity, 0.5);
    row("force-velocity inverse at f_V = 0.5", inverse, 0.5);
    row("passive fiber force-length at l/l_o = 1.3", passive, 1.3);
    row("passive fiber force-length at l/l_o = 1.7", passive, 1.7);
    row("tendon force-length at l_T/l_s = 1.02", tendon, 1.02);
    row("tendon force-length at l_T/l_s = 1.049", tendon, 1.049);
    std::printf("  tendon strain energy to 4.9%% strain: %.6e (normalized force x normalized "
                "length)\n\n",
                tendon.calcIntegral(1.049));

    std::ostringstream out;
    out << "x,active_force_length,force_velocity,force_velocity_inverse,fiber_force_length,"
           "tendon_force_length\n";
    char line[256];
    for (int i = 0; i <= 2000; ++i) {
        const double x = -1.0 + 3.0 * i / 2000.0; // -1 .. 2 covers every curve's domain
        std::snprintf(line, sizeof line, "%.4f,%.12g,%.12g,%.12g,%.12g,%.12g\n", x,
                      active.calcValue(x), velocity.calcValue(x), inverse.calcValue(x),
                      passive.calcValue(x), tendon.calcValue(x));
        out << line;
    }
    io::writeTextFileAtomically((directory / "demo_curves.csv").string(), out.str());
}

void thelenDemo(const std::filesystem::path& directory) {
    // OpenSim 4.5.2's Thelen2003Muscle defaults (docs/PHYSICS.md §12-14).
    const ThelenMuscleParameters p;
    const ThelenActiveForceLengthCurve active(p.KshapeActive);
    const ThelenFiberForceLengthCurve passive(p.FmaxMuscleStrain, p.KshapePassive);
    const ThelenTendonForceLengthCurve tendon(p.FmaxTendonStrain);
    const ThelenForceVelocity velocity(p.force_velocity);

    std::printf("Thelen 2003 curves (OpenSim 4.5.2's Thelen2003Muscle defaults)\n");
    std::printf("  %-46s %10s %12s\n", "curve at x", "value", "slope");
    const auto row = [](const char* label, const auto& curve, double x) {
        std::printf("  %-46s %10.6f %12.6f\n", label, curve.calcValue(x), curve.calcDerivative(x));
    };
    row("active force-length at l/l_o = 0.8", active, 0.8);
    row("active force-length at l/l_o = 1.2", active, 1.2);
    row("passive fiber force-length at l/l_o = 1.3", passive, 1.3);
    row("tendon force-length at l_T/l_s = 1.02", tendon, 1.02);
    row("tendon force-length at l_T/l_s = 1.04", tendon, 1.04);
    std::printf("  %-46s %10.6f\n", "fiber velocity / v_max at a = 1, f_V = 0.5",
                velocity.calcNormalizedFiberVelocity(1.0, 1.0, 0.5));
    std::printf("  %-46s %10.6f\n\n", "fiber velocity / v_max at a = 1, f_V = 1.2",
                velocity.calcNormalizedFiberVelocity(1.0, 1.0, 1.2));

    std::ostringstream out;
    out << "x,active_force_length,fiber_force_length,tendon_force_length,"
           "normalized_fiber_velocity_at_full_activation\n";
    char line[256];
    for (int i = 0; i <= 2000; ++i) {
        const double x = -1.0 + 3.0 * i / 2000.0; // lengths, and the active force a f_L f_V
        std::snprintf(line, sizeof line, "%.4f,%.12g,%.12g,%.12g,%.12g\n", x, active.calcValue(x),
                      passive.calcValue(x), tendon.calcValue(x),
                      velocity.calcNormalizedFiberVelocity(1.0, 1.0, x));
        out << line;
    }
    io::writeTextFileAtomically((directory / "demo_thelen_curves.csv").string(), out.str());
}

} // namespace

int runDemo(const DemoOptions& options) {
    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);
    std::printf("musclesim demo: OpenSim 4.5.2's first-order activation dynamics, the Millard "
                "2012 curves and Thelen 2003's\n\n");
    activationDemo(directory);
    curveDemo(directory);
    thelenDemo(directory);
    std::printf("Wrote %s, %s and %s\n", (directory / "demo_activation.csv").c_str(),
                (directory / "demo_curves.csv").c_str(),
                (directory / "demo_thelen_curves.csv").c_str());
    return 0;
}

namespace {

CommandAction addDemoOptions(CLI::App& command) {
    auto options = std::make_shared<DemoOptions>();
    command
        .add_option("--out-dir", options->output_directory,
                    "Folder for demo_activation.csv, demo_curves.csv and demo_thelen_curves.csv")
        ->capture_default_str();
    return [options] { return runDemo(*options); };
}

} // namespace

const Command kDemoCommand{
    "demo", "Print and tabulate activation step responses, the Millard curves and Thelen 2003's",
    addDemoOptions};

} // namespace musclesim::app
