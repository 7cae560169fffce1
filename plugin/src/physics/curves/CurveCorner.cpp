#include "CurveCorner.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <string>

namespace musclesim::detail {

QuinticBezierSegment makeCornerSegment(const char* curve_name, int segment_index,
                                       const CurveKnot& start, const CurveKnot& end,
                                       double corner) {
    const double x0 = start.x, y0 = start.y, s0 = start.slope;
    const double x1 = end.x, y1 = end.y, s1 = end.slope;
    const std::string where = std::string(curve_name) + ": segment " +
                              std::to_string(segment_index) + " from (" + formatNumber(x0) + ", " +
                              formatNumber(y0) + ") to (" + formatNumber(x1) + ", " +
                              formatNumber(y1) + ")";
    if (!(corner >= 0.0 && corner <= 1.0)) {
        throw InvalidParameterError(where + ": corner parameter " + formatNumber(corner) +
                                    " is outside [0, 1] (a curviness outside [0, 1])");
    }
    // Intersection of the tangent lines; nearly parallel tangents meet at the midpoint.
    const double xc = std::abs(s0 - s1) > kSqrtEpsilon ? (y1 - y0 - x1 * s1 + x0 * s0) / (s0 - s1)
                                                       : 0.5 * (x0 + x1);
    const double yc = (xc - x1) * s1 + y1;
    // A C-shaped corner: the intersection is nearer to each end than the ends are to each other.
    const double a = (xc - x0) * (xc - x0) + (yc - y0) * (yc - y0);
    const double b = (xc - x1) * (xc - x1) + (yc - y1) * (yc - y1);
    const double d = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
    if (!(d > a && d > b)) {
        throw InvalidParameterError(
            where + ": the end slopes " + formatNumber(s0) + " and " + formatNumber(s1) +
            " do not make a C-shaped corner (their tangent lines meet at (" + formatNumber(xc) +
            ", " + formatNumber(yc) + "), too far from the segment); the curve's parameters are " +
            "inconsistent with each other");
    }
    const double x_near_start = x0 + corner * (xc - x0);
    const double y_near_start = y0 + corner * (yc - y0);
    const double x_near_end = x1 + corner * (xc - x1);
    const double y_near_end = y1 + corner * (yc - y1);
    return {{x0, x_near_start, x_near_start, x_near_end, x_near_end, x1},
            {y0, y_near_start, y_near_start, y_near_end, y_near_end, y1}};
}

std::vector<QuinticBezierSegment> makeCornerChain(const char* curve_name,
                                                  const std::vector<CurveKnot>& knots,
                                                  const std::vector<double>& corners) {
    std::vector<QuinticBezierSegment> segments;
    segments.reserve(corners.size());
    for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
        segments.push_back(
            makeCornerSegment(curve_name, static_cast<int>(k), knots[k], knots[k + 1], corners[k]));
    }
    return segments;
}

SegmentedQuinticBezierCurve makeCornerCurve(const char* curve_name,
                                            const std::vector<CurveKnot>& knots,
                                            const std::vector<double>& corners,
                                            bool with_integral) {
    const CurveExtrapolation extrapolation{knots.front().y, knots.front().slope, knots.back().y,
                                           knots.back().slope};
    return SegmentedQuinticBezierCurve(curve_name, makeCornerChain(curve_name, knots, corners),
                                       extrapolation, with_integral);
}

} // namespace musclesim::detail
