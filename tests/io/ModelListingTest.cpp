// The model listing (`musclesim model`, Python's Model.get): every number of every model file
// carries its unit, flags and text none, and the units are the quantities' own.

#include "support/ModelFiles.h"

#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <variant>

namespace musclesim {
namespace {

TEST(ModelListing, EveryNumberHasAUnitAndNothingElseDoes) {
    const std::vector<std::string> files = test::everyModelFile();
    ASSERT_GE(files.size(), 14u); // models/ (4) and data/ (osim, simulations_t2, reflex)
    for (const std::string& file : files) {
        for (const io::ListedProperty& p : io::listModelPropertyValues(io::readOsimFile(file))) {
            const bool number = std::holds_alternative<double>(p.value) ||
                                std::holds_alternative<std::vector<double>>(p.value) ||
                                std::holds_alternative<std::monostate>(p.value);
            EXPECT_EQ(p.unit.empty(), !number) << file << ": " << p.name << " [" << p.unit << "]";
        }
    }
}

TEST(ModelListing, UnitsAreTheQuantitiesOwn) {
    std::map<std::string, std::string> unit_of;
    for (const io::ListedProperty& p : io::listModelPropertyValues(
             io::readOsimFile(test::modelPath("flexor_extensor_arm.osim")))) {
        unit_of[p.name] = p.unit;
    }
    const std::map<std::string, std::string> expected = {
        {"model.gravity", "m/s^2"},
        {"radius.mass", "kg"},
        {"radius.inertia", "kg m^2"},
        {"elbow_coord_0.default_value", "rad"},
        {"elbow_coord_0.default_speed_value", "rad/s"},
        {"biceps.max_isometric_force", "N"},
        {"biceps.optimal_fiber_length", "m"},
        {"biceps.max_contraction_velocity", "l_opt/s"},
        {"biceps.activation_time_constant", "s"},
        {"biceps.pennation_angle_at_optimal", "rad"},
        {"biceps.ActiveForceLengthCurve.min_norm_active_fiber_length", "l_opt"},
        {"biceps.TendonForceLengthCurve.strain_at_one_norm_force", "l_s"},
        // OpenSim's CoordinateLimitForce takes degrees, not radians.
        {"elbow_range.upper_limit", "deg"},
        {"elbow_range.upper_stiffness", "N m/deg"},
        {"elbow_range.damping", "N m s/deg"},
    };
    for (const auto& [name, unit] : expected) {
        ASSERT_TRUE(unit_of.count(name)) << name << " is not listed";
        EXPECT_EQ(unit_of.at(name), unit) << name;
    }
}

/// The listed numbers of `model`, by name.
std::map<std::string, io::ListedValue> numbersOf(const ModelSpec& model) {
    std::map<std::string, io::ListedValue> numbers;
    for (const io::ListedProperty& p : io::listModelPropertyValues(model)) {
        if (std::holds_alternative<double>(p.value) ||
            std::holds_alternative<std::vector<double>>(p.value)) {
            numbers[p.name] = p.value;
        }
    }
    return numbers;
}

TEST(ModelListing, EveryListedNumberCanBeSetToItsListedValue) {
    // The listing names what --set takes: a listed number --set refuses (model.gravity, a
    // joint's parent_frame.translation were) is a listing a user cannot act on. Set to the
    // value listed, each leaves every number as it was.
    for (const std::string& file : test::everyModelFile()) {
        const ModelSpec model = io::readOsimFile(file);
        std::map<std::string, std::string> text_of;
        std::istringstream lines(io::listModelProperties(model));
        for (std::string line; std::getline(lines, line);) {
            const auto equals = line.find(" = ");
            const auto unit = line.find("  #");
            text_of[line.substr(0, equals)] = line.substr(equals + 3, unit - equals - 3);
        }
        const auto numbers = numbersOf(model);
        for (const auto& [name, value] : numbers) {
            const std::string setting = name + "=" + text_of.at(name);
            try {
                const ModelSpec set = io::readOsimFile(file, {io::parsePropertySetting(setting)});
                EXPECT_TRUE(numbersOf(set) == numbers) << file << ": " << setting;
            } catch (const std::exception& e) {
                ADD_FAILURE() << file << ": --set " << setting << " refused: " << e.what();
            }
        }
    }
}

} // namespace
} // namespace musclesim
