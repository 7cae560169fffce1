#pragma once
// A fresh folder under the system's temporary directory, unique to this process and test
// (mkdtemp), removed with everything in it when the object goes: concurrent test runs, even of
// two build trees, never share a file.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::test {

class TempFolder {
public:
    /// `stem` names what uses it ("musclesim_<stem>_XXXXXX").
    explicit TempFolder(const std::string& stem) {
        std::string pattern =
            (std::filesystem::temp_directory_path() / ("musclesim_" + stem + "_XXXXXX")).string();
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (!mkdtemp(buffer.data())) {
            throw std::runtime_error("cannot create a temporary folder like " + pattern);
        }
        m_path = buffer.data();
    }
    ~TempFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& getPath() const { return m_path; }
    /// The path of `name` inside the folder.
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

} // namespace musclesim::test
