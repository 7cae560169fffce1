#include "musclesim/simulation/Trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace musclesim {

Trajectory::Trajectory(std::vector<std::string> column_names,
                       std::vector<std::string> opensim_labels)
    : m_names(std::move(column_names)), m_labels(std::move(opensim_labels)) {
    if (m_labels.empty()) {
        m_labels = m_names;
    }
    if (m_labels.size() != m_names.size()) {
        throw std::invalid_argument("trajectory: " + std::to_string(m_names.size()) +
                                    " names but " + std::to_string(m_labels.size()) + " labels");
    }
}

std::size_t Trajectory::findColumn(const std::string& name) const {
    const auto it = std::find(m_names.begin(), m_names.end(), name);
    if (it == m_names.end()) {
        throw std::out_of_range("trajectory has no column '" + name + "'");
    }
    return static_cast<std::size_t>(it - m_names.begin());
}

std::vector<double> Trajectory::getColumn(const std::string& name) const {
    const std::size_t c = findColumn(name);
    std::vector<double> column(getNumRows());
    for (std::size_t r = 0; r < column.size(); ++r) {
        column[r] = get(r, c);
    }
    return column;
}

void Trajectory::appendRow(const std::vector<double>& row) {
    if (row.size() != m_names.size()) {
        throw std::invalid_argument("trajectory row has " + std::to_string(row.size()) +
                                    " values for " + std::to_string(m_names.size()) + " columns");
    }
    m_values.insert(m_values.end(), row.begin(), row.end());
}

} // namespace musclesim
