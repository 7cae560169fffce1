#include "ReflexLawForms.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"

#include <array>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace musclesim::io::detail {

namespace {

/// A number chosen by one of two words (stretch=increasing: +1, decreasing: −1).
template <class P> struct Choice {
    double P::*field;
    std::array<std::pair<const char*, double>, 2> words;
};

/// One key of a law's form. Its default is the value a default-constructed Parameters holds.
template <class P> struct LawKey {
    const char* key;
    std::variant<double P::*, bool P::*, std::string P::*, Choice<P>> field;
    const char* meaning = ""; ///< its unit and what it is, for the help
    /// What the field holds for the key's value (threshold_deg into radians); null: the value.
    /// Only a required key may convert, so no default needs converting back.
    double (*convert)(double) = nullptr;
    bool required = false;
};

double radiansOf(double degrees) {
    return degrees * M_PI / 180.0;
}

using Toy = ToyReflexLaw::Parameters;
using Tsrt = StretchThresholdLaw::Parameters;
using Scone = MuscleReflexLaw::Parameters;
using Falisse = ForceFeedbackLaw::Parameters;
using Spindle = SpindleTendonOrganLaw::Parameters;

template <class Law> struct Form;

template <> struct Form<ToyReflexLaw> {
    static constexpr const char* name = "toy";
    static constexpr const char* summary =
        "OpenSim's ToyReflexController, u = gain*max(0, dL/dt)/(l_o*v_max)";
    static std::vector<LawKey<Toy>> keys() {
        return {{"gain", &Toy::gain, "per l_o*v_max of lengthening speed"}};
    }
};

template <> struct Form<StretchThresholdLaw> {
    static constexpr const char* name = "tsrt";
    static constexpr const char* summary =
        "Feldman and Levin's tonic stretch reflex threshold, u = gain*max(0, s(q - threshold) + "
        "mu*s*dq/dt)";
    static std::vector<LawKey<Tsrt>> keys() {
        return {{"threshold_deg", &Tsrt::threshold_rad,
                 "[deg] the joint angle where a slow stretch starts it", &radiansOf, true},
                {"stretch",
                 Choice<Tsrt>{&Tsrt::stretch_sign, {{{"increasing", 1.0}, {"decreasing", -1.0}}}},
                 "the way of the coordinate that stretches the muscle (an elbow flexor: "
                 "decreasing)",
                 nullptr, true},
                {"mu_s", &Tsrt::velocity_sensitivity_s, "[s] the speed sensitivity"},
                {"gain_per_rad", &Tsrt::gain, "[per rad]"},
                {"coordinate", &Tsrt::coordinate,
                 "the coordinate it reads (default: the model's one unlocked)"}};
    }
};

template <> struct Form<MuscleReflexLaw> {
    static constexpr const char* name = "muscle";
    static constexpr const char* summary =
        "SCONE's MuscleReflex, u = C0 + KL*P(L - L0) + KV*P(V - V0) + KF*P(F - F0) with L, V, F "
        "the fiber length / l_o, its lengthening speed / l_o [1/s] and the tendon force / F_o, "
        "P(z) = z where allow_neg is true, else max(0, z)";
    static std::vector<LawKey<Scone>> keys() {
        return {{"C0", &Scone::C0},
                {"KL", &Scone::KL},
                {"L0", &Scone::L0},
                {"allow_neg_L", &Scone::allow_neg_L},
                {"KV", &Scone::KV},
                {"V0", &Scone::V0},
                {"allow_neg_V", &Scone::allow_neg_V},
                {"KF", &Scone::KF},
                {"F0", &Scone::F0},
                {"allow_neg_F", &Scone::allow_neg_F}};
    }
};

template <> struct Form<ForceFeedbackLaw> {
    static constexpr const char* name = "falisse";
    static constexpr const char* summary =
        "Falisse et al. 2018's force and force-rate feedback with a tanh switch (use lag_ms=30 as "
        "they do)";
    static std::vector<LawKey<Falisse>> keys() {
        return {{"force_gain", &Falisse::force_gain},
                {"force_threshold", &Falisse::force_threshold, "[F_o]"},
                {"rate_gain", &Falisse::rate_gain, "[per F_o/s]"},
                {"rate_threshold_per_s", &Falisse::rate_threshold_per_s, "[F_o/s]"},
                {"sharpness", &Falisse::switch_sharpness, "of the tanh switch"}};
    }
};

template <> struct Form<SpindleTendonOrganLaw> {
    static constexpr const char* name = "spindle";
    static constexpr const char* summary =
        "a spindle with tendon-organ inhibition, our Hidler-Schmit-like reconstruction, "
        "u = clamp01(velocity_gain*max(0, v)^exponent + length_gain*max(0, l - length_threshold) "
        "- force_gain*max(0, F - force_threshold)), v the fiber's lengthening speed / "
        "(l_o*v_max), l / l_o, F / F_o";
    static std::vector<LawKey<Spindle>> keys() {
        return {{"velocity_gain", &Spindle::velocity_gain},
                {"exponent", &Spindle::velocity_exponent},
                {"length_gain", &Spindle::length_gain},
                {"length_threshold", &Spindle::length_threshold, "[l_o]"},
                {"force_gain", &Spindle::force_gain},
                {"force_threshold", &Spindle::force_threshold, "[F_o]"}};
    }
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

/// Reads one key into `p`.
template <class P> void readKey(const LawKey<P>& k, KeyValues& keys, P& p) {
    if (const auto* choice = std::get_if<Choice<P>>(&k.field)) {
        const auto word = keys.text(k.key);
        if (!word && !k.required) {
            return;
        }
        std::string allowed;
        for (const auto& [text, value] : choice->words) {
            if (word && *word == text) {
                p.*(choice->field) = value;
                return;
            }
            allowed += (allowed.empty() ? "" : " or ") + std::string(k.key) + "=" + text;
        }
        keys.fail(allowed + " is required: " + k.meaning);
    } else if (const auto* number = std::get_if<double P::*>(&k.field)) {
        double& field = p.*(*number);
        const double value =
            keys.number(k.key, k.required ? std::nullopt : std::optional<double>(field));
        field = k.convert ? k.convert(value) : value;
    } else if (const auto* flag = std::get_if<bool P::*>(&k.field)) {
        p.*(*flag) = keys.flag(k.key, p.*(*flag));
    } else {
        const auto text = keys.text(k.key);
        if (text) {
            p.*std::get<std::string P::*>(k.field) = *text;
        }
    }
}

template <class Law>
std::shared_ptr<const ReflexLaw> makeLaw(KeyValues& keys, const ModelSpec& spec) {
    typename Law::Parameters p;
    for (const auto& k : Form<Law>::keys()) {
        readKey(k, keys, p);
    }
    if constexpr (std::is_same_v<Law, StretchThresholdLaw>) {
        if (p.coordinate.empty()) {
            p.coordinate = onlyUnlockedCoordinate(spec, keys);
        }
    }
    return std::make_shared<Law>(p);
}

/// "key=default [meaning]" for one key.
template <class P> std::string describeKey(const LawKey<P>& k) {
    static const P defaults{};
    std::string text = k.key;
    text += "=";
    if (const auto* choice = std::get_if<Choice<P>>(&k.field)) {
        for (std::size_t i = 0; i < choice->words.size(); ++i) {
            text += (i ? "|" : "") + std::string(choice->words[i].first);
        }
    } else if (k.required) {
        // no default to show
    } else if (const auto* number = std::get_if<double P::*>(&k.field)) {
        text += formatNumber(defaults.*(*number));
    } else if (const auto* flag = std::get_if<bool P::*>(&k.field)) {
        text += (defaults.*(*flag)) ? "true" : "false";
    }
    if (k.required) {
        text += " (required)";
    }
    if (*k.meaning) {
        text += std::string(" ") + k.meaning;
    }
    return text;
}

template <class Law> std::string describeForm() {
    std::string keys;
    for (const auto& k : Form<Law>::keys()) {
        keys += (keys.empty() ? "" : ", ") + describeKey(k);
    }
    return std::string(Form<Law>::name) + " (" + Form<Law>::summary + "; keys: " + keys + ")";
}

template <class... Laws> struct LawList {
    static std::shared_ptr<const ReflexLaw> make(const std::string& law, KeyValues& keys,
                                                 const ModelSpec& spec) {
        std::shared_ptr<const ReflexLaw> made;
        ((law == Form<Laws>::name ? (made = makeLaw<Laws>(keys, spec), true) : false) || ...);
        if (!made) {
            std::string names;
            ((names += (names.empty() ? "" : ", ") + std::string(Form<Laws>::name)), ...);
            keys.fail("unknown reflex law '" + law + "' (allowed: " + names + ")");
        }
        return made;
    }
    static std::string describe() {
        std::string text;
        ((text += (text.empty() ? "" : "; ") + describeForm<Laws>()), ...);
        return text;
    }
};

using Laws = LawList<ToyReflexLaw, StretchThresholdLaw, MuscleReflexLaw, ForceFeedbackLaw,
                     SpindleTendonOrganLaw>;

} // namespace

std::shared_ptr<const ReflexLaw> makeLawFromKeys(const std::string& law, KeyValues& keys,
                                                 const ModelSpec& spec) {
    try {
        return Laws::make(law, keys, spec);
    } catch (const InvalidParameterError& e) {
        keys.fail(e.what());
    }
}

std::string describeLawForms() {
    return Laws::describe();
}

} // namespace musclesim::io::detail
