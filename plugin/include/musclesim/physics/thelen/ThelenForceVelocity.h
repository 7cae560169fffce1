#pragma once
/** @file
Thelen 2003's force-velocity relation as OpenSim 4.5.2's Thelen2003Muscle uses it: backwards,
giving the normalized fiber velocity of an active force directly (no iteration, no damping).
With a the activation, f_L the active force-length multiplier and F = a f_L f_V the active force
(normalized by the maximum isometric force), the velocity ṽ = dl_M/dt / (v_max l_o) is Thelen's
hyperbola inside 0 < F < threshold · a f_L F_len, and its tangent line beyond either end, which
makes it strictly increasing in F for every F.

Reference: Thelen DG (2003), J Biomech Eng 125(1):70-77, eqs. 6-7; OpenSim 4.5.2's
Thelen2003Muscle (calcdlceN, calcDdlceDaFalFv). docs/PHYSICS.md §13 states the formulas.
*/

namespace musclesim {

/// The parameters of the relation (OpenSim property names).
struct ThelenForceVelocityParameters {
    double Af = 0.25;  ///< the shape factor; > 0
    double Flen = 1.4; ///< the maximum normalized lengthening force; > 1
    /// The fraction of a f_L Flen above which the relation is the line; > 1 / Flen.
    double fv_linear_extrap_threshold = 0.95;
};

class ThelenForceVelocity {
public:
    /// Throws InvalidParameterError naming the first parameter out of range, in OpenSim's order.
    explicit ThelenForceVelocity(const ThelenForceVelocityParameters& parameters = {});

    /// ṽ [optimal fiber lengths per v_max·second] of activation `a`, active force-length
    /// multiplier `fal` and active force `force` = a fal f_V (all normalized).
    double calcNormalizedFiberVelocity(double a, double fal, double force) const;
    /// d ṽ / d force at the same arguments.
    double calcDerivative(double a, double fal, double force) const;
    /// The inverse: the force-velocity multiplier f_V >= 0 whose active force a fal f_V moves
    /// the fiber at `normalized_fiber_velocity`, by OpenSim's Newton on the force (calcfvInv:
    /// from f_V = 1, until |ṽ(force) − target| < `tolerance`, at most `max_iterations` steps).
    /// Throws MuscleSolveError if it does not converge.
    double calcForceVelocityMultiplier(double a, double fal, double normalized_fiber_velocity,
                                       double tolerance, int max_iterations) const;

    const ThelenForceVelocityParameters& getParameters() const { return m_p; }

private:
    ThelenForceVelocityParameters m_p;
};

} // namespace musclesim
