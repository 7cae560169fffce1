#include "Model.h"

#include "musclesim/io/ModelListing.h"

#include <pybind11/stl.h>

#include <stdexcept>
#include <type_traits>
#include <variant>

namespace musclesim::python {

Model::Model(std::string path) : m_path(std::move(path)) {
    m_spec = io::readOsimFile(m_path);
}

void Model::set(const std::string& name, const py::object& value) {
    std::string text = py::str(value);
    if (py::isinstance<py::bool_>(value)) {
        text = value.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        text.clear();
        for (const py::handle item : value) {
            text += (text.empty() ? "" : " ") + std::string(py::str(item));
        }
    }
    std::vector<io::PropertySetting> settings = m_settings;
    settings.push_back(io::parsePropertySetting(name + "=" + text));
    m_spec = io::readOsimFile(m_path, settings); // throws, naming the setting, if it is bad
    m_settings = std::move(settings);
}

py::object Model::get(const std::string& name) const {
    for (const io::ListedProperty& property : io::listModelPropertyValues(m_spec)) {
        if (property.name == name) {
            return std::visit(
                [](const auto& value) -> py::object {
                    using Value = std::decay_t<decltype(value)>;
                    if constexpr (std::is_same_v<Value, std::monostate>) {
                        return py::none();
                    } else {
                        return py::cast(value);
                    }
                },
                property.value);
        }
    }
    throw std::invalid_argument("model '" + m_spec.name + "' has no property '" + name +
                                "' (`musclesim model " + m_path + "` lists them all)");
}

std::string Model::listing() const {
    return io::listModelProperties(m_spec);
}

std::vector<std::pair<std::string, std::string>> Model::settingPairs() const {
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const io::PropertySetting& setting : m_settings) {
        const auto equals = setting.text.find('=');
        pairs.emplace_back(setting.text.substr(0, equals), setting.text.substr(equals + 1));
    }
    return pairs;
}

} // namespace musclesim::python
