#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include "CurveCorner.h"
#include "musclesim/base/ParameterError.h"

namespace musclesim {

namespace {
constexpr const char* kName = "TendonForceLengthCurve";

/// The optional trio as used: given, or derived as OpenSim derives it.
struct InUse {
    double stiffness_at_one_norm_force;
    double norm_force_at_toe_end;
    double curviness;
};

InUse resolve(const TendonForceLengthParameters& p) {
    requireAllOrNone(kName, {{"stiffness_at_one_norm_force", &p.stiffness_at_one_norm_force},
                             {"norm_force_at_toe_end", &p.norm_force_at_toe_end},
                             {"curviness", &p.curviness}});
    requireParameter(p.strain_at_one_norm_force > 0.0, kName, "strain_at_one_norm_force",
                     p.strain_at_one_norm_force, "strain_at_one_norm_force > 0");
    const double strain = p.strain_at_one_norm_force;
    const InUse in_use{p.stiffness_at_one_norm_force.value_or(1.375 / strain),
                       p.norm_force_at_toe_end.value_or(2.0 / 3.0), p.curviness.value_or(0.5)};
    requireParameter(in_use.stiffness_at_one_norm_force > 1.0 / strain, kName,
                     "stiffness_at_one_norm_force", in_use.stiffness_at_one_norm_force,
                     "stiffness_at_one_norm_force > 1 / strain_at_one_norm_force = " +
                         formatNumber(1.0 / strain));
    requireParameter(in_use.norm_force_at_toe_end > 0.0 && in_use.norm_force_at_toe_end < 1.0,
                     kName, "norm_force_at_toe_end", in_use.norm_force_at_toe_end,
                     "0 < norm_force_at_toe_end < 1");
    requireParameter(in_use.curviness >= 0.0 && in_use.curviness <= 1.0, kName, "curviness",
                     in_use.curviness, "0 <= curviness <= 1");
    return in_use;
}

SegmentedQuinticBezierCurve build(const TendonForceLengthParameters& p) {
    const InUse in_use = resolve(p);
    const double k_iso = in_use.stiffness_at_one_norm_force;
    const double f_toe = in_use.norm_force_at_toe_end;
    const double x_iso = 1.0 + p.strain_at_one_norm_force;
    const double x_toe = (f_toe - 1.0) / k_iso + x_iso;
    const double x_foot = 1.0 + (x_toe - 1.0) / 10.0;
    const double y_toe_mid = f_toe / 2.0;
    const double x_toe_mid = (y_toe_mid - 1.0) / k_iso + x_iso;
    const double s_toe_mid = y_toe_mid / (x_toe_mid - x_foot);
    const double x_toe_ctrl = x_foot + 0.5 * (x_toe_mid - x_foot);
    const double y_toe_ctrl = s_toe_mid * (x_toe_ctrl - x_foot);
    const double corner = detail::cornerParameterFromCurviness(in_use.curviness);
    return detail::makeCornerCurve(
        kName, {{1.0, 0.0, 0.0}, {x_toe_ctrl, y_toe_ctrl, s_toe_mid}, {x_toe, f_toe, k_iso}},
        {corner, corner}, true);
}
} // namespace

TendonForceLengthCurve::TendonForceLengthCurve()
    : TendonForceLengthCurve(TendonForceLengthParameters{}) {}

TendonForceLengthCurve::TendonForceLengthCurve(const TendonForceLengthParameters& parameters)
    : SegmentedQuinticBezierCurve(build(parameters)), m_parameters(parameters) {
    const InUse in_use = resolve(parameters);
    m_stiffness_at_one_norm_force = in_use.stiffness_at_one_norm_force;
    m_norm_force_at_toe_end = in_use.norm_force_at_toe_end;
    m_curviness = in_use.curviness;
}

} // namespace musclesim
