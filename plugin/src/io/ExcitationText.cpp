#include "musclesim/io/ExcitationText.h"

#include "musclesim/physics/NumberText.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace musclesim::io {

std::shared_ptr<const ExcitationSource> parseExcitationText(const std::string& text,
                                                            const std::string& where) {
    const std::string form = "expected step:T0,T1,U0,U1 (OpenSim's StepFunction: transition start "
                             "and end times in s, start and end values) or constant:U";
    const auto colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    std::vector<double> values;
    if (colon != std::string::npos) {
        std::stringstream stream(text.substr(colon + 1));
        for (std::string field; std::getline(stream, field, ',');) {
            const std::optional<double> value = parseNumber(field);
            if (!value) {
                throw std::invalid_argument(where + " " + text + ": '" + field +
                                            "' is not a number; " + form);
            }
            values.push_back(*value);
        }
    }
    if (kind == "step" && values.size() == 4) {
        return std::make_shared<StepExcitation>(
            StepExcitation::Parameters{values[0], values[1], values[2], values[3]});
    }
    if (kind == "constant" && values.size() == 1) {
        return std::make_shared<ConstantExcitation>(values[0]);
    }
    throw std::invalid_argument(where + " " + text + ": " + form);
}

} // namespace musclesim::io
