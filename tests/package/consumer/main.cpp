// Uses the public headers the way an embedder would and checks two known values.
#include <musclesim/physics/ActivationDynamics.h>
#include <musclesim/physics/curves/ActiveForceLengthCurve.h>
#include <musclesim/physics/curves/TendonForceLengthCurve.h>

#include <cmath>
#include <cstdio>

int main() {
    const musclesim::ActivationDynamics activation;
    const musclesim::ActiveForceLengthCurve active_force_length;
    const musclesim::TendonForceLengthCurve tendon_force_length;
    const double dadt = activation.calcDerivative(0.5, 1.0); // (1 - 0.5) / (0.010 * 1.25)
    const double f_l = active_force_length.calcValue(1.0);
    const double f_t = tendon_force_length.calcValue(1.049);
    std::printf("da/dt %.6f 1/s, f_L(1) %.15f, f_T(1.049) %.12f\n", dadt, f_l, f_t);
    const bool ok =
        std::abs(dadt - 40.0) < 1e-12 && std::abs(f_l - 1.0) < 1e-14 && std::abs(f_t - 1.0) < 1e-12;
    std::printf(ok ? "consumer ok\n" : "consumer FAILED\n");
    return ok ? 0 : 1;
}
