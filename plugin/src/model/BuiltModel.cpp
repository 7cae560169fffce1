#include "musclesim/model/BuiltModel.h"

#include "musclesim/simbody/JointFunction.h"

#include "musclesim/simbody/PrescribedAngleMotion.h"
#include "musclesim/simbody/ReflexSensor.h"

#include <algorithm>
#include <limits>

#include <stdexcept>

namespace musclesim {

using namespace SimTK;

namespace {

Vec3 toVec3(const Vec3d& v) {
    return Vec3(v[0], v[1], v[2]);
}

Transform toTransform(const OffsetFrameSpec& frame) {
    const Vec3d& o = frame.orientation_rad;
    const Rotation R(BodyRotationSequence, o[0], XAxis, o[1], YAxis, o[2], ZAxis);
    return Transform(R, toVec3(frame.translation_m));
}

/// A rotation taking z to the joint's axis: appended to both joint frames, it makes Simbody's
/// pin (about z) turn about the axis, R_FM = R(q, axis) as OpenSim's function-based mobilizer
/// of one rotation computes it (to rounding). The identity for OpenSim's PinJoint.
Rotation axisFrame(const Vec3d& axis) {
    if (axis[0] == 0.0 && axis[1] == 0.0 && axis[2] > 0.0) {
        return Rotation();
    }
    return Rotation(UnitVec3(toVec3(axis)), ZAxis);
}

/// Simbody wants the inertia about the body origin; OpenSim gives it about the mass center.
MassProperties toMassProperties(const BodySpec& body) {
    const auto& I = body.inertia_kgm2;
    const Vec3 com = toVec3(body.mass_center_m);
    const Inertia about_com(Vec3(I[0], I[1], I[2]), Vec3(I[3], I[4], I[5]));
    return MassProperties(body.mass_kg, com, about_com.shiftFromMassCenter(com, body.mass_kg));
}

/// Whether a reflex, a conditional path point or a coordinate limit reads `coordinate` (it then
/// needs the pin's q and u).
bool isReadByAForce(const ModelSpec& spec, const std::string& coordinate) {
    for (const MuscleSpec& muscle : spec.muscles) {
        for (const ReflexSpec& reflex : muscle.reflexes) {
            if (reflex.law->getCoordinate() == coordinate) {
                return true;
            }
        }
        for (const PathPointSpec& point : muscle.path) {
            if (point.condition_coordinate == coordinate || point.moving_coordinate == coordinate) {
                return true;
            }
        }
    }
    for (const CoordinateLimitSpec& limit : spec.coordinate_limits) {
        if (limit.coordinate == coordinate) {
            return true;
        }
    }
    return false;
}

} // namespace

BuiltModel::BuiltModel(const ModelSpec& spec)
    : m_spec(spec), m_matter(m_system), m_forces(m_system) {
    m_spec.validate();
    addJoints();
    Force::Gravity(m_forces, m_matter, toVec3(m_spec.gravity_mps2));
    for (const MuscleSpec& muscle : m_spec.muscles) {
        addMuscle(muscle);
    }
    addCoordinateLimits();
    m_system.realizeTopology();
}

void BuiltModel::addJoints() {
    m_bodies.emplace("ground", m_matter.updGround());
    std::vector<bool> added(m_spec.joints.size(), false);
    for (std::size_t remaining = m_spec.joints.size(); remaining > 0;) {
        const std::size_t before = remaining;
        for (std::size_t k = 0; k < m_spec.joints.size(); ++k) {
            if (added[k] || !m_bodies.count(m_spec.joints[k].parent_body)) {
                continue;
            }
            addJoint(m_spec.joints[k]);
            added[k] = true;
            --remaining;
        }
        if (remaining == before) {
            throw InvalidModelError("model '" + m_spec.name +
                                    "': joints do not form a tree rooted at ground");
        }
    }
}

void BuiltModel::addJoint(const PinJointSpec& joint) {
    const BodySpec* body = nullptr;
    for (const BodySpec& b : m_spec.bodies) {
        body = b.name == joint.child_body ? &b : body;
    }
    const Body::Rigid rigid(toMassProperties(*body));
    // A function-based joint's locked pose would need its transform computed here: it stays a
    // mobilizer held by a prescribed zero speed instead.
    const bool welded =
        joint.locked && !joint.isFunctionBased() && !isReadByAForce(m_spec, joint.coordinate_name);
    const bool prescribed = joint.prescribed_angle != nullptr;
    const Transform to_axis(axisFrame(joint.axis));
    const Transform parent_frame = toTransform(joint.parent_frame) * to_axis;
    const Transform child_frame = toTransform(joint.child_frame) * to_axis;
    MobilizedBody mobilized;
    if (joint.isFunctionBased()) {
        mobilized = addFunctionBasedJoint(joint, rigid);
    } else if (welded) {
        // The pin's X_FM at the locked angle, folded into the weld's parent frame.
        mobilized = MobilizedBody::Weld(
            m_bodies.at(joint.parent_body),
            parent_frame * Transform(Rotation(joint.default_value_rad, ZAxis)), rigid, child_frame);
    } else {
        MobilizedBody::Pin pin(m_bodies.at(joint.parent_body), parent_frame, rigid, child_frame);
        pin.setDefaultAngle(joint.default_value_rad);
        if (joint.locked) {
            Motion::Steady(pin, 0.0);
        }
        if (prescribed) {
            addPrescribedAngleMotion(pin, joint.prescribed_angle);
        }
        mobilized = pin;
    }
    m_bodies.emplace(joint.child_body, mobilized);
    m_coordinates.push_back({joint.name, joint.coordinate_name, mobilized, joint.locked, prescribed,
                             joint.default_value_rad, welded ? 0.0 : joint.default_speed_radps,
                             welded});
}

MobilizedBody BuiltModel::addFunctionBasedJoint(const PinJointSpec& joint,
                                                const Body::Rigid& body) {
    // As OpenSim builds a CustomJoint: its six axes' functions of the one coordinate (Simbody
    // owns and deletes them), rotations about body-fixed axes then translations along the
    // parent frame's.
    SimTK::Array_<const SimTK::Function*> functions;
    SimTK::Array_<SimTK::Array_<int>> coordinates;
    SimTK::Array_<Vec3> axes;
    for (const TransformAxisSpec& axis : joint.spatial_transform) {
        functions.push_back(new JointFunction(axis.function, axis.of_coordinate));
        coordinates.push_back(axis.of_coordinate ? SimTK::Array_<int>(1, 0) : SimTK::Array_<int>());
        axes.push_back(toVec3(axis.axis));
    }
    MobilizedBody::FunctionBased mobilized(
        m_bodies.at(joint.parent_body), toTransform(joint.parent_frame), body,
        toTransform(joint.child_frame), 1, functions, coordinates, axes);
    if (joint.locked) {
        Motion::Steady(mobilized, 0.0);
    }
    if (joint.prescribed_angle) {
        addPrescribedAngleMotion(mobilized, joint.prescribed_angle);
    }
    return mobilized;
}

void BuiltModel::addMuscle(const MuscleSpec& spec) {
    std::vector<PathPoint> points;
    for (const PathPointSpec& point : spec.path) {
        PathPoint built{point.name, m_bodies.at(point.body), toVec3(point.location_m)};
        if (!point.condition_coordinate.empty()) {
            for (const BuiltCoordinate& c : m_coordinates) {
                if (c.coordinate_name == point.condition_coordinate) {
                    built.condition_pin = c.body;
                }
            }
            built.range_min_rad = point.range_min_rad;
            built.range_max_rad = point.range_max_rad;
        }
        if (point.isMoving()) {
            for (const BuiltCoordinate& c : m_coordinates) {
                if (c.coordinate_name == point.moving_coordinate) {
                    built.moving_pin = c.body;
                }
            }
            for (const PinJointSpec& joint : m_spec.joints) {
                if (joint.coordinate_name == point.moving_coordinate) {
                    built.moving_min_rad = joint.range_min_rad;
                    built.moving_max_rad = joint.range_max_rad;
                }
            }
            built.location_functions = point.moving_location;
        }
        points.push_back(built);
    }
    const ConstantExcitation zero(0.0);
    const ExcitationSource& excitation =
        spec.excitation ? *spec.excitation : static_cast<const ExcitationSource&>(zero);
    MuscleForce& muscle = m_muscles.emplace_back(
        m_forces, *spec.makeModel(), MusclePath(spec.name + "/path", points), excitation);
    addReflexes(muscle, spec);
    if (spec.excitation_clamp == ExcitationClamp::ZeroToOne) {
        muscle.setExcitationBounds(0.0, 1.0);
    } else if (spec.excitation_clamp == ExcitationClamp::ControlRange) {
        muscle.setExcitationBounds(spec.minControl(), spec.maxControl());
    }
}

void BuiltModel::addReflexes(MuscleForce& muscle, const MuscleSpec& spec) {
    for (const ReflexSpec& reflex : spec.reflexes) {
        MuscleReflex built{reflex.name, reflex.law, {}, {}, reflex.lag_s};
        for (const BuiltCoordinate& coordinate : m_coordinates) {
            if (coordinate.coordinate_name == reflex.law->getCoordinate()) {
                built.joint = coordinate.body;
            }
        }
        if (reflex.delay_s > 0.0) {
            for (int k = 0; k < kNumReflexInputs; ++k) {
                const auto input = static_cast<ReflexInput>(k);
                if (reflex.law->readsInput(input)) {
                    const Measure_<double> sensor =
                        makeReflexSensor(m_forces, muscle, input, built.joint);
                    m_delays.emplace_back(m_forces, sensor, reflex.delay_s);
                    built.delayed_inputs.push_back({input, m_delays.back()});
                }
            }
        }
        muscle.addReflex(built);
    }
}

void BuiltModel::addCoordinateLimits() {
    for (const CoordinateLimitSpec& limit : m_spec.coordinate_limits) {
        for (const BuiltCoordinate& coordinate : m_coordinates) {
            if (coordinate.coordinate_name == limit.coordinate) {
                m_coordinate_limits.emplace_back(m_forces, coordinate.body,
                                                 CoordinateLimit(limit.name, limit.parameters));
            }
        }
    }
}

const MobilizedBody& BuiltModel::getBody(const std::string& name) const {
    const auto it = m_bodies.find(name);
    if (it == m_bodies.end()) {
        throw std::out_of_range("model '" + m_spec.name + "' has no body '" + name + "'");
    }
    return it->second;
}

State BuiltModel::makeInitialState(bool equilibrate,
                                   std::vector<EquilibriumResult>* equilibria) const {
    return makeInitialState({}, equilibrate, equilibria);
}

State BuiltModel::makeInitialState(const std::function<void(State&)>& set_states, bool equilibrate,
                                   std::vector<EquilibriumResult>* equilibria) const {
    State state = m_system.getDefaultState();
    for (const BuiltCoordinate& coordinate : m_coordinates) {
        if (!coordinate.welded) {
            // (A pin's default angle is this already; a function-based mobilizer's is 0.)
            coordinate.body.setOneQ(state, 0, coordinate.default_value_rad);
            coordinate.body.setOneU(state, 0,
                                    coordinate.locked ? 0.0 : coordinate.default_speed_radps);
        }
    }
    if (set_states) {
        set_states(state);
    }
    m_system.prescribe(state); // prescribed angles at their initial value and speed
    m_system.realize(state, Stage::Velocity);
    if (equilibrate) {
        for (const MuscleForce& muscle : m_muscles) {
            const EquilibriumResult result = muscle.equilibrate(state);
            if (equilibria) {
                equilibria->push_back(result);
            }
        }
        m_system.realize(state, Stage::Velocity);
    }
    if (!m_delays.empty()) {
        // Each delay line starts with one entry, the present value (read before t0: as if it
        // had held forever): what an Acceleration realization prepares, committed as an
        // integrator commits an accepted step.
        m_system.realize(state, Stage::Acceleration);
        state.autoUpdateDiscreteVariables();
        // That realization solved the muscles while the histories were empty: solve again.
        state.updTime() = state.getTime();
        m_system.realize(state, Stage::Velocity);
    }
    for (const MuscleForce& muscle : m_muscles) { // lagged reflexes start where they tend to
        muscle.setReflexLagsToSteadyState(state);
    }
    m_system.realize(state, Stage::Velocity);
    return state;
}

bool BuiltModel::hasTimeVaryingMotion() const {
    for (const BuiltCoordinate& coordinate : m_coordinates) {
        if (coordinate.prescribed) {
            return true;
        }
    }
    return false;
}

double BuiltModel::getShortestReflexDelay() const {
    double shortest = std::numeric_limits<double>::infinity();
    for (const MuscleSpec& muscle : m_spec.muscles) {
        for (const ReflexSpec& reflex : muscle.reflexes) {
            if (reflex.delay_s > 0.0) {
                shortest = std::min(shortest, reflex.delay_s);
            }
        }
    }
    return shortest;
}

} // namespace musclesim
