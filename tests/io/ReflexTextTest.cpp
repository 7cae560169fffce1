// The --reflex forms: the help text lists, for every law, exactly the keys the parser takes with
// the defaults it applies (both come from one table, and this holds them to each other).

#include "musclesim/io/ReflexText.h"
#include "musclesim/model/ArmModels.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::io {
namespace {

using ::testing::HasSubstr;

struct HelpKey {
    std::string key, value;
};

/// The keys the help lists for `law` ("gain=1", "stretch=increasing|decreasing (required)", ...).
/// Each law reads "LAW (summary; keys: KEY=DEFAULT meaning, ...)", followed by "; " and the next
/// law or by ". " and the keys every law takes.
std::vector<HelpKey> helpKeysOf(const std::string& law) {
    const std::string& help = reflexTextHelp();
    const std::size_t at = help.find(" " + law + " (");
    const std::size_t start = at == std::string::npos ? at : help.find("; keys: ", at);
    if (start == std::string::npos) {
        ADD_FAILURE() << law << " is not in the help: " << help;
        return {};
    }
    const std::size_t end = std::min(help.find("); ", start), help.find("). ", start));
    const std::string keys = help.substr(start + 8, end - start - 8);
    std::vector<HelpKey> found;
    const std::regex item(R"((?:^|, )(\w+)=([^ ,]*))");
    for (auto it = std::sregex_iterator(keys.begin(), keys.end(), item);
         it != std::sregex_iterator(); ++it) {
        found.push_back({(*it)[1], (*it)[2]});
    }
    return found;
}

TEST(ReflexText, TheHelpStatesTheDefaultsTheParserApplies) {
    const ModelSpec arm = makeArmModel(studyArmParameters());
    // The required keys of tsrt need a value; every other key is given as the help's default.
    for (const std::string law : {"toy", "tsrt", "muscle", "falisse", "spindle"}) {
        std::string given, required;
        for (const HelpKey& k : helpKeysOf(law)) {
            std::string value = k.value;
            if (k.key == "threshold_deg") {
                value = "60";
            } else if (k.key == "stretch") {
                value = "decreasing";
            } else if (k.key == "coordinate") {
                value = arm.joints.back().coordinate_name;
            } else if (value.empty()) {
                ADD_FAILURE() << law << "." << k.key << " has no default in the help";
                continue;
            }
            given += (given.empty() ? "" : ",") + k.key + "=" + value;
            if (k.key == "threshold_deg" || k.key == "stretch") {
                required += (required.empty() ? "" : ",") + k.key + "=" + value;
            }
        }
        ASSERT_FALSE(given.empty()) << law;
        // Every listed key is accepted, and giving each its listed default makes the same law as
        // giving none.
        const auto explicit_law = makeReflexLaw(law, given, arm, "test");
        const auto default_law = makeReflexLaw(law, required, arm, "test");
        EXPECT_EQ(explicit_law->describe(), default_law->describe()) << law << ": " << given;
    }
}

TEST(ReflexText, AKeyTheHelpDoesNotListIsRefusedNamingTheAllowedOnes) {
    const ModelSpec arm = makeArmModel(studyArmParameters());
    try {
        makeReflexLaw("falisse", "force_gain=1,gain=2", arm, "--reflex falisse");
        FAIL() << "accepted an unknown key";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("--reflex falisse: unknown key 'gain'"));
        for (const HelpKey& k : helpKeysOf("falisse")) {
            EXPECT_THAT(e.what(), HasSubstr(k.key));
        }
    }
}

} // namespace
} // namespace musclesim::io
