#include "musclesim/simbody/MusclePath.h"

#include <algorithm>
#include <stdexcept>

namespace musclesim {

using SimTK::State;
using SimTK::Vec3;

namespace {
/// OpenSim's ConditionalPathPoint widens its range by this much either side [rad].
constexpr double kRangeWidening_rad = 1e-5;

/// The index of the first point from `i` on that is on the path, or points.size().
std::size_t nextActive(const std::vector<PathPoint>& points, const State& state, std::size_t i) {
    while (i < points.size() && !points[i].isActive(state)) {
        ++i;
    }
    return i;
}
} // namespace

bool PathPoint::isActive(const State& state) const {
    if (condition_pin.isEmptyHandle()) {
        return true;
    }
    const double q = condition_pin.getOneQ(state, 0);
    return q >= range_min_rad - kRangeWidening_rad && q <= range_max_rad + kRangeWidening_rad;
}

Vec3 PathPoint::calcLocation(const State& state) const {
    if (!isMoving()) {
        return p_BP;
    }
    const double q = std::clamp(moving_pin.getOneQ(state, 0), moving_min_rad, moving_max_rad);
    return Vec3(location_functions[0]->calcValue(q), location_functions[1]->calcValue(q),
                location_functions[2]->calcValue(q));
}

Vec3 PathPoint::calcLocationDerivative(const State& state) const {
    if (!isMoving()) {
        return Vec3(0);
    }
    const double q = moving_pin.getOneQ(state, 0); // unclamped, as OpenSim's getdPointdQ
    return Vec3(location_functions[0]->calcDerivative(q), location_functions[1]->calcDerivative(q),
                location_functions[2]->calcDerivative(q));
}

namespace {
/// A point's location and velocity in Ground: the body's station velocity, plus a moving
/// point's own velocity in the body, f'(q) q̇, rotated to Ground.
void findLocationAndVelocityInGround(const PathPoint& point, const State& state, Vec3& p_G,
                                     Vec3& v_G) {
    const Vec3 p_BP = point.calcLocation(state);
    point.body.findStationLocationAndVelocityInGround(state, p_BP, p_G, v_G);
    if (point.isMoving()) {
        v_G += point.body.getBodyRotation(state) *
               (point.calcLocationDerivative(state) * point.moving_pin.getOneU(state, 0));
    }
}
} // namespace

bool MusclePath::hasMovingPoints() const {
    return std::any_of(m_points.begin(), m_points.end(),
                       [](const PathPoint& p) { return p.isMoving(); });
}

MusclePath::MusclePath(std::string name, std::vector<PathPoint> points)
    : m_name(std::move(name)), m_points(std::move(points)) {
    std::size_t fixed = 0;
    for (const PathPoint& point : m_points) {
        fixed += point.condition_pin.isEmptyHandle() ? 1 : 0;
    }
    if (m_points.size() < 2) {
        throw std::invalid_argument("path '" + m_name + "' has " + std::to_string(m_points.size()) +
                                    " point(s); a path needs at least an origin and an insertion");
    }
    if (fixed < 2) {
        throw std::invalid_argument("path '" + m_name + "' has " + std::to_string(fixed) +
                                    " point(s) that are not conditional; a path needs at least "
                                    "an origin and an insertion that are always on it");
    }
}

double MusclePath::calcLength(const State& state) const {
    double length_m = 0.0;
    std::size_t i = nextActive(m_points, state, 0);
    Vec3 previous_G =
        m_points[i].body.findStationLocationInGround(state, m_points[i].calcLocation(state));
    for (i = nextActive(m_points, state, i + 1); i < m_points.size();
         i = nextActive(m_points, state, i + 1)) {
        const Vec3 next_G =
            m_points[i].body.findStationLocationInGround(state, m_points[i].calcLocation(state));
        length_m += (next_G - previous_G).norm();
        previous_G = next_G;
    }
    return length_m;
}

PathKinematics MusclePath::calcKinematics(const State& state) const {
    PathKinematics k{0.0, 0.0};
    Vec3 previous_p_G, previous_v_G;
    std::size_t i = nextActive(m_points, state, 0);
    findLocationAndVelocityInGround(m_points[i], state, previous_p_G, previous_v_G);
    for (i = nextActive(m_points, state, i + 1); i < m_points.size();
         i = nextActive(m_points, state, i + 1)) {
        Vec3 p_G, v_G;
        findLocationAndVelocityInGround(m_points[i], state, p_G, v_G);
        const Vec3 segment = p_G - previous_p_G;
        const double length = segment.norm();
        k.length_m += length;
        if (length > 0.0) { // coincident points contribute no speed (and no direction)
            k.lengthening_speed_mps += ~(segment / length) * (v_G - previous_v_G);
        }
        previous_p_G = p_G;
        previous_v_G = v_G;
    }
    return k;
}

namespace {
/// Calls visit(a, p_a_G, b, p_b_G, segment_G, length) for each segment along which the tension
/// pulls point a toward b (one that has a length and joins two bodies; docs/PHYSICS.md §6).
template <class Visit>
void forEachPull(const std::vector<PathPoint>& points, const State& state, Visit&& visit) {
    std::size_t previous = nextActive(points, state, 0);
    Vec3 previous_G = points[previous].body.findStationLocationInGround(
        state, points[previous].calcLocation(state));
    for (std::size_t i = nextActive(points, state, previous + 1); i < points.size();
         previous = i, i = nextActive(points, state, i + 1)) {
        const PathPoint& a = points[previous];
        const PathPoint& b = points[i];
        const Vec3 next_G = b.body.findStationLocationInGround(state, b.calcLocation(state));
        const Vec3 segment = next_G - previous_G;
        const double length = segment.norm();
        if (length > 0.0 && a.body.getMobilizedBodyIndex() != b.body.getMobilizedBodyIndex()) {
            visit(a, previous_G, b, next_G, segment, length);
        }
        previous_G = next_G;
    }
}
} // namespace

namespace {
/// A moving point's generalized force on its pin from force_G at it: (R_GB ∂p/∂q) · F.
void applyMovingPointForce(const PathPoint& point, const State& state, const Vec3& force_G,
                           SimTK::Vector& mobility_forces) {
    const Vec3 dp_dq_G = point.body.getBodyRotation(state) * point.calcLocationDerivative(state);
    point.moving_pin.applyOneMobilityForce(state, 0, ~dp_dq_G * force_G, mobility_forces);
}
} // namespace

void MusclePath::applyTension(const State& state, double tension_N,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces_G,
                              SimTK::Vector* mobility_forces) const {
    if (!mobility_forces && hasMovingPoints()) {
        throw std::invalid_argument("path '" + m_name +
                                    "' has a moving point, whose force acts on its coordinate: "
                                    "applyTension needs the mobility forces");
    }
    forEachPull(m_points, state,
                [&](const PathPoint& a, const Vec3&, const PathPoint& b, const Vec3&,
                    const Vec3& segment, double length) {
                    const Vec3 force_G = (tension_N / length) * segment; // on a, toward b
                    a.body.applyForceToBodyPoint(state, a.calcLocation(state), force_G,
                                                 body_forces_G);
                    b.body.applyForceToBodyPoint(state, b.calcLocation(state), -force_G,
                                                 body_forces_G);
                    if (a.isMoving()) {
                        applyMovingPointForce(a, state, force_G, *mobility_forces);
                    }
                    if (b.isMoving()) {
                        applyMovingPointForce(b, state, -force_G, *mobility_forces);
                    }
                });
}

SimTK::Vector MusclePath::calcMomentArms(const State& state,
                                         const SimTK::SimbodyMatterSubsystem& matter) const {
    SimTK::Vector_<SimTK::SpatialVec> body_forces_G(matter.getNumBodies(),
                                                    SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector mobility_forces(state.getNU(), 0.0);
    applyTension(state, 1.0, body_forces_G, &mobility_forces);
    SimTK::Vector generalized_forces;
    matter.multiplyBySystemJacobianTranspose(state, body_forces_G, generalized_forces);
    return generalized_forces + mobility_forces;
}

double MusclePath::calcMomentArmAboutPin(const State& state,
                                         const SimTK::MobilizedBody::Pin& pin) const {
    // The pin turns everything outboard of it about M's z axis through M's origin: a point P
    // there moves at (h × (p − o)) u, and r = Σ_P (h × (p − o)) · F_P for unit tension.
    const SimTK::Transform X_GM = pin.getBodyTransform(state) * pin.getOutboardFrame(state);
    const Vec3 h = X_GM.z().asVec3();
    const Vec3& o = X_GM.p();
    const SimTK::MobilizedBodyIndex joint = pin.getMobilizedBodyIndex();
    auto isOutboard = [&](const SimTK::MobilizedBody& body) {
        for (const SimTK::MobilizedBody* b = &body; !b->isGround();
             b = &b->getParentMobilizedBody()) {
            if (b->getMobilizedBodyIndex() == joint) {
                return true;
            }
        }
        return false;
    };
    double arm = 0.0;
    forEachPull(m_points, state,
                [&](const PathPoint& a, const Vec3& p_a_G, const PathPoint& b, const Vec3& p_b_G,
                    const Vec3& segment, double length) {
                    const Vec3 e = segment / length; // a's pull per unit tension
                    if (isOutboard(a.body)) {
                        arm += ~(h % (p_a_G - o)) * e;
                    }
                    if (isOutboard(b.body)) {
                        arm -= ~(h % (p_b_G - o)) * e;
                    }
                    // A moving point also moves with its pin in its body.
                    if (a.isMoving() && a.moving_pin.getMobilizedBodyIndex() == joint) {
                        arm +=
                            ~(a.body.getBodyRotation(state) * a.calcLocationDerivative(state)) * e;
                    }
                    if (b.isMoving() && b.moving_pin.getMobilizedBodyIndex() == joint) {
                        arm -=
                            ~(b.body.getBodyRotation(state) * b.calcLocationDerivative(state)) * e;
                    }
                });
    return arm;
}

} // namespace musclesim
