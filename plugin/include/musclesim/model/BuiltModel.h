#pragma once
/** @file
Builds a Simbody system from a ModelSpec: one MobilizedBody::Pin per joint (X_PF and X_BM from the
offset frames), or for a CustomJoint that is not a pin a MobilizedBody::FunctionBased of its
spatial transform (simbody/JointFunction.h), a prescribed angle by a position-level Motion
(simbody/PrescribedAngleMotion.h), gravity, and one MuscleForce per muscle.

A locked coordinate is a MobilizedBody::Weld at its locked angle (the pin's frames composed with
that rotation): the same kinematics with no q or u to integrate, which makes every evaluation
cheaper (no joint to realize, one mobility fewer in the forward dynamics) and the W-method's
Jacobian smaller (two columns fewer per locked coordinate). A locked coordinate that a reflex or a
coordinate limit reads keeps its pin, held by a prescribed zero speed (Motion::Steady: exact and
cheaper than a constraint), so they read its q and u as before; so does a locked function-based
joint, always.
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/simbody/CoordinateLimitForce.h"
#include "musclesim/simbody/MuscleForce.h"

#include <Simbody.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace musclesim {

/// A joint coordinate of a built model.
struct BuiltCoordinate {
    std::string joint_name;      ///< e.g. "elbow"
    std::string coordinate_name; ///< e.g. "elbow_coord_0"
    /// The joint's mobilized body: a pin (its single q and u), or for a welded locked
    /// coordinate a weld (neither; read the coordinate through getAngle and getSpeed).
    SimTK::MobilizedBody body;
    bool locked;
    bool prescribed; ///< its angle follows PinJointSpec::prescribed_angle
    double default_value_rad;
    double default_speed_radps;
    bool welded = false; ///< locked and built as a weld (the file's comment says when)

    /// The coordinate's angle [rad] and speed [rad/s] in `state`: a welded one's locked angle
    /// and zero.
    double getAngle(const SimTK::State& state) const {
        return welded ? default_value_rad : body.getOneQ(state, 0);
    }
    double getSpeed(const SimTK::State& state) const {
        return welded ? 0.0 : body.getOneU(state, 0);
    }
};

/// A model built into its own Simbody system. Not copyable or movable (the subsystems refer to the
/// system); held by unique_ptr.
class BuiltModel {
public:
    explicit BuiltModel(const ModelSpec& spec);
    BuiltModel(const BuiltModel&) = delete;
    BuiltModel& operator=(const BuiltModel&) = delete;

    const ModelSpec& getSpec() const { return m_spec; }
    SimTK::MultibodySystem& updSystem() { return m_system; }
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return m_matter; }
    const std::vector<BuiltCoordinate>& getCoordinates() const { return m_coordinates; }
    const std::vector<MuscleForce>& getMuscles() const { return m_muscles; }
    const std::vector<CoordinateLimitForce>& getCoordinateLimits() const {
        return m_coordinate_limits;
    }
    /// Whether a coordinate's angle is prescribed as a function of time (locked ones are not:
    /// their Motion::Steady never changes).
    bool hasTimeVaryingMotion() const;
    /// The shortest reflex delay [s] of any muscle, +inf if no reflex is delayed.
    double getShortestReflexDelay() const;

    /// The mobilized body of `name` ("ground" included); throws std::out_of_range if absent.
    const SimTK::MobilizedBody& getBody(const std::string& name) const;

    /// The default state with coordinates at their default values and speeds, activations at
    /// default_activation and fiber lengths at default_fiber_length, realized to Velocity. With
    /// `equilibrate`, each muscle's fiber length is then solved for static equilibrium (OpenSim's
    /// equilibrateMuscles); the results are returned through `equilibria` if given. Delayed
    /// reflex sensors start their histories from this state (as if it had held forever).
    SimTK::State makeInitialState(bool equilibrate,
                                  std::vector<EquilibriumResult>* equilibria = nullptr) const;
    /// The same with `set_states` applied to the default state first (its time, coordinates
    /// and muscle states, e.g. from a states file), before the prescribed motion, the
    /// equilibrium and the reflexes' histories are made from it.
    SimTK::State makeInitialState(const std::function<void(SimTK::State&)>& set_states,
                                  bool equilibrate,
                                  std::vector<EquilibriumResult>* equilibria = nullptr) const;

private:
    /// The joints in tree order (each once its parent body exists), each with its child body.
    void addJoints();
    void addJoint(const PinJointSpec& joint);
    /// A CustomJoint that is not a pin: Simbody's function-based mobilizer.
    SimTK::MobilizedBody addFunctionBasedJoint(const PinJointSpec& joint,
                                               const SimTK::Body::Rigid& body);
    void addMuscle(const MuscleSpec& muscle);
    /// The muscle's reflexes, each delayed input through its own delay line in the State.
    void addReflexes(MuscleForce& muscle, const MuscleSpec& spec);
    void addCoordinateLimits();

    ModelSpec m_spec;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    std::map<std::string, SimTK::MobilizedBody> m_bodies;
    std::vector<BuiltCoordinate> m_coordinates;
    std::vector<MuscleForce> m_muscles;
    std::vector<CoordinateLimitForce> m_coordinate_limits;
    std::vector<SimTK::Measure_<double>::Delay> m_delays; ///< every delayed reflex signal
};

} // namespace musclesim
