#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace musclesim {

namespace {

/// OpenSim's u-solve tolerance: |X(u) − x| ≤ 100 ε, absolute in x units (docs/PHYSICS.md §3.2).
constexpr double kParameterTolerance = 100.0 * kEpsilon;
/// Newton iterations allowed on a segment without a bisection safeguard (OpenSim's limit).
constexpr int kMaxNewtonIterations = 20;
/// With the bisection safeguard each failed Newton step halves the bracket: 64 halvings take any
/// bracket in [0, 1] below the spacing of doubles.
constexpr int kMaxSafeguardedIterations = 64;

/// Power-basis coefficients of the degree-5 Bernstein polynomial with control values p.
std::array<double, 6> toPowerBasis(const std::array<double, 6>& p) {
    return {p[0],
            5.0 * (p[1] - p[0]),
            10.0 * (p[2] - 2.0 * p[1] + p[0]),
            10.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]),
            5.0 * (p[4] - 4.0 * p[3] + 6.0 * p[2] - 4.0 * p[1] + p[0]),
            p[5] - 5.0 * p[4] + 10.0 * p[3] - 10.0 * p[2] + 5.0 * p[1] - p[0]};
}

double evalPolynomial(const std::array<double, 6>& c, double u) {
    return c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * (c[4] + u * c[5]))));
}

double evalFirstDerivative(const std::array<double, 6>& c, double u) {
    return c[1] + u * (2.0 * c[2] + u * (3.0 * c[3] + u * (4.0 * c[4] + u * 5.0 * c[5])));
}

double evalSecondDerivative(const std::array<double, 6>& c, double u) {
    return 2.0 * c[2] + u * (6.0 * c[3] + u * (12.0 * c[4] + u * 20.0 * c[5]));
}

/// Coefficients of ∫_0^u Y(t) X'(t) dt (degree 10) from the power bases of X and Y.
std::array<double, 11> integralCoefficients(const std::array<double, 6>& x,
                                            const std::array<double, 6>& y) {
    std::array<double, 5> dx{};
    for (int k = 0; k < 5; ++k) {
        dx[k] = (k + 1) * x[k + 1];
    }
    std::array<double, 10> product{};
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 5; ++j) {
            product[i + j] += y[i] * dx[j];
        }
    }
    std::array<double, 11> integral{};
    for (int m = 0; m < 10; ++m) {
        integral[m + 1] = product[m] / (m + 1);
    }
    return integral;
}

double evalIntegral(const std::array<double, 11>& c, double u) {
    double sum = c[10];
    for (int m = 9; m >= 0; --m) {
        sum = c[m] + u * sum;
    }
    return sum;
}

} // namespace

SegmentedQuinticBezierCurve::SegmentedQuinticBezierCurve(
    std::string name, const std::vector<QuinticBezierSegment>& segments,
    const CurveExtrapolation& extrapolation, bool with_integral)
    : m_name(std::move(name)), m_extrapolation(extrapolation), m_with_integral(with_integral) {
    if (segments.empty()) {
        throw std::invalid_argument(m_name + ": a segmented curve needs at least one segment");
    }
    m_segments.reserve(segments.size());
    double integral_so_far = 0.0;
    for (const QuinticBezierSegment& control : segments) {
        Segment s{};
        s.control = control;
        s.x_coefficients = toPowerBasis(control.x);
        s.y_coefficients = toPowerBasis(control.y);
        s.integral_coefficients = integralCoefficients(s.x_coefficients, s.y_coefficients);
        for (int j = 0; j <= Segment::kSeedIntervals; ++j) {
            s.seed_x[j] = evalPolynomial(s.x_coefficients, double(j) / Segment::kSeedIntervals);
            const double slope =
                evalFirstDerivative(s.x_coefficients, double(j) / Segment::kSeedIntervals);
            s.seed_inverse_slope[j] = slope > 0.0 ? 1.0 / slope : 0.0;
        }
        for (int j = 0; j < Segment::kSeedIntervals; ++j) {
            const double width = s.seed_x[j + 1] - s.seed_x[j];
            s.seed_inverse_width[j] = width > 0.0 ? 1.0 / width : 0.0;
        }
        s.x_start = control.x[0];
        s.x_end = control.x[5];
        s.x_monotonic = std::is_sorted(control.x.begin(), control.x.end());
        s.integral_before = integral_so_far;
        integral_so_far += evalIntegral(s.integral_coefficients, 1.0);
        m_segments.push_back(s);
    }
    m_domain_start = m_segments.front().x_start;
    m_domain_end = m_segments.back().x_end;
}

