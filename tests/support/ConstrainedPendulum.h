#pragma once
// A one-body Simbody system with a constraint (a Pin held at zero speed by
// Constraint::ConstantSpeed): what musclesim's own integrators must refuse.

#include <Simbody.h>

namespace musclesim::test {

struct ConstrainedPendulum {
    ConstrainedPendulum() { system.realizeTopology(); }
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::MobilizedBody::Pin body{
        matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
        SimTK::Transform()};
    SimTK::Constraint::ConstantSpeed lock{body, 0.0};
};

} // namespace musclesim::test
