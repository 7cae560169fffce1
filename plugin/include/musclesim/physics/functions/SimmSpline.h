#pragma once
/** @file
OpenSim's SimmSpline (also read as NaturalCubicSpline): the Forsythe-Malcolm-Moler interpolating
cubic, whose end conditions match third derivatives to divided differences, with linear
extrapolation beyond the data by the end slopes (docs/EXCITATIONS.md). Coefficients are
computed once, at construction, in OpenSim's operation order.
*/

#include "musclesim/physics/Excitation.h"

#include <vector>

namespace musclesim {

class SimmSpline final : public ExcitationSource {
public:
    /// x [s] strictly increasing, y [normalized], at least 2 points (2: a line; 3: the parabola
    /// through them). Throws InvalidParameterError naming x or y.
    SimmSpline(std::vector<double> x, std::vector<double> y);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    /// 0 beyond the data (the linear continuation).
    double calcSecondDerivative(double time_s) const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<SimmSpline>(*this);
    }
    std::string describe() const override;
    const std::vector<double>& getX() const { return m_x; }
    const std::vector<double>& getY() const { return m_y; }

private:
    /// Which piece t falls in, for x_0 < t < x_{n-1} (OpenSim's search; piece 0 for n = 2).
    std::size_t findPiece(double t) const;

    std::vector<double> m_x, m_y;
    // Piece i: y_i + Δ (b_i + Δ (c_i + Δ d_i)), Δ = t − x_i.
    std::vector<double> m_b, m_c, m_d;
};

} // namespace musclesim
