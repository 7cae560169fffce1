#include "musclesim/io/ReflexText.h"

#include "KeyValues.h"
#include "ReflexLawForms.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"

#include <string>

namespace musclesim::io {

namespace {

using detail::KeyValues;

// The keys every law takes besides its own, and their defaults.
constexpr const char* kDelayKey = "delay_ms";
constexpr const char* kLagKey = "lag_ms";
constexpr const char* kNameKey = "name";
constexpr double kDefaultDelay_ms = 0.0;
constexpr double kDefaultLag_ms = 0.0;

} // namespace

void applyReflexText(ModelSpec& spec, const std::string& text, const std::string& where) {
    const std::string context = where + " " + text;
    const auto colon = text.find(':');
    const std::string head = text.substr(0, colon);
    const auto equals = head.find('=');
    const std::string muscle = equals == std::string::npos ? "" : head.substr(0, equals);
    const std::string law = equals == std::string::npos ? head : head.substr(equals + 1);
    KeyValues keys(colon == std::string::npos ? "" : text.substr(colon + 1), context);
    const std::shared_ptr<const ReflexLaw> made = detail::makeLawFromKeys(law, keys, spec);
    const auto name = keys.text(kNameKey);
    const double delay_ms = keys.number(kDelayKey, kDefaultDelay_ms);
    if (delay_ms < 0.0) {
        keys.fail(std::string(kDelayKey) + " = " + formatNumber(delay_ms) +
                  "; allowed: a delay >= 0 ms");
    }
    const double lag_ms = keys.number(kLagKey, kDefaultLag_ms);
    if (lag_ms < 0.0) {
        keys.fail(std::string(kLagKey) + " = " + formatNumber(lag_ms) +
                  "; allowed: a time constant >= 0 ms");
    }
    keys.finish();
    bool found = false;
    for (MuscleSpec& m : spec.muscles) {
        if (!muscle.empty() && m.name != muscle) {
            continue;
        }
        found = true;
        std::string reflex_name = name.value_or(law);
        if (!name) {
            int same = 0;
            for (const ReflexSpec& r : m.reflexes) {
                same += r.name.rfind(law, 0) == 0 ? 1 : 0;
            }
            reflex_name += same ? std::to_string(same + 1) : "";
        }
        m.reflexes.push_back({reflex_name, made, delay_ms / 1000.0, lag_ms / 1000.0});
    }
    if (!found) {
        std::string names;
        for (const MuscleSpec& m : spec.muscles) {
            names += (names.empty() ? "" : ", ") + m.name;
        }
        keys.fail("the model has no muscle '" + muscle + "' (its muscles: " + names + ")");
    }
}

std::shared_ptr<const ReflexLaw> makeReflexLaw(const std::string& law, const std::string& keys,
                                               const ModelSpec& spec, const std::string& context) {
    KeyValues values(keys, context);
    const std::shared_ptr<const ReflexLaw> made = detail::makeLawFromKeys(law, values, spec);
    values.finish();
    return made;
}

const std::string& reflexTextHelp() {
    static const std::string kHelp =
        "Add a reflex to the excitation, repeatable: [MUSCLE=]LAW:KEY=VALUE,... (without MUSCLE, "
        "every muscle's). LAW one of: " +
        detail::describeLawForms() + ". Each also " + kDelayKey + "=" +
        formatNumber(kDefaultDelay_ms) +
        " (a pure transmission delay of what it senses, e.g. 30), " + kLagKey + "=" +
        formatNumber(kDefaultLag_ms) + " (a first-order lag on its output, Falisse's 30) and " +
        kNameKey + "= (default: the law's, numbered if it repeats on a muscle)";
    return kHelp;
}

} // namespace musclesim::io
