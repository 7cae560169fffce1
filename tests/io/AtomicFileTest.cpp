// Nothing lost: a file written through io::writeFileAtomically is either the old one or the
// whole new one, whatever happens while it is written — a writer that fails, a process killed
// in the middle of its write. The killed writer is a real child process stopped by SIGKILL after
// it has written half its content, so a writer that wrote in place would fail here.

#include "support/TempFolder.h"

#include "musclesim/io/AtomicFile.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace musclesim {
namespace {

namespace fs = std::filesystem;

std::string fileText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

/// The names in `folder` other than `keep`.
std::vector<std::string> othersIn(const fs::path& folder, const std::string& keep) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().filename() != keep) {
            names.push_back(entry.path().filename().string());
        }
    }
    return names;
}

TEST(AtomicFile, AWriterThatFailsLeavesTheOldFileAndNoTemporary) {
    const test::TempFolder folder("atomic");
    const std::string target = folder.file("table.csv");
    io::writeTextFileAtomically(target, "old content\n");
    EXPECT_THROW(io::writeFileAtomically(target,
                                         [](std::FILE* file) {
                                             std::fputs("new content, half", file);
                                             throw std::runtime_error("disk gone");
                                         }),
                 std::runtime_error);
    EXPECT_EQ(fileText(target), "old content\n");
    EXPECT_TRUE(othersIn(folder.getPath(), "table.csv").empty());
}

TEST(AtomicFile, AProcessKilledWhileWritingLeavesTheOldFileWhole) {
    const test::TempFolder folder("atomic");
    const std::string target = folder.file("table.csv");
    io::writeTextFileAtomically(target, "old content\n");
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) { // the writer: half its content out, then wait to be killed mid-write
        io::writeFileAtomically(target, [&](std::FILE* file) {
            std::fputs("new content, first half", file);
            std::fflush(file);
            const char byte = 'x';
            (void)!write(ready[1], &byte, 1);
            pause();
            std::fputs(" and the rest\n", file);
        });
        _exit(0);
    }
    char byte = 0;
    ASSERT_EQ(read(ready[0], &byte, 1), 1); // the child is inside its write
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    close(ready[0]);
    close(ready[1]);
    // The final name still holds the old file, whole; the half-written data is only in the
    // temporary file beside it.
    EXPECT_EQ(fileText(target), "old content\n");
    const std::vector<std::string> others = othersIn(folder.getPath(), "table.csv");
    ASSERT_EQ(others.size(), 1u);
    EXPECT_EQ(others[0].rfind("table.csv.partial-", 0), 0u) << others[0];
    EXPECT_EQ(fileText(folder.file(others[0])), "new content, first half");

    // The next write of the same file removes what the killed writer left, and leaves another
    // host's temporary file (it may still be writing, on a shared folder) and a live writer's.
    const std::string other_host = target + ".partial-otherhost-" + std::to_string(child);
    // "table.csv.partial-<host>-": this host's, and the pid of a process that runs (the test's
    // parent).
    const std::string this_host = folder.file(others[0].substr(0, others[0].rfind('-') + 1));
    const std::string live = this_host + std::to_string(getppid());
    std::ofstream(other_host) << "another host's";
    std::ofstream(live) << "a running writer's";
    io::writeTextFileAtomically(target, "newer content\n");
    EXPECT_EQ(fileText(target), "newer content\n");
    EXPECT_FALSE(fs::exists(folder.file(others[0])));
    EXPECT_TRUE(fs::exists(other_host));
    EXPECT_TRUE(fs::exists(live)) << live;
}

TEST(AtomicFile, AFinishedWriteReplacesTheFileAndLeavesNoTemporary) {
    const test::TempFolder folder("atomic");
    const std::string target = folder.file("table.csv");
    io::writeTextFileAtomically(target, "old content\n");
    io::writeTextFileAtomically(target, "new content\n");
    EXPECT_EQ(fileText(target), "new content\n");
    EXPECT_TRUE(othersIn(folder.getPath(), "table.csv").empty());
}

TEST(AtomicFile, WhatIsNotARegularFileIsNeverReplaced) {
    // The rename replaced a device node given as the output with a regular file (as root, even
    // /dev/null). A pipe and a folder stand for every kind of non-regular file here.
    const test::TempFolder folder("atomic");
    const std::string pipe = folder.file("pipe");
    ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
    fs::create_directory(folder.file("folder"));
    for (const std::string& target : {pipe, folder.file("folder")}) {
        try {
            io::writeTextFileAtomically(target, "content\n");
            FAIL() << target << " was replaced";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()),
                      "cannot write " + target +
                          ": not a regular file (a folder, a device or a pipe); an output "
                          "replaces only a file: give a file name");
        }
    }
    EXPECT_TRUE(fs::is_fifo(pipe));
    EXPECT_TRUE(fs::is_directory(folder.file("folder")));
    EXPECT_EQ(othersIn(folder.getPath(), "").size(), 2u); // no temporary left
}

TEST(AtomicFile, AMissingFolderIsRefusedBeforeAnythingRuns) {
    const test::TempFolder folder("atomic");
    try {
        io::requireOutputFolder(folder.file("no/such/out.csv"), "--out");
        FAIL() << "a missing folder was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "--out " + folder.file("no/such/out.csv") +
                                             ": the folder " + folder.file("no/such") +
                                             " does not exist; create it first");
    }
    EXPECT_NO_THROW(io::requireOutputFolder(folder.file("out.csv"), "--out"));
    EXPECT_NO_THROW(io::requireOutputFolder("out.csv", "--out")); // the working folder
}

} // namespace
} // namespace musclesim
