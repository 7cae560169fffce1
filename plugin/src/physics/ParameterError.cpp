#include "musclesim/physics/ParameterError.h"

#include <array>
#include <charconv>

namespace musclesim {

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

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
