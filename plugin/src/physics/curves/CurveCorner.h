#pragma once
// Building block of the Millard curves: one quintic Bézier "corner" segment between two points
// with given slopes (docs/PHYSICS.md §3.1). Internal to the library.

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

#include <vector>

namespace musclesim::detail {

/// A point the curve passes through and its slope there.
struct CurveKnot {
    double x;
    double y;
    double slope; // dy/dx at (x, y)
};

/// Corner parameter c = 0.1 + 0.8 k for a user curviness k in [0, 1] (docs/PHYSICS.md §3.1).
inline double cornerParameterFromCurviness(double curviness) {
    return 0.1 + 0.8 * curviness;
}

/// The segment from `start` to `end` whose inner control points lie a fraction `corner` (in
/// [0, 1]) of the way toward the intersection of the two tangent lines. Throws
/// InvalidParameterError naming `curve_name` and the segment if the tangents do not form a
/// C-shaped corner (the parameters ask for a curve that doubles back).
QuinticBezierSegment makeCornerSegment(const char* curve_name, int segment_index,
                                       const CurveKnot& start, const CurveKnot& end, double corner);

/// Segments through consecutive knots: segment k joins knots[k] and knots[k+1] with corners[k].
std::vector<QuinticBezierSegment> makeCornerChain(const char* curve_name,
                                                  const std::vector<CurveKnot>& knots,
                                                  const std::vector<double>& corners);

/// The curve through `knots` (segment k from knots[k] to knots[k+1] with corners[k]), continued
/// beyond the first and last knot along their slopes.
SegmentedQuinticBezierCurve makeCornerCurve(const char* curve_name,
                                            const std::vector<CurveKnot>& knots,
                                            const std::vector<double>& corners, bool with_integral);

} // namespace musclesim::detail
