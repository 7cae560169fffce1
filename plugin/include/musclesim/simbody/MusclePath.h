#pragma once
/** @file
A muscle's path: straight segments through points on bodies (origin, optional via points,
insertion), as OpenSim's GeometryPath with PathPoints, ConditionalPathPoints and
MovingPathPoints: a conditional point is on the path only while its coordinate is in its range, a
moving point's location in its body is a function of a coordinate, and the segments join the
points on the path at the state.

Frame notation: p_BP is point P's location in body B's frame [m]; quantities "in G" are expressed
in Ground. The path length L is the sum of segment lengths; its lengthening speed dL/dt the sum of
the segments' relative point velocities along their unit vectors. A tension T >= 0 pulls each
pair of consecutive points toward each other: point i receives T·e_i and point i+1 receives −T·e_i,
with e_i the unit vector from point i to point i+1 (docs/PHYSICS.md §6).
*/

#include "musclesim/physics/Excitation.h"

#include <Simbody.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace musclesim {

/// A point fixed on a body; optionally on the path only while a pin's angle is in a range
/// (OpenSim's ConditionalPathPoint).
struct PathPoint {
    std::string name;          ///< e.g. "origin", "insertion"
    SimTK::MobilizedBody body; ///< the body it moves with
    SimTK::Vec3 p_BP;          ///< its location in the body frame [m]
    /// Not empty: the pin whose angle q decides whether the point is on the path, which it is
    /// while range_min − 1e-5 <= q <= range_max + 1e-5 [rad] (OpenSim's isActive).
    SimTK::MobilizedBody condition_pin{};
    double range_min_rad = 0.0;
    double range_max_rad = 0.0;
    /// Not empty: the pin whose angle q moves the point (OpenSim's MovingPathPoint): its
    /// location in the body is (f_x, f_y, f_z) of q clamped to [moving_min_rad,
    /// moving_max_rad] (the coordinate's range), and p_BP is unused. Its velocity in the body,
    /// f'(q) q̇, and its derivative f'(q) are taken at the unclamped q, as OpenSim takes them.
    SimTK::MobilizedBody moving_pin{};
    std::array<std::shared_ptr<const ExcitationSource>, 3> location_functions;
    double moving_min_rad = 0.0;
    double moving_max_rad = 0.0;

    /// Whether the point is on the path at this state (Stage::Position).
    bool isActive(const SimTK::State& state) const;
    bool isMoving() const { return !moving_pin.isEmptyHandle(); }
    /// Its location in the body frame at this state [m] (Stage::Position): p_BP, or a moving
    /// point's.
    SimTK::Vec3 calcLocation(const SimTK::State& state) const;
    /// ∂(location in the body)/∂q [m/rad] at the unclamped q; zero unless moving.
    SimTK::Vec3 calcLocationDerivative(const SimTK::State& state) const;
};

/// Length [m] and lengthening speed [m/s] of a path at one state.
struct PathKinematics {
    double length_m;
    double lengthening_speed_mps;
};

class MusclePath {
public:
    /// At least two points, two of them always on the path; throws std::invalid_argument naming
    /// the path otherwise.
    MusclePath(std::string name, std::vector<PathPoint> points);

    const std::string& getName() const { return m_name; }
    const std::vector<PathPoint>& getPoints() const { return m_points; }

    /// L [m]; the state must be realized to Stage::Position.
    double calcLength(const SimTK::State& state) const;
    /// L and dL/dt; the state must be realized to Stage::Velocity.
    PathKinematics calcKinematics(const SimTK::State& state) const;
    /// Adds the forces of tension T [N] along the path to `body_forces_G`, and a moving point's
    /// generalized force on its pin to `mobility_forces` (Stage::Position). A path with a moving
    /// point needs `mobility_forces`: std::invalid_argument otherwise.
    void applyTension(const SimTK::State& state, double tension_N,
                      SimTK::Vector_<SimTK::SpatialVec>& body_forces_G,
                      SimTK::Vector* mobility_forces = nullptr) const;
    /// Whether some point moves with a coordinate.
    bool hasMovingPoints() const;
    /// The generalized force per unit tension, r = −∂L/∂u for every mobility u [m or m/rad],
    /// from the system Jacobian transpose (Stage::Position). Entry i is the moment arm about the
    /// i-th generalized speed.
    SimTK::Vector calcMomentArms(const SimTK::State& state,
                                 const SimTK::SimbodyMatterSubsystem& matter) const;

    /// The same entry for one pin's speed, from the pin's axis alone (no system Jacobian, no
    /// allocation): what a sample calls for each coordinate (Stage::Position).
    double calcMomentArmAboutPin(const SimTK::State& state,
                                 const SimTK::MobilizedBody::Pin& pin) const;

private:
    std::string m_name;
    std::vector<PathPoint> m_points;
};

} // namespace musclesim
