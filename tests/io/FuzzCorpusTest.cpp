// Replays the fuzzer's corpus (fuzz/corpus, plus the seeds: models/ and data/osim/) through the
// .osim reader in every build: each input reads, or is refused with an OsimError — no other
// exception, no crash. Inputs the fuzzer finds interesting are added to fuzz/corpus.

#include "support/CsvTable.h"

#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace musclesim {
namespace {

TEST(FuzzCorpus, EveryInputReadsOrIsRefusedCleanly) {
    int files = 0, read = 0;
    for (const std::string& folder : {std::string(MUSCLESIM_SOURCE_DIR) + "/fuzz/corpus",
                                      std::string(MUSCLESIM_MODELS_DIR), test::dataPath("osim")}) {
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (!entry.is_regular_file()) {
                continue;
            }
            ++files;
            try {
                io::readOsimFile(entry.path().string());
                ++read;
            } catch (const io::OsimError&) {
                // refused with a message
            } catch (const std::exception& e) {
                ADD_FAILURE() << entry.path() << ": unexpected exception: " << e.what();
            }
        }
    }
    EXPECT_GE(files, 7);
    EXPECT_GE(read, 6); // the seeds themselves are valid models
}

} // namespace
} // namespace musclesim
