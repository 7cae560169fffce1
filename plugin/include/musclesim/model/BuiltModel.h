#pragma once
/** @file
Builds a Simbody system from a ModelSpec: one MobilizedBody::Pin per joint (X_PF and X_BM from the
offset frames), a locked coordinate held by a prescribed zero speed (Motion::Steady — exact and
cheaper than a constraint), a prescribed angle by a position-level Motion
(simbody/PrescribedAngleMotion.h), gravity, and one MuscleForce per muscle.
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/simbody/CoordinateLimitForce.h"
#include "musclesim/simbody/MuscleForce.h"

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace musclesim {

/// A joint coordinate of a built model.
struct BuiltCoordinate {
    std::string joint_name;      ///< e.g. "elbow"
    std::string coordinate_name; ///< e.g. "elbow_coord_0"
    SimTK::MobilizedBody body;   ///< the pin's mobilized body (its single q and u)
    bool locked;
    bool prescribed; ///< its angle follows PinJointSpec::prescribed_angle
    double default_value_rad;
    double default_speed_radps;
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

private:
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
