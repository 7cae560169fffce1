#pragma once
/** @file
Trajectory: sampled outputs of a simulation, rows of doubles under named columns (row-major, SI
units, angles in rad). Each column has a short name (the .csv header, e.g. `elbow_angle`) and an
OpenSim label (the .sto header, e.g. `/jointset/elbow/elbow_coord_0/value`).
*/

#include <string>
#include <vector>

namespace musclesim {

class Trajectory {
public:
    /// Columns by short name; labels default to the names. Throws std::invalid_argument if the
    /// two lists differ in length.
    explicit Trajectory(std::vector<std::string> column_names = {},
                        std::vector<std::string> opensim_labels = {});

    const std::vector<std::string>& getColumnNames() const { return m_names; }
    const std::vector<std::string>& getOpenSimLabels() const { return m_labels; }
    std::size_t getNumColumns() const { return m_names.size(); }
    std::size_t getNumRows() const {
        return m_names.empty() ? 0 : m_values.size() / m_names.size();
    }
    /// Index of a column by short name; throws std::out_of_range naming it if absent.
    std::size_t findColumn(const std::string& name) const;
    double get(std::size_t row, std::size_t column) const {
        return m_values[row * m_names.size() + column];
    }
    std::vector<double> getColumn(const std::string& name) const;
    /// Every value, row after row (getNumRows() × getNumColumns()), for views without a copy.
    const std::vector<double>& getValues() const { return m_values; }
    /// Makes room for `rows` rows, so appending them allocates once (a run knows its count: each
    /// regrowth copies the table into memory the system must map afresh).
    void reserveRows(std::size_t rows) { m_values.reserve(rows * m_names.size()); }
    /// Appends one row; throws std::invalid_argument if its size is not the number of columns.
    void appendRow(const std::vector<double>& row);

private:
    std::vector<std::string> m_names;
    std::vector<std::string> m_labels;
    std::vector<double> m_values;
};

} // namespace musclesim
