#pragma once
// The Python module's Model: a model file and the settings applied to it, as `musclesim run`
// reads them (the same --set names, values and messages).

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ModelSpec.h"

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

namespace musclesim::python {

namespace py = pybind11;

/// A model file and the settings applied to it, re-read on every change so a bad setting fails
/// where it is made, with the reader's message.
class Model {
public:
    explicit Model(std::string path);

    /// Applies `name=value` as --set does; on a bad setting throws and keeps the model as it was.
    void set(const std::string& name, const py::object& value);
    /// The value `musclesim model` lists for `name`, typed: a float, a bool, a str, a list of
    /// floats (a vector), or None (a curve property derived from the curve's others).
    py::object get(const std::string& name) const;
    std::string listing() const;
    /// The settings made so far, as a sweep run's (--set name, value) pairs.
    std::vector<std::pair<std::string, std::string>> settingPairs() const;
    const std::string& path() const { return m_path; }
    const ModelSpec& spec() const { return m_spec; }

private:
    std::string m_path;
    std::vector<io::PropertySetting> m_settings;
    ModelSpec m_spec;
};

} // namespace musclesim::python
