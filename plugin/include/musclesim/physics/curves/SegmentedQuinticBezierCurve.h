#pragma once
/** @file
The smooth segmented curve every Millard curve is made of (docs/PHYSICS.md §3.2, §3.8): a chain
of quintic Bézier segments in the plane, with straight-line extrapolation outside its domain.

Each segment k is the parametric curve (X_k(u), Y_k(u)), u ∈ [0, 1], given by six control points.
To evaluate y(x) the segment holding x is found, X_k(u) = x is solved for u, and
    y = Y_k(u),   y' = Y_k'/X_k',   y'' = (Y_k'' X_k' − Y_k' X_k'') / X_k'^3.
Outside the domain [x_a, x_b] the curve is the line through its end point with its end slope.

The u-solve is Newton's method to |X_k(u) − x| ≤ 100 ε (OpenSim's tolerance, docs/PHYSICS.md §3.2),
seeded from a table of X_k at equally spaced u and, on segments whose x control points increase
(every Millard curve), safeguarded by bisection so it cannot fail. OpenSim seeds from a fitted
spline instead; any converged seed gives y within |y'| · 4e-14 of OpenSim's.

The integral ∫_{x_a}^{x} y dx (for potential energy) is exact: on a segment it is ∫ Y_k X_k' du,
a polynomial of degree 10 in u. (OpenSim integrates numerically and fits a spline; both agree to
that spline's accuracy.) Beyond x_b it continues as ∫ of the extrapolation line; below x_a too
(OpenSim's left extrapolation drops a square, docs/PHYSICS.md §3.8; for the passive-fiber and tendon
curves, the only ones with an integral, y_a = s_a = 0 and the two agree).

Evaluation allocates nothing and does no string work; errors (a u-solve that does not converge on a
non-monotonic user curve) throw std::runtime_error naming the curve and x.
*/

#include <array>
#include <string>
#include <vector>

namespace musclesim {

/// Six control points of one quintic Bézier segment.
struct QuinticBezierSegment {
    std::array<double, 6> x; ///< x control values, in the curve's x units
    std::array<double, 6> y; ///< y control values, in the curve's y units
};

/// The line a curve continues with outside its domain, at each end.
struct CurveExtrapolation {
    double value_at_start; ///< y_a = y(x_a)
    double slope_at_start; ///< s_a, dy/dx used for x < x_a
    double value_at_end;   ///< y_b = y(x_b)
    double slope_at_end;   ///< s_b, dy/dx used for x > x_b
};

/// A curve's value with its first and second derivatives with respect to x, at one x.
struct CurveValue {
    double value;             ///< y
    double first_derivative;  ///< dy/dx
    double second_derivative; ///< d²y/dx²
};

/// A curve's value and first derivative with respect to x, at one x.
struct CurveSlope {
    double value;            ///< y
    double first_derivative; ///< dy/dx
};

/// A chain of quintic Bézier segments with linear extrapolation. Immutable once built.
class SegmentedQuinticBezierCurve {
public:
    /// Builds a curve from its segments (consecutive segments must share end points) and its
    /// extrapolation lines. `name` appears in error messages. With `with_integral` the integral
    /// ∫_{x_a}^{x} y dx is available through calcIntegral().
    SegmentedQuinticBezierCurve(std::string name, const std::vector<QuinticBezierSegment>& segments,
                                const CurveExtrapolation& extrapolation, bool with_integral);

    const std::string& getName() const { return m_name; }
    /// x_a, the start of the Bézier domain.
    double getDomainStart() const { return m_domain_start; }
    /// x_b, the end of the Bézier domain.
    double getDomainEnd() const { return m_domain_end; }
    const CurveExtrapolation& getExtrapolation() const { return m_extrapolation; }
    /// The segments' control points, as built.
    std::vector<QuinticBezierSegment> getSegments() const;
    int getNumSegments() const { return static_cast<int>(m_segments.size()); }
    bool hasIntegral() const { return m_with_integral; }

    /// y(x). NaN gives NaN.
    double calcValue(double x) const;
    /// d^order y / dx^order for order 1 or 2; throws std::invalid_argument for any other order.
    double calcDerivative(double x, int order) const;
    /// y, dy/dx and d²y/dx² from one u-solve.
    CurveValue calcValueAndDerivatives(double x) const;
    /// y and dy/dx from one u-solve, without the second derivative (what the muscle needs).
    CurveSlope calcValueAndSlope(double x) const;
    /// ∫_{x_a}^{x} y dx; throws std::logic_error if the curve was built without its integral.
    double calcIntegral(double x) const;

private:
    /// Precomputed per-segment data: power-basis coefficients (c[0] + c[1] u + ... + c[5] u^5) and
    /// the seed table.
    struct Segment {
        // 64: the seed is then close enough that Newton needs one iteration for 90% of the
        // default study run's u-solves and two for 2% (with 32: 40% and 54%; counted once with a
        // temporary counter, not kept; the run's instructions: benchmarks/run_instructions.md).
        static constexpr int kSeedIntervals = 64;
        QuinticBezierSegment control; // as given, for getSegments()
        std::array<double, 6> x_coefficients;
        std::array<double, 6> y_coefficients;
        std::array<double, 11> integral_coefficients;  // ∫_0^u Y X' du, power basis in u
        std::array<double, kSeedIntervals + 1> seed_x; // X(j / kSeedIntervals)
        // du/dX at the same u (0 where X' = 0), and 1 / (seed_x[j + 1] - seed_x[j]) (0 for an
        // empty interval): with seed_x a division-free cubic Hermite interpolant of u(x).
        std::array<double, kSeedIntervals + 1> seed_inverse_slope;
        std::array<double, kSeedIntervals> seed_inverse_width;
        double x_start;
        double x_end;
        double integral_before; // ∫_{x_a}^{x_start} y dx
        bool x_monotonic;       // x control points non-decreasing, so X(u) is too
    };

    /// Value and derivatives at x; the second only if asked (0 otherwise).
    CurveValue evaluate(double x, bool with_second_derivative) const;
    /// Where x falls: -1 below the domain, n above it, else the segment index (docs/PHYSICS.md
    /// §3.2).
    int findSegment(double x) const;
    /// Solves X_k(u) = x for u on segment k.
    double solveParameter(const Segment& segment, double x) const;

    std::string m_name;
    std::vector<Segment> m_segments;
    CurveExtrapolation m_extrapolation;
    double m_domain_start;
    double m_domain_end;
    bool m_with_integral;
};

} // namespace musclesim
