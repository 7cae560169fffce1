#include "musclesim/base/ParameterError.h"

namespace musclesim {

void throwInvalidParameter(const std::string& component, const std::string& parameter, double value,
                           const std::string& allowed) {
    throw InvalidParameterError(component + ": " + parameter + " = " + formatNumber(value) +
                                " is out of range; allowed: " + allowed);
}

void requireAllOrNone(
    const char* component,
    std::initializer_list<std::pair<const char*, const std::optional<double>*>> parameters) {
    std::string given;
    std::string missing;
    for (const auto& [name, value] : parameters) {
        std::string& list = value->has_value() ? given : missing;
        list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (!given.empty() && !missing.empty()) {
        throw InvalidParameterError(std::string(component) + ": " + given + " given but " +
                                    missing + " missing; give all of them or none (none derives " +
                                    "them from the strain parameters)");
    }
}

} // namespace musclesim
