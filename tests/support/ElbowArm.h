#pragma once
// A built arm posed by its elbow: the states at an elbow angle and speed, and the biceps' path
// length there (the path tests compare these with their own geometry).

#include "musclesim/model/BuiltModel.h"

namespace musclesim::test {

struct ElbowArm {
    explicit ElbowArm(const ModelSpec& spec) : model(spec) {}

    BuiltModel model;
    const MuscleForce& biceps = model.getMuscles().at(0);
    const BuiltCoordinate& elbow = model.getCoordinates().at(1);

    /// The default state with the elbow at q [rad] turning at u [rad/s], realized to Velocity.
    SimTK::State at(double q, double u = 0.0) const {
        SimTK::State s = model.getSystem().getDefaultState();
        elbow.body.setOneQ(s, 0, q);
        elbow.body.setOneU(s, 0, u);
        model.getSystem().realize(s, SimTK::Stage::Velocity);
        return s;
    }
    /// The biceps' path length [m] at elbow angle q [rad].
    double length(double q) const { return biceps.getPath().calcLength(at(q)); }
};

} // namespace musclesim::test
