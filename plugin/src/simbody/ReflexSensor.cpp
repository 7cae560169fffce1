#include "musclesim/simbody/ReflexSensor.h"

#include <cmath>

namespace musclesim {

using SimTK::Stage;
using SimTK::State;

namespace {

/// The muscle is found by its force index in the measure's own GeneralForceSubsystem at each
/// evaluation, not held as a handle: Simbody's handles count references, and the muscle holds
/// this sensor's delay line, so a handle here would make a cycle that is never freed.
class SensorImplementation : public SimTK::Measure_<double>::Implementation {
public:
    SensorImplementation(const MuscleForce& muscle, ReflexInput signal,
                         const SimTK::MobilizedBody& joint)
        : SimTK::Measure_<double>::Implementation(0.0, 1),
          m_muscle_index(muscle.isEmptyHandle() ? SimTK::ForceIndex() : muscle.getForceIndex()),
          m_signal(signal), m_joint(joint) {}

    SensorImplementation* cloneVirtual() const override { return new SensorImplementation(*this); }
    int getNumTimeDerivativesVirtual() const override { return 0; }
    Stage getDependsOnStageVirtual(int) const override { return Stage::Dynamics; }

    void calcCachedValueVirtual(const State& state, int, double& value) const override {
        switch (m_signal) {
        case ReflexInput::JointAngle:
            value = m_joint.isEmptyHandle() ? 0.0 : m_joint.getOneQ(state, 0); // 0: reads no joint
            return;
        case ReflexInput::JointSpeed:
            value = m_joint.isEmptyHandle() ? 0.0 : m_joint.getOneU(state, 0);
            return;
        default:
            break;
        }
        const auto& forces =
            SimTK::GeneralForceSubsystem::downcast(SimTK::ForceSubsystem::downcast(getSubsystem()));
        const auto& muscle = static_cast<const MuscleForce&>(forces.getForce(m_muscle_index));
        muscle.realizeOutputs(state);
        switch (m_signal) {
        case ReflexInput::MtuLength:
            value = muscle.getPathKinematics(state).length_m;
            return;
        case ReflexInput::MtuLengtheningSpeed:
            value = muscle.getPathKinematics(state).lengthening_speed_mps;
            return;
        case ReflexInput::FiberLength:
            value = muscle.getOutputs(state).fiber_length_m;
            return;
        case ReflexInput::FiberVelocity:
            value = muscle.getOutputs(state).fiber_velocity_mps;
            return;
        case ReflexInput::TendonForce:
            value = muscle.getOutputs(state).tendon_force_N;
            return;
        case ReflexInput::TendonForceRate:
            value = calcTendonForceRate(muscle.getOutputs(state));
            return;
        default:
            return;
        }
    }

private:
    SimTK::ForceIndex m_muscle_index;
    ReflexInput m_signal = ReflexInput::MtuLength;
    SimTK::MobilizedBody m_joint;
};

/// Simbody's way to give a Measure handle its implementation (a protected constructor).
class SensorHandle : public SimTK::Measure_<double> {
public:
    SensorHandle(SimTK::Subsystem& subsystem, SensorImplementation* implementation)
        : SimTK::Measure_<double>(subsystem, implementation, SetHandle()) {}
};

} // namespace

SimTK::Measure_<double> makeReflexSensor(SimTK::Subsystem& subsystem, const MuscleForce& muscle,
                                         ReflexInput signal, const SimTK::MobilizedBody& joint) {
    return SensorHandle(subsystem, new SensorImplementation(muscle, signal, joint));
}

double calcTendonForceRate(const MuscleOutputs& outputs) {
    // dT/dt = (∂T/∂l_T) dl_T/dt; a rigid tendon (infinite stiffness) senses none.
    return std::isfinite(outputs.tendon_stiffness_Npm)
               ? outputs.tendon_stiffness_Npm * outputs.tendon_velocity_mps
               : 0.0;
}

} // namespace musclesim
