#pragma once
/** @file
OpenSim's GCVSpline (Woltring's GCVSPL) as an excitation source. OpenSim fits it with Simbody's
SplineFitter and evaluates it with Simbody's copy of Woltring's SPLDER; so does musclesim, so the
two agree to the last bit. That is why it lives beside the Simbody force element rather than in the
physics core, which links nothing (docs/EXCITATIONS.md).

- half_order m = 1, 2, 3, 4 (degree 2m − 1 = 1, 3, 5, 7); error_variance >= 0 (0, OpenSim's
  default, interpolates; a negative value, which OpenSim reads as "choose by generalized
  cross-validation", is accepted too). The fit is made once, at construction.
- Beyond the data the spline continues as the polynomial of degree m − 1 it is beyond its end
  knots: degree 1 holds the end value, degree 3 continues linearly, 5 quadratically, 7 cubically.
  (Simbody's Spline asserts inside the range in debug builds; musclesim calls SPLDER directly, as
  OpenSim's release build effectively does.)
- OpenSim's `weights` property is ignored by OpenSim (unit weights always); musclesim's reader
  refuses weights other than 1 rather than ignore them.
*/

#include "musclesim/physics/Excitation.h"

#include <vector>

namespace musclesim {

class GcvSpline final : public ExcitationSource {
public:
    /// x [s] strictly increasing, y [normalized], at least 2 m points. Throws
    /// InvalidParameterError naming half_order, error_variance, x or y.
    GcvSpline(int half_order, std::vector<double> x, std::vector<double> y,
              double error_variance = 0.0);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    double calcSecondDerivative(double time_s) const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<GcvSpline>(*this);
    }
    std::string describe() const override;
    int getHalfOrder() const { return m_half_order; }
    int getDegree() const { return 2 * m_half_order - 1; }
    const std::vector<double>& getX() const { return m_x; }
    const std::vector<double>& getY() const { return m_y; }

private:
    double evaluate(int derivative_order, double time_s) const;

    int m_half_order;
    double m_error_variance;
    std::vector<double> m_x, m_y;
    std::vector<double> m_coefficients; // the fitted spline's values at the knots (SPLDER's c)
};

} // namespace musclesim
