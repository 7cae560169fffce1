#include "musclesim/io/ReflexText.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace musclesim::io {

namespace {

/// KEY=VALUE pairs of a form, each key once; keys are taken out as they are read and any left
/// over is an error naming the allowed ones.
class KeyValues {
public:
    KeyValues(const std::string& body, std::string context) : m_context(std::move(context)) {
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

    std::optional<std::string> text(const std::string& key) {
        m_allowed.insert(key);
        const auto it = m_values.find(key);
        if (it == m_values.end()) {
            return std::nullopt;
        }
        std::string value = it->second;
        m_values.erase(it);
        return value;
    }
    double number(const std::string& key, std::optional<double> default_value) {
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
    bool flag(const std::string& key, bool default_value) {
        const auto value = text(key);
        if (!value) {
            return default_value;
        }
        if (*value != "true" && *value != "false") {
            fail(key + " = '" + *value + "'; allowed: true or false");
        }
        return *value == "true";
    }
    /// Throws naming the first key no reader asked for.
    void finish() const {
        if (!m_values.empty()) {
            std::string allowed;
            for (const std::string& key : m_allowed) {
                allowed += (allowed.empty() ? "" : ", ") + key;
            }
            fail("unknown key '" + m_values.begin()->first + "' (allowed: " + allowed + ")");
        }
    }
    [[noreturn]] void fail(const std::string& message) const {
        throw std::invalid_argument(m_context + ": " + message);
    }

private:
    std::string m_context;
    std::map<std::string, std::string> m_values;
    std::set<std::string> m_allowed;
};

/// The coordinate a joint-reading law reads when none is named: the model's only unlocked one.
std::string onlyUnlockedCoordinate(const ModelSpec& spec, const KeyValues& keys) {
    std::string found;
    for (const PinJointSpec& joint : spec.joints) {
        if (!joint.locked) {
            if (!found.empty()) {
                keys.fail("the model has several unlocked coordinates; name one with coordinate=");
            }
            found = joint.coordinate_name;
        }
    }
    if (found.empty()) {
        keys.fail("the model has no unlocked coordinate to read");
    }
    return found;
}

std::shared_ptr<const ReflexLaw> makeLaw(const std::string& law, KeyValues& keys,
                                         const ModelSpec& spec) {
    if (law == "toy") {
        return std::make_shared<ToyReflexLaw>(keys.number("gain", 1.0));
    }
    if (law == "tsrt") {
        StretchThresholdLaw::Parameters p;
        p.threshold_rad = keys.number("threshold_deg", std::nullopt) * M_PI / 180.0;
        const auto stretch = keys.text("stretch");
        if (!stretch || (*stretch != "increasing" && *stretch != "decreasing")) {
            keys.fail("stretch=increasing or stretch=decreasing is required: the way of the "
                      "coordinate that stretches the muscle (an elbow flexor: decreasing)");
        }
        p.stretch_sign = *stretch == "increasing" ? 1.0 : -1.0;
        p.velocity_sensitivity_s = keys.number("mu_s", 0.0);
        p.gain = keys.number("gain_per_rad", 1.0);
        const auto coordinate = keys.text("coordinate");
        p.coordinate = coordinate ? *coordinate : onlyUnlockedCoordinate(spec, keys);
        return std::make_shared<StretchThresholdLaw>(p);
    }
    if (law == "muscle") {
        MuscleReflexLaw::Parameters p;
        p.C0 = keys.number("C0", p.C0);
        p.KL = keys.number("KL", p.KL);
        p.L0 = keys.number("L0", p.L0);
        p.allow_neg_L = keys.flag("allow_neg_L", p.allow_neg_L);
        p.KV = keys.number("KV", p.KV);
        p.V0 = keys.number("V0", p.V0);
        p.allow_neg_V = keys.flag("allow_neg_V", p.allow_neg_V);
        p.KF = keys.number("KF", p.KF);
        p.F0 = keys.number("F0", p.F0);
        p.allow_neg_F = keys.flag("allow_neg_F", p.allow_neg_F);
        return std::make_shared<MuscleReflexLaw>(p);
    }
    if (law == "falisse") {
        ForceFeedbackLaw::Parameters p;
        p.force_gain = keys.number("force_gain", p.force_gain);
        p.force_threshold = keys.number("force_threshold", p.force_threshold);
        p.rate_gain = keys.number("rate_gain", p.rate_gain);
        p.rate_threshold_per_s = keys.number("rate_threshold_per_s", p.rate_threshold_per_s);
        p.switch_sharpness = keys.number("sharpness", p.switch_sharpness);
        return std::make_shared<ForceFeedbackLaw>(p);
    }
    if (law == "spindle") {
        SpindleTendonOrganLaw::Parameters p;
        p.velocity_gain = keys.number("velocity_gain", p.velocity_gain);
        p.velocity_exponent = keys.number("exponent", p.velocity_exponent);
        p.length_gain = keys.number("length_gain", p.length_gain);
        p.length_threshold = keys.number("length_threshold", p.length_threshold);
        p.force_gain = keys.number("force_gain", p.force_gain);
        p.force_threshold = keys.number("force_threshold", p.force_threshold);
        return std::make_shared<SpindleTendonOrganLaw>(p);
    }
    keys.fail("unknown reflex law '" + law + "' (allowed: toy, tsrt, muscle, falisse, spindle)");
}

/// makeLaw, its parameter errors reported with the form's context.
std::shared_ptr<const ReflexLaw> makeLawNamingErrors(const std::string& law, KeyValues& keys,
                                                     const ModelSpec& spec) {
    try {
        return makeLaw(law, keys, spec);
    } catch (const InvalidParameterError& e) {
        keys.fail(e.what());
    }
}

} // namespace

void applyReflexText(ModelSpec& spec, const std::string& text, const std::string& where) {
    const std::string context = where + " " + text;
    const auto colon = text.find(':');
    const std::string head = text.substr(0, colon);
    const auto equals = head.find('=');
    const std::string muscle = equals == std::string::npos ? "" : head.substr(0, equals);
    const std::string law = equals == std::string::npos ? head : head.substr(equals + 1);
    KeyValues keys(colon == std::string::npos ? "" : text.substr(colon + 1), context);
    const std::shared_ptr<const ReflexLaw> made = makeLawNamingErrors(law, keys, spec);
    const auto name = keys.text("name");
    const double delay_ms = keys.number("delay_ms", 0.0);
    if (delay_ms < 0.0) {
        keys.fail("delay_ms = " + formatNumber(delay_ms) + "; allowed: a delay >= 0 ms");
    }
    const double lag_ms = keys.number("lag_ms", 0.0);
    if (lag_ms < 0.0) {
        keys.fail("lag_ms = " + formatNumber(lag_ms) + "; allowed: a time constant >= 0 ms");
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
    const std::shared_ptr<const ReflexLaw> made = makeLawNamingErrors(law, values, spec);
    values.finish();
    return made;
}

const char* reflexTextHelp() {
    return "Add a reflex to the excitation, repeatable: [MUSCLE=]LAW:KEY=VALUE,... (without "
           "MUSCLE, every muscle's). LAW one of: toy (OpenSim's ToyReflexController: gain=1, "
           "per l_o*v_max of lengthening speed); tsrt (Feldman and Levin's stretch threshold, "
           "u = gain*max(0, s(q - threshold) + mu*s*dq/dt): threshold_deg= the joint angle "
           "where a slow stretch starts it, stretch=increasing|decreasing the way of the "
           "coordinate that stretches the muscle (an elbow flexor: decreasing), mu_s=0, "
           "gain_per_rad=1, coordinate= (default: the one unlocked)); muscle (SCONE's "
           "MuscleReflex: C0=0, KL=0, L0=1, KV=0, V0=0, KF=0, F0=0, allow_neg_L=true, "
           "allow_neg_V=false, allow_neg_F=true; L, V, F normalized by l_o, l_o/s, F_o); falisse "
           "(Falisse 2018 force feedback: force_gain=0, force_threshold=0 [F_o], rate_gain=0 "
           "[per F_o/s], rate_threshold_per_s=0, sharpness=100 of the tanh switch); spindle "
           "(spindle with tendon-organ inhibition, our Hidler-Schmit-like reconstruction, "
           "u = clamp01(velocity_gain*max(0, v)^exponent + length_gain*max(0, l - "
           "length_threshold) - force_gain*max(0, F - force_threshold)), v the fiber's "
           "lengthening speed / (l_o*v_max), l / l_o, F / F_o: velocity_gain=0, exponent=0.5, "
           "length_gain=0, length_threshold=1, force_gain=0, force_threshold=0). Each also "
           "delay_ms=0 (a pure transmission delay of what it senses, e.g. 30), lag_ms=0 (a "
           "first-order lag on its output, Falisse's 30) and name= (default: the law's)";
}

} // namespace musclesim::io
