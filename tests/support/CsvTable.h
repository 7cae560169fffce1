#pragma once
// A numeric CSV table with a header line, for reading reference data in tests.

#include <string>
#include <vector>

namespace musclesim::test {

class CsvTable {
public:
    /// Reads `path`; throws std::runtime_error naming the file and line on any malformed input.
    static CsvTable read(const std::string& path);

    const std::vector<std::string>& getColumnNames() const { return m_names; }
    std::size_t getNumRows() const { return m_rows.size(); }
    /// The column named `name`; throws std::out_of_range naming it if absent.
    std::vector<double> getColumn(const std::string& name) const;
    const std::vector<double>& getRow(std::size_t index) const { return m_rows.at(index); }

private:
    std::string m_path;
    std::vector<std::string> m_names;
    std::vector<std::vector<double>> m_rows;
};

/// Path of a file under the project's data/ folder.
std::string dataPath(const std::string& relative);
/// Path of a file under the project's models/ folder.
std::string modelPath(const std::string& relative);

} // namespace musclesim::test
