#pragma once
/** @file
OpenSim's PiecewiseConstantFunction and PiecewiseLinearFunction as excitation sources, evaluated
as OpenSim 4.5.2 evaluates them (docs/EXCITATIONS.md). x [s] strictly increasing, y
[normalized], at least 2 points.
*/

#include "musclesim/physics/Excitation.h"

#include <vector>

namespace musclesim {

/// Zero-order hold of the left knot's value: y_k on (x_k, x_{k+1}), y_0 up to x_0, y_{n-1} from
/// x_{n-1} on. At an interior knot itself OpenSim's bisection returns y_m or y_{m-1} depending on
/// the number of knots (B7's table); musclesim runs the same bisection, so it agrees there too.
/// The value jumps at every interior knot: getDiscontinuityTimes() lists them, and musclesim's
/// simulations end a step at each (OpenSim steps across them under error control).
class PiecewiseConstantFunction final : public ExcitationSource {
public:
    /// Throws InvalidParameterError naming x or y (sizes, count, finite, strictly increasing x).
    PiecewiseConstantFunction(std::vector<double> x, std::vector<double> y);
    double calcValue(double time_s) const override;
    double calcDerivative(double) const override { return 0.0; }
    double calcSecondDerivative(double) const override { return 0.0; }
    std::vector<double> getDiscontinuityTimes() const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<PiecewiseConstantFunction>(*this);
    }
    std::string describe() const override;
    const std::vector<double>& getX() const { return m_x; }
    const std::vector<double>& getY() const { return m_y; }

private:
    std::vector<double> m_x, m_y;
};

/// Linear interpolation between knots and linear extrapolation with the end segments' slopes.
class PiecewiseLinearFunction final : public ExcitationSource {
public:
    /// Throws InvalidParameterError naming x or y (sizes, count, finite, strictly increasing x).
    PiecewiseLinearFunction(std::vector<double> x, std::vector<double> y);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    /// 0 inside each piece (and at a knot, where the first derivative jumps).
    double calcSecondDerivative(double) const override { return 0.0; }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<PiecewiseLinearFunction>(*this);
    }
    std::string describe() const override;
    const std::vector<double>& getX() const { return m_x; }
    const std::vector<double>& getY() const { return m_y; }

private:
    std::vector<double> m_x, m_y;
    std::vector<double> m_slope_per_s; // b_i on [x_i, x_{i+1}]; b_{n-1} = b_{n-2}
};

} // namespace musclesim
