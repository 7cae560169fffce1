#include "KeyValues.h"

#include "musclesim/base/NumberText.h"

#include <cmath>
#include <stdexcept>

namespace musclesim::io::detail {

KeyValues::KeyValues(const std::string& body, std::string context) : m_context(std::move(context)) {
    std::size_t start = 0;
    while (start < body.size()) {
        const auto comma = body.find(',', start);
        const std::string item = body.substr(start, comma - start);
        const auto equals = item.find('=');
        if (equals == std::string::npos || equals == 0) {
            fail("'" + item + "' is not KEY=VALUE");
        }
        const std::string key = item.substr(0, equals);
        if (!m_values.emplace(key, item.substr(equals + 1)).second) {
            fail("'" + key + "' is given twice");
        }
        if (comma == std::string::npos) {
            break;
        }
        start = comma + 1;
    }
}

std::optional<std::string> KeyValues::text(const std::string& key) {
    m_allowed.insert(key);
    const auto it = m_values.find(key);
    if (it == m_values.end()) {
        return std::nullopt;
    }
    std::string value = it->second;
    m_values.erase(it);
    return value;
}

double KeyValues::number(const std::string& key, std::optional<double> default_value) {
    const auto value = text(key);
    if (!value) {
        if (!default_value) {
            fail("'" + key + "' is required");
        }
        return *default_value;
    }
    const auto number = parseNumber(*value);
    if (!number || !std::isfinite(*number)) {
        fail(key + " = '" + *value + "' is not a finite number");
    }
    return *number;
}

bool KeyValues::flag(const std::string& key, bool default_value) {
    const auto value = text(key);
    if (!value) {
        return default_value;
    }
    if (*value != "true" && *value != "false") {
        fail(key + " = '" + *value + "'; allowed: true or false");
    }
    return *value == "true";
}

void KeyValues::finish() const {
    if (!m_values.empty()) {
        std::string allowed;
        for (const std::string& key : m_allowed) {
            allowed += (allowed.empty() ? "" : ", ") + key;
        }
        fail("unknown key '" + m_values.begin()->first + "' (allowed: " + allowed + ")");
    }
}

void KeyValues::fail(const std::string& message) const {
    throw std::invalid_argument(m_context + ": " + message);
}

} // namespace musclesim::io::detail