std::vector<QuinticBezierSegment> SegmentedQuinticBezierCurve::getSegments() const {
    std::vector<QuinticBezierSegment> result;
    result.reserve(m_segments.size());
    for (const Segment& s : m_segments) {
        result.push_back(s.control);
    }
    return result;
}

int SegmentedQuinticBezierCurve::findSegment(double x) const {
    if (x < m_domain_start) {
        return -1;
    }
    const int n = getNumSegments();
    if (x > m_domain_end) {
        return n;
    }
    // The first segment with x_start <= x < x_end; x == x_b belongs to the last one. At an
    // interior joint the later segment is chosen, as OpenSim does (both give the same value).
    for (int k = 0; k < n; ++k) {
        if (m_segments[k].x_start <= x && x < m_segments[k].x_end) {
            return k;
        }
    }
    return n - 1;
}

double SegmentedQuinticBezierCurve::solveParameter(const Segment& s, double x) const {
    // Seed from x alone (never from an earlier call, so results cannot depend on history): find
    // the seed interval by bisection, then interpolate the inverse u(x) there.
    constexpr int kIntervals = Segment::kSeedIntervals;
    int j = 0;
    for (int width = kIntervals / 2; width >= 1; width /= 2) {
        if (s.seed_x[j + width] <= x) {
            j += width;
        }
    }
    j = std::min(j, kIntervals - 1);
    const double x0 = s.seed_x[j];
    const double width_x = s.seed_x[j + 1] - x0;
    const double t = std::min(1.0, std::max(0.0, (x - x0) * s.seed_inverse_width[j]));
    double u;
    if (s.seed_inverse_slope[j] > 0.0 && s.seed_inverse_slope[j + 1] > 0.0) {
        // Cubic Hermite in x through (x0, u0) and (x1, u1) with du/dx = 1 / X'(u) at both ends:
        // the seed's error is O(h^4), so Newton below usually needs one iteration.
        const double h00 = (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t);
        const double h10 = t * (1.0 - t) * (1.0 - t);
        const double h01 = t * t * (3.0 - 2.0 * t);
        const double h11 = t * t * (t - 1.0);
        const double u0 = double(j) / kIntervals;
        const double u1 = double(j + 1) / kIntervals;
        u = h00 * u0 + h01 * u1 +
            width_x * (h10 * s.seed_inverse_slope[j] + h11 * s.seed_inverse_slope[j + 1]);
        u = std::min(u1, std::max(u0, u));
    } else {
        // A flat end (X' = 0) makes the inverse's slope infinite: interpolate linearly.
        u = (j + (width_x > 0.0 ? t : 0.5)) / kIntervals;
    }

    double residual = evalPolynomial(s.x_coefficients, u) - x;
    if (s.x_monotonic) {
        // X is non-decreasing on [0, 1]: keep a bracket [lo, hi] with X(lo) <= x <= X(hi) and fall
        // back to bisection whenever Newton would leave it.
        double lo = 0.0;
        double hi = 1.0;
        for (int it = 0; it < kMaxSafeguardedIterations; ++it) {
            if (std::abs(residual) <= kParameterTolerance) {
                return u;
            }
            (residual < 0.0 ? lo : hi) = u;
            const double slope = evalFirstDerivative(s.x_coefficients, u);
            double next = slope > 0.0 ? u - residual / slope : lo - 1.0;
            if (!(next > lo && next < hi)) {
                next = 0.5 * (lo + hi);
            }
            if (next == u) {
                return u; // the bracket has collapsed to adjacent doubles
            }
            u = next;
            residual = evalPolynomial(s.x_coefficients, u) - x;
        }
        return u;
    }
    // A user curve whose x control points double back: OpenSim's plain clamped Newton.
    for (int it = 0; it < kMaxNewtonIterations && std::abs(residual) > kParameterTolerance; ++it) {
        const double slope = evalFirstDerivative(s.x_coefficients, u);
        if (slope == 0.0) {
            break;
        }
        u = std::min(1.0, std::max(0.0, u - residual / slope));
        residual = evalPolynomial(s.x_coefficients, u) - x;
    }
    if (std::abs(residual) > kParameterTolerance) {
        throw std::runtime_error(m_name + ": could not solve the Bezier parameter at x = " +
                                 formatNumber(x) + " (residual " + formatNumber(residual) +
                                 "); the curve's x control points are not monotonic");
    }
    return u;
}

