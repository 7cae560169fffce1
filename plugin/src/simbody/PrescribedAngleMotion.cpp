#include "musclesim/simbody/PrescribedAngleMotion.h"

#include <cassert>
#include <utility>

namespace musclesim {

using namespace SimTK;

namespace {

/// Position-level prescription: Simbody asks for q(t) at Stage::Time, qdot at Position and
/// qdotdot at Dynamics; each is the function's exact derivative, evaluated at the state's time.
class PrescribedAngleImplementation final : public Motion::Custom::Implementation {
public:
    explicit PrescribedAngleImplementation(std::shared_ptr<const PrescribedAngle> angle)
        : m_angle(std::move(angle)) {}
    Implementation* clone() const override { return new PrescribedAngleImplementation(m_angle); }
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
        assert(nq == 1);
        (void)nq;
        q[0] = m_angle->calcAngle(s.getTime());
    }
    void calcPrescribedPositionDot(const State& s, int, Real* qdot) const override {
        qdot[0] = m_angle->calcSpeed(s.getTime());
    }
    void calcPrescribedPositionDotDot(const State& s, int, Real* qdotdot) const override {
        qdotdot[0] = m_angle->calcAcceleration(s.getTime());
    }

private:
    std::shared_ptr<const PrescribedAngle> m_angle;
};

} // namespace

void addPrescribedAngleMotion(MobilizedBody& pin, std::shared_ptr<const PrescribedAngle> angle) {
    Motion::Custom(pin, new PrescribedAngleImplementation(std::move(angle)));
}

double calcPrescribedMotionTorque(const MobilizedBody& pin, const State& state) {
    // Simbody's prescribed-motion multiplier is the generalized force the motion takes out of the
    // system (its constraint-force convention, f = −τ): the motor applies its negative.
    return -pin.getOneTau(state, MobilizerUIndex(0));
}

} // namespace musclesim
