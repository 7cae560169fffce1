#pragma once
/** @file
A function of one argument (an ExcitationSource read with the joint's coordinate q for t) as the
Simbody Function a MobilizedBody::FunctionBased takes for one axis of a CustomJoint's
SpatialTransform: of the mobilizer's coordinate, or of none (its value at 0 throughout, as OpenSim
makes an axis that lists no coordinate). Derivatives up to the second, which the mobilizer's
velocity map and its derivative need.
*/

#include "musclesim/physics/Excitation.h"

#include <Simbody.h>

#include <memory>

namespace musclesim {

class JointFunction final : public SimTK::Function {
public:
    /// `function` non-null; of_coordinate false: a constant (0 arguments).
    JointFunction(std::shared_ptr<const ExcitationSource> function, bool of_coordinate);

    double calcValue(const SimTK::Vector& x) const override;
    double calcDerivative(const SimTK::Array_<int>& components,
                          const SimTK::Vector& x) const override;
    int getArgumentSize() const override { return m_of_coordinate ? 1 : 0; }
    int getMaxDerivativeOrder() const override { return 2; }
    JointFunction* clone() const override { return new JointFunction(*this); }

private:
    std::shared_ptr<const ExcitationSource> m_function; // immutable, so copies may share it
    bool m_of_coordinate;
    double m_constant; // the value at 0, for a function of no coordinate
};

} // namespace musclesim
