#include "musclesim/simbody/MusclePath.h"

#include <stdexcept>

namespace musclesim {

using SimTK::State;
using SimTK::Vec3;

MusclePath::MusclePath(std::string name, std::vector<PathPoint> points)
    : m_name(std::move(name)), m_points(std::move(points)) {
    if (m_points.size() < 2) {
        throw std::invalid_argument("path '" + m_name + "' has " + std::to_string(m_points.size()) +
                                    " point(s); a path needs at least an origin and an insertion");
    }
}

double MusclePath::calcLength(const State& state) const {
    double length_m = 0.0;
    Vec3 previous_G = m_points[0].body.findStationLocationInGround(state, m_points[0].p_BP);
    for (std::size_t i = 1; i < m_points.size(); ++i) {
        const Vec3 next_G = m_points[i].body.findStationLocationInGround(state, m_points[i].p_BP);
        length_m += (next_G - previous_G).norm();
        previous_G = next_G;
    }
    return length_m;
}

PathKinematics MusclePath::calcKinematics(const State& state) const {
    PathKinematics k{0.0, 0.0};
    Vec3 previous_p_G, previous_v_G;
    m_points[0].body.findStationLocationAndVelocityInGround(state, m_points[0].p_BP, previous_p_G,
                                                            previous_v_G);
    for (std::size_t i = 1; i < m_points.size(); ++i) {
        Vec3 p_G, v_G;
        m_points[i].body.findStationLocationAndVelocityInGround(state, m_points[i].p_BP, p_G, v_G);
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

void MusclePath::applyTension(const State& state, double tension_N,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces_G) const {
    Vec3 previous_G = m_points[0].body.findStationLocationInGround(state, m_points[0].p_BP);
    for (std::size_t i = 1; i < m_points.size(); ++i) {
        const PathPoint& a = m_points[i - 1];
        const PathPoint& b = m_points[i];
        const Vec3 next_G = b.body.findStationLocationInGround(state, b.p_BP);
        const Vec3 segment = next_G - previous_G;
        const double length = segment.norm();
        if (length > 0.0 && a.body.getMobilizedBodyIndex() != b.body.getMobilizedBodyIndex()) {
            const Vec3 force_G = (tension_N / length) * segment; // on a, toward b
            a.body.applyForceToBodyPoint(state, a.p_BP, force_G, body_forces_G);
            b.body.applyForceToBodyPoint(state, b.p_BP, -force_G, body_forces_G);
        }
        previous_G = next_G;
    }
}

SimTK::Vector MusclePath::calcMomentArms(const State& state,
                                         const SimTK::SimbodyMatterSubsystem& matter) const {
    SimTK::Vector_<SimTK::SpatialVec> body_forces_G(matter.getNumBodies(),
                                                    SimTK::SpatialVec(Vec3(0), Vec3(0)));
    applyTension(state, 1.0, body_forces_G);
    SimTK::Vector generalized_forces;
    matter.multiplyBySystemJacobianTranspose(state, body_forces_G, generalized_forces);
    return generalized_forces;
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
    Vec3 previous_G = m_points[0].body.findStationLocationInGround(state, m_points[0].p_BP);
    for (std::size_t i = 1; i < m_points.size(); ++i) {
        const PathPoint& a = m_points[i - 1];
        const PathPoint& b = m_points[i];
        const Vec3 next_G = b.body.findStationLocationInGround(state, b.p_BP);
        const Vec3 segment = next_G - previous_G;
        const double length = segment.norm();
        if (length > 0.0 && a.body.getMobilizedBodyIndex() != b.body.getMobilizedBodyIndex()) {
            const Vec3 force_G = segment / length; // on a, toward b (as applyTension)
            if (isOutboard(a.body)) {
                arm += ~(h % (previous_G - o)) * force_G;
            }
            if (isOutboard(b.body)) {
                arm -= ~(h % (next_G - o)) * force_G;
            }
        }
        previous_G = next_G;
    }
    return arm;
}

} // namespace musclesim
