// Every input file is read through io::readInputFile (a sweep's runs file too: SweepPlanTest),
// which refuses before opening it what is not a regular file: a pipe blocked the read of a sweep's
// runs file without end, a device as the model read until memory ran out.

#include "support/TempFolder.h"

#include "musclesim/io/InputFile.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Sto.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>

namespace musclesim {
namespace {

TEST(InputFile, APipeAFolderAndAMissingFileAreRefusedNamingTheFile) {
    const test::TempFolder folder("input");
    const std::string pipe = folder.file("pipe");
    ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
    EXPECT_THROW(
        {
            try {
                io::readInputFile(pipe, "runs file");
            } catch (const io::InputFileError& e) {
                EXPECT_EQ(std::string(e.what()),
                          pipe + ": not a regular file (a device or a pipe), so not the runs file");
                throw;
            }
        },
        io::InputFileError);
    EXPECT_THROW(io::readInputFile(folder.getPath().string(), "model file"), io::InputFileError);
    EXPECT_THROW(io::readInputFile(folder.file("missing.csv"), "table"), io::InputFileError);
    std::ofstream(folder.file("text.csv")) << "a,b\n1,2\n";
    EXPECT_EQ(io::readInputFile(folder.file("text.csv"), "table"), "a,b\n1,2\n");
}

TEST(InputFile, EveryReaderRefusesAPipeInsteadOfWaitingOnIt) {
    const test::TempFolder folder("input");
    const std::string pipe = folder.file("pipe");
    ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
    EXPECT_THROW(io::readSto(pipe), io::StoError);
    EXPECT_THROW(io::readOsimFile(pipe), io::OsimError);
    EXPECT_THROW(io::readOsimFileText(pipe), io::OsimError);
}

} // namespace
} // namespace musclesim
