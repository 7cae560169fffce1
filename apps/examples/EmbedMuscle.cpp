// Embedding musclesim in your own Simbody program: a forearm on a pin elbow, driven by a biceps.
// Build against the installed package with find_package(musclesim) and musclesim::plugin.
#include <musclesim/simbody/MuscleForce.h>

#include <Simbody.h>

#include <cstdio>

using namespace SimTK;

int main() {
    // Your own system: Ground holds the upper arm fixed; the forearm swings about the elbow (z).
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity gravity(forces, matter, Vec3(0, -9.80665, 0));
    const Vec3 com(0, -0.17, 0); // m, the forearm's mass center below the elbow
    const Body::Rigid forearm_body(
        MassProperties(1.32, com, Inertia(0.0187).shiftFromMassCenter(com, 1.32))); // kg, kg m^2
    MobilizedBody::Pin forearm(matter.updGround(), Transform(), forearm_body, Transform());

    // The biceps: OpenSim's Millard 2012 muscle with its defaults, from 0.32 m above the elbow to
    // 0.11 m down the forearm, excited by OpenSim's smooth step from 0.3 to 1 over 0.5-3 s.
    musclesim::MillardMuscleParameters parameters;
    parameters.max_isometric_force = 109.0; // N
    parameters.optimal_fiber_length = 0.34; // m
    parameters.tendon_slack_length = 0.125; // m
    const musclesim::MusclePath path("biceps/path", {{"origin", matter.Ground(), Vec3(0, 0.32, 0)},
                                                     {"insertion", forearm, Vec3(0, -0.11, 0)}});
    const musclesim::MuscleForce biceps(forces, musclesim::MillardMuscle("biceps", parameters),
                                        path, musclesim::StepExcitation({0.5, 3.0, 0.3, 1.0}));

    // Start flexed 90 degrees with the fiber in static equilibrium, then integrate 3 s.
    State state = system.realizeTopology();
    forearm.setAngle(state, Pi / 2);
    system.realize(state, Stage::Velocity);
    biceps.equilibrate(state);

    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-6);
    TimeStepper stepper(system, integrator);
    stepper.initialize(state);
    for (double t = 0.0; t <= 3.0 + 1e-9; t += 0.5) {
        stepper.stepTo(t);
        const State& s = integrator.getState();
        system.realize(s, Stage::Velocity);
        biceps.realizeOutputs(s); // the muscle solve; getOutputs() only reads it
        std::printf("t = %.1f s  elbow %.4f rad  activation %.4f  fiber force %.3f N\n", t,
                    forearm.getAngle(s), biceps.getActivation(s),
                    biceps.getOutputs(s).fiber_force_N);
    }
    return 0;
}
