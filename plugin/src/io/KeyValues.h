#pragma once
// A form's KEY=VALUE pairs (`--reflex tsrt:threshold_deg=60,mu_s=0.25`, a MusclesimReflex's
// parameters): each key once, taken out as it is read; any left over is an error naming the
// allowed ones. Internal to the io library.

#include <map>
#include <optional>
#include <set>
#include <string>

namespace musclesim::io::detail {

class KeyValues {
public:
    /// Splits "KEY=VALUE,KEY=VALUE"; messages start with "<context>: ".
    KeyValues(const std::string& body, std::string context);

    /// The value of `key`, taken out (nullopt if absent); `key` becomes an allowed one.
    std::optional<std::string> text(const std::string& key);
    /// A finite number; absent: `default_value`, or an error if there is none (a required key).
    double number(const std::string& key, std::optional<double> default_value);
    /// "true" or "false"; absent: `default_value`.
    bool flag(const std::string& key, bool default_value);
    /// Throws naming the first key no reader asked for, and the allowed ones.
    void finish() const;
    [[noreturn]] void fail(const std::string& message) const;

private:
    std::string m_context;
    std::map<std::string, std::string> m_values;
    std::set<std::string> m_allowed;
};

} // namespace musclesim::io::detail
