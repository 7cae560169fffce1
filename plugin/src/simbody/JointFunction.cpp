#include "musclesim/simbody/JointFunction.h"

#include <stdexcept>

namespace musclesim {

JointFunction::JointFunction(std::shared_ptr<const ExcitationSource> function, bool of_coordinate)
    : m_function(std::move(function)), m_of_coordinate(of_coordinate) {
    if (!m_function) {
        throw std::invalid_argument("JointFunction: no function");
    }
    m_constant = m_function->calcValue(0.0);
}

double JointFunction::calcValue(const SimTK::Vector& x) const {
    return m_of_coordinate ? m_function->calcValue(x[0]) : m_constant;
}

double JointFunction::calcDerivative(const SimTK::Array_<int>& components,
                                     const SimTK::Vector& x) const {
    if (!m_of_coordinate) {
        return 0.0;
    }
    // Every component is the one argument: the order is how many there are.
    switch (components.size()) {
    case 1:
        return m_function->calcDerivative(x[0]);
    case 2:
        return m_function->calcSecondDerivative(x[0]);
    default:
        return 0.0; // not asked for: getMaxDerivativeOrder is 2
    }
}

} // namespace musclesim
