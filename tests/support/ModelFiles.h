#pragma once
// The model files the repository holds, for tests that must cover every one: the models musclesim
// ships (models/) and those it compares with OpenSim (data/).

#include "support/CsvTable.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace musclesim::test {

/// Every .osim file below `folder`, sorted.
inline std::vector<std::string> modelFilesBelow(const std::string& folder) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
        if (entry.path().extension() == ".osim") {
            files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// Every .osim file in models/ and below data/.
inline std::vector<std::string> everyModelFile() {
    std::vector<std::string> files = modelFilesBelow(modelPath(""));
    const std::vector<std::string> data = modelFilesBelow(dataPath(""));
    files.insert(files.end(), data.begin(), data.end());
    return files;
}

} // namespace musclesim::test
