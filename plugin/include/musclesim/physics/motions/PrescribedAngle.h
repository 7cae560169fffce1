#pragma once
/** @file
An angle imposed on a joint coordinate as a function of time, the way a robot or a clinician moves a
relaxed limb: the coordinate follows q(t) exactly and whatever torque that takes is applied at the
joint (simbody/ builds it into a Simbody Motion; the torque is reported).

RampAndHold is the constant-velocity stretch of clinical and robotic spasticity tests
(docs/CLINICAL_TESTS.md): hold at q_from, move to q_to at a constant speed, hold at q_to.
Its corners are smoothed so that the acceleration is continuous (a jump in acceleration would be a
jump in the torque the motion needs, and a stiff kink for the integrator): over a corner of
duration t_c the speed follows the smooth step S(τ) = 3τ² − 2τ³ (τ = time into the corner / t_c)
from 0 to V (and back), so the corner covers V·t_c/2 of angle and the acceleration peaks at
1.5·V/t_c. The constant-speed stretch between the corners lasts |q_to − q_from|/V − t_c.
*/

#include <memory>
#include <string>

namespace musclesim {

/// q(t) with its first two time derivatives, all exact (Simbody requires qdot and qdotdot to be
/// the derivatives of q).
class PrescribedAngle {
public:
    virtual ~PrescribedAngle() = default;
    virtual double calcAngle(double t_s) const = 0;        ///< [rad]
    virtual double calcSpeed(double t_s) const = 0;        ///< [rad/s]
    virtual double calcAcceleration(double t_s) const = 0; ///< [rad/s²]
    /// One line for logs and listings.
    virtual std::string describe() const = 0;
};

struct RampAndHoldParameters {
    double from_rad = 0.0;    ///< q_from, the angle held first
    double to_rad = 0.0;      ///< q_to, the angle held last (!= from_rad)
    double speed_radps = 1.0; ///< V, the constant speed of the move [rad/s], > 0
    double start_s = 0.5;     ///< when the move starts [s], >= 0
    double corner_s = 0.05;   ///< t_c, the duration of each smooth corner [s], > 0
};

class RampAndHold final : public PrescribedAngle {
public:
    /// Throws InvalidParameterError naming the parameter if a value is out of range, or if the
    /// move is too short for its two corners (|q_to − q_from| < V·t_c).
    explicit RampAndHold(const RampAndHoldParameters& parameters);
    double calcAngle(double t_s) const override;
    double calcSpeed(double t_s) const override;
    double calcAcceleration(double t_s) const override;
    std::string describe() const override;

    const RampAndHoldParameters& getParameters() const { return m_parameters; }
    /// When the constant-speed stretch begins and ends, and when the move ends [s].
    double getConstantSpeedStart() const { return m_t1; }
    double getConstantSpeedEnd() const { return m_t2; }
    double getMoveEnd() const { return m_t3; }

private:
    /// The displacement [rad, in the direction of the move] at `t_s`, and its derivatives.
    double calcDisplacement(double t_s) const;
    RampAndHoldParameters m_parameters;
    double m_direction;            // +1 or −1: the sign of q_to − q_from
    double m_t0, m_t1, m_t2, m_t3; // corner start, constant speed, second corner, end [s]
};

} // namespace musclesim
