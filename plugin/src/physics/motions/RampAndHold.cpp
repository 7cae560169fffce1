#include "musclesim/physics/motions/PrescribedAngle.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>

namespace musclesim {

namespace {

constexpr const char* kComponent = "RampAndHold";
constexpr double kDegreesPerRadian = 180.0 / M_PI;

} // namespace

RampAndHold::RampAndHold(const RampAndHoldParameters& parameters) : m_parameters(parameters) {
    const RampAndHoldParameters& p = parameters;
    requireParameter(std::isfinite(p.from_rad), kComponent, "from_rad", p.from_rad, "finite");
    requireParameter(std::isfinite(p.to_rad) && p.to_rad != p.from_rad, kComponent, "to_rad",
                     p.to_rad, "finite and != from_rad = " + formatNumber(p.from_rad));
    requireParameter(std::isfinite(p.speed_radps) && p.speed_radps > 0.0, kComponent, "speed_radps",
                     p.speed_radps, "speed_radps > 0 (a speed of zero never moves)");
    requireParameter(std::isfinite(p.start_s) && p.start_s >= 0.0, kComponent, "start_s", p.start_s,
                     "start_s >= 0");
    requireParameter(std::isfinite(p.corner_s) && p.corner_s > 0.0, kComponent, "corner_s",
                     p.corner_s, "corner_s > 0");
    const double distance_rad = std::abs(p.to_rad - p.from_rad);
    const double move_s = distance_rad / p.speed_radps; // the corners take V·t_c of the distance
    requireParameter(move_s >= p.corner_s, kComponent, "speed_radps", p.speed_radps,
                     "speed_radps <= |to_rad - from_rad| / corner_s = " +
                         formatNumber(distance_rad / p.corner_s) + " (the move of " +
                         formatNumber(distance_rad * kDegreesPerRadian, 6) +
                         " deg is too short for two corners of " + formatNumber(p.corner_s) +
                         " s at that speed)");
    m_direction = p.to_rad > p.from_rad ? 1.0 : -1.0;
    m_t0 = p.start_s;
    m_t1 = m_t0 + p.corner_s;
    m_t2 = m_t0 + move_s; // the second corner starts t_c before the move's end
    m_t3 = m_t2 + p.corner_s;
}

double RampAndHold::calcDisplacement(double t_s) const {
    const double v = m_parameters.speed_radps, tc = m_parameters.corner_s;
    if (t_s <= m_t0) {
        return 0.0;
    }
    if (t_s < m_t1) {
        const double tau = (t_s - m_t0) / tc;
        return v * tc * tau * tau * tau * (1.0 - 0.5 * tau);
    }
    if (t_s <= m_t2) {
        return v * (0.5 * tc + (t_s - m_t1));
    }
    const double at_t2 = v * (0.5 * tc + (m_t2 - m_t1));
    if (t_s < m_t3) {
        const double tau = (t_s - m_t2) / tc;
        return at_t2 + v * tc * tau * (1.0 - tau * tau * (1.0 - 0.5 * tau));
    }
    return at_t2 + 0.5 * v * tc;
}

double RampAndHold::calcAngle(double t_s) const {
    return m_parameters.from_rad + m_direction * calcDisplacement(t_s);
}

double RampAndHold::calcSpeed(double t_s) const {
    const double v = m_parameters.speed_radps, tc = m_parameters.corner_s;
    double speed = 0.0;
    if (t_s > m_t0 && t_s < m_t1) {
        const double tau = (t_s - m_t0) / tc;
        speed = v * tau * tau * (3.0 - 2.0 * tau);
    } else if (t_s >= m_t1 && t_s <= m_t2) {
        speed = v;
    } else if (t_s > m_t2 && t_s < m_t3) {
        const double tau = (t_s - m_t2) / tc;
        speed = v * (1.0 - tau * tau * (3.0 - 2.0 * tau));
    }
    return m_direction * speed;
}

double RampAndHold::calcAcceleration(double t_s) const {
    const double v = m_parameters.speed_radps, tc = m_parameters.corner_s;
    double acceleration = 0.0;
    if (t_s > m_t0 && t_s < m_t1) {
        const double tau = (t_s - m_t0) / tc;
        acceleration = 6.0 * v / tc * tau * (1.0 - tau);
    } else if (t_s > m_t2 && t_s < m_t3) {
        const double tau = (t_s - m_t2) / tc;
        acceleration = -6.0 * v / tc * tau * (1.0 - tau);
    }
    return m_direction * acceleration;
}

std::string RampAndHold::describe() const {
    const RampAndHoldParameters& p = m_parameters;
    return "ramp-and-hold from " + formatNumber(p.from_rad * kDegreesPerRadian) + " to " +
           formatNumber(p.to_rad * kDegreesPerRadian) + " deg at " +
           formatNumber(p.speed_radps * kDegreesPerRadian) +
           " deg/s from t = " + formatNumber(p.start_s) + " s, corners " +
           formatNumber(p.corner_s) + " s";
}

} // namespace musclesim