double SegmentedQuinticBezierCurve::calcValue(double x) const {
    if (std::isnan(x)) {
        return x;
    }
    const int k = findSegment(x);
    if (k < 0) {
        return m_extrapolation.value_at_start +
               m_extrapolation.slope_at_start * (x - m_domain_start);
    }
    if (k >= getNumSegments()) {
        return m_extrapolation.value_at_end + m_extrapolation.slope_at_end * (x - m_domain_end);
    }
    const Segment& s = m_segments[k];
    return evalPolynomial(s.y_coefficients, solveParameter(s, x));
}

CurveValue SegmentedQuinticBezierCurve::evaluate(double x, bool with_second_derivative) const {
    if (std::isnan(x)) {
        return {x, x, x};
    }
    const int k = findSegment(x);
    if (k < 0) {
        return {m_extrapolation.value_at_start +
                    m_extrapolation.slope_at_start * (x - m_domain_start),
                m_extrapolation.slope_at_start, 0.0};
    }
    if (k >= getNumSegments()) {
        return {m_extrapolation.value_at_end + m_extrapolation.slope_at_end * (x - m_domain_end),
                m_extrapolation.slope_at_end, 0.0};
    }
    const Segment& s = m_segments[k];
    const double u = solveParameter(s, x);
    const double dx = evalFirstDerivative(s.x_coefficients, u);
    const double dy = evalFirstDerivative(s.y_coefficients, u);
    double second = 0.0;
    if (with_second_derivative) {
        const double ddx = evalSecondDerivative(s.x_coefficients, u);
        const double ddy = evalSecondDerivative(s.y_coefficients, u);
        second = (ddy * dx - dy * ddx) / (dx * dx * dx);
    }
    return {evalPolynomial(s.y_coefficients, u), dy / dx, second};
}

CurveValue SegmentedQuinticBezierCurve::calcValueAndDerivatives(double x) const {
    return evaluate(x, true);
}

CurveSlope SegmentedQuinticBezierCurve::calcValueAndSlope(double x) const {
    const CurveValue v = evaluate(x, false);
    return {v.value, v.first_derivative};
}

double SegmentedQuinticBezierCurve::calcDerivative(double x, int order) const {
    if (order == 1) {
        return evaluate(x, false).first_derivative;
    }
    if (order == 2) {
        return calcValueAndDerivatives(x).second_derivative;
    }
    throw std::invalid_argument(m_name + ": calcDerivative supports order 1 or 2, not " +
                                std::to_string(order));
}

double SegmentedQuinticBezierCurve::calcIntegral(double x) const {
    if (!m_with_integral) {
        throw std::logic_error(m_name + ": this curve was built without its integral");
    }
    if (std::isnan(x)) {
        return x;
    }
    const int k = findSegment(x);
    if (k < 0) {
        const double dx = x - m_domain_start;
        return dx * (m_extrapolation.value_at_start + 0.5 * m_extrapolation.slope_at_start * dx);
    }
    if (k >= getNumSegments()) {
        const Segment& last = m_segments.back();
        const double at_end = last.integral_before + evalIntegral(last.integral_coefficients, 1.0);
        const double dx = x - m_domain_end;
        return at_end +
               dx * (m_extrapolation.value_at_end + 0.5 * m_extrapolation.slope_at_end * dx);
    }
    const Segment& s = m_segments[k];
    return s.integral_before + evalIntegral(s.integral_coefficients, solveParameter(s, x));
}

} // namespace musclesim
