#pragma once
/** @file
OpenSim's ControlLinear, the control a ControlSetController builds from each column of a `.sto`
controls file (docs/EXCITATIONS.md, Controls files): nodes (t_i, v_i) with strictly increasing t,
- linear (use_steps false, the default): v_i + ((v_{i+1} − v_i)/(t_{i+1} − t_i)) (t − t_i) between
  nodes, and with `extrapolate` (the default) the line through the first two / last two nodes
  beyond them, even at the last node itself (so there the value can differ from v_{n-1} by an ulp,
  as in OpenSim); without `extrapolate`, the end values;
- steps: v_{i+1} on (t_i, t_{i+1}], v_i exactly at t_i (CMC's convention): the value of the right
  node, unlike PiecewiseConstantFunction's left one.
*/

#include "musclesim/physics/Excitation.h"

#include <vector>

namespace musclesim {

class ControlLinear final : public ExcitationSource {
public:
    struct Options {
        bool use_steps = false;  ///< OpenSim's use_steps
        bool extrapolate = true; ///< OpenSim's extrapolate
    };
    /// At least one node (two for linear extrapolation); t [s] strictly increasing, v finite.
    /// Throws InvalidParameterError naming t or value.
    ControlLinear(std::vector<double> t, std::vector<double> value, Options options);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    std::vector<double> getDiscontinuityTimes() const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<ControlLinear>(*this);
    }
    std::string describe() const override;

private:
    /// The line through nodes k and k+1, at t.
    double calcLine(std::size_t k, double t) const;
    /// Index of the last node at or before t; -1 before the first.
    long findNode(double t) const;

    std::vector<double> m_t, m_v;
    Options m_options;
};

} // namespace musclesim
