#include "musclesim/simbody/CoordinateLimitForce.h"

namespace musclesim {

namespace {

class CoordinateLimitForceImpl : public SimTK::Force::Custom::Implementation {
public:
    CoordinateLimitForceImpl(const SimTK::MobilizedBody& body, const CoordinateLimit& limit)
        : m_body(body), m_limit(limit) {}

    double calcTorque(const SimTK::State& state) const {
        return m_limit.calcTorque(m_body.getOneQ(state, 0), m_body.getOneU(state, 0));
    }
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
        m_body.applyOneMobilityForce(state, 0, calcTorque(state), mobility_forces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
        return m_limit.calcPotentialEnergy(m_body.getOneQ(state, 0));
    }

private:
    SimTK::MobilizedBody m_body;
    CoordinateLimit m_limit;
};

} // namespace

CoordinateLimitForce::CoordinateLimitForce(SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::MobilizedBody& body,
                                           const CoordinateLimit& limit)
    : SimTK::Force::Custom(forces, new CoordinateLimitForceImpl(body, limit)) {}

double CoordinateLimitForce::calcTorque(const SimTK::State& state) const {
    return static_cast<const CoordinateLimitForceImpl&>(getImplementation()).calcTorque(state);
}

} // namespace musclesim
