// Reading only regular files of bounded size, and checking output paths before any work.
#include "src/core/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "src/core/input_error.h"
#include "src/core/quoted_value.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;

namespace fs = std::filesystem;
using testing::TempDir;

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(ReadFileOrThrow, ReadsARegularFile) {
  TempDir dir;
  Write(dir.path("a.yaml"), "seed: 1\n");
  EXPECT_EQ(ReadFileOrThrow(dir.path("a.yaml"), "config file"), "seed: 1\n");
  EXPECT_EQ(InputErrorOf([&] { ReadFileOrThrow(dir.path("none.yaml"), "config file"); }),
            dir.path("none.yaml") + ": cannot read config file (No such file or directory)");
}

TEST(ReadFileOrThrow, RefusesAFolder) {
  // was read as an empty file ("scenario: is required")
  TempDir dir;
  EXPECT_EQ(InputErrorOf([&] { ReadFileOrThrow(dir.path(), "config file"); }),
            dir.path() + ": cannot read config file: it is a folder, not a regular file");
}

TEST(ReadFileOrThrow, RefusesAFifoWithoutWaiting) {
  // was a hang: nobody writes into the FIFO
  TempDir dir;
  const std::string fifo = dir.path("pipe.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(InputErrorOf([&] { ReadFileOrThrow(fifo, "config file"); }),
            fifo + ": cannot read config file: it is a FIFO (named pipe), not a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(ReadFileOrThrow, RefusesADeviceAndALinkToOne) {
  // /dev/zero was read until memory ran out
  EXPECT_EQ(InputErrorOf([] { ReadFileOrThrow("/dev/zero", "MJCF model", kMaxModelFileBytes); }),
            "/dev/zero: cannot read MJCF model: it is a character device, not a regular file");
  TempDir dir;
  fs::create_symlink("/dev/zero", dir.path("model.xml"));
  EXPECT_EQ(InputErrorOf([&] { RequireRegularFile(dir.path("model.xml"), "MJCF model", 1 << 20); }),
            dir.path("model.xml") +
                ": cannot read MJCF model: it is a character device, not a regular file");
}

TEST(ReadFileOrThrow, RefusesAFileOverTheLimit) {
  TempDir dir;
  Write(dir.path("big.txt"), std::string((1 << 20) + 1, 'x'));
  EXPECT_EQ(InputErrorOf([&] { ReadFileOrThrow(dir.path("big.txt"), "genome file", 1 << 20); }),
            dir.path("big.txt") +
                ": cannot read genome file: it holds 1048577 bytes, over the "
                "size limit of 1 MiB (1048576 bytes)");
  EXPECT_EQ(ReadFileOrThrow(dir.path("big.txt"), "genome file", 2 << 20).size(), (1u << 20) + 1);
  EXPECT_EQ(kMaxYamlFileBytes, 16u << 20);
}

TEST(RequireFolderPath, AcceptsAFolderOrOneToCreate) {
  TempDir dir;
  EXPECT_NO_THROW(RequireFolderPath(dir.path(), "--out"));
  EXPECT_NO_THROW(RequireFolderPath(dir.path("new/run/"), "--out"));
  fs::create_directory(dir.path("real"));
  fs::create_directory_symlink(dir.path("real"), dir.path("link"));
  EXPECT_NO_THROW(RequireFolderPath(dir.path("link/run"), "--out"));
  EXPECT_FALSE(fs::exists(dir.path("new"))) << "a check creates nothing";
}

TEST(RequireFolderPath, RefusesAFileOnTheWay) {
  TempDir dir;
  Write(dir.path("somefile"), "x");
  EXPECT_EQ(InputErrorOf([&] { RequireFolderPath(dir.path("somefile/run"), "--out"); }),
            "--out " + dir.path("somefile/run") + ": " + dir.path("somefile") +
                " is a regular file, not a folder");
  EXPECT_EQ(InputErrorOf([&] { RequireFolderPath(dir.path("somefile"), "--out"); }),
            "--out " + dir.path("somefile") + ": it is a regular file, not a folder");
}

TEST(RequireFolderPath, RefusesADanglingLink) {
  TempDir dir;
  fs::create_symlink(dir.path("gone"), dir.path("dangling"));
  const std::string expected_link = dir.path("gone");
  EXPECT_EQ(InputErrorOf([&] { RequireFolderPath(dir.path("dangling"), "--out"); }),
            "--out " + dir.path("dangling") + ": it is a symbolic link to '" + expected_link +
                "', which does not exist (No such file or directory)");
  EXPECT_EQ(InputErrorOf([&] { RequireFolderPath(dir.path("dangling/run"), "--out"); }),
            "--out " + dir.path("dangling/run") + ": " + dir.path("dangling") +
                " is a symbolic link to '" + expected_link +
                "', which does not exist (No such file or directory)");
  EXPECT_EQ(InputErrorOf([] { RequireFolderPath("", "--out"); }),
            "--out: the path is empty; give a folder");
}

TEST(RequireOutputFilePath, RefusesAFolderOrAMissingFolder) {
  TempDir dir;
  EXPECT_NO_THROW(RequireOutputFilePath(dir.path("trace.csv"), "--trace"));
  EXPECT_EQ(InputErrorOf([&] { RequireOutputFilePath(dir.path(), "-o"); }),
            "-o " + dir.path() + ": it is a folder, not a regular file");
  EXPECT_EQ(InputErrorOf([&] { RequireOutputFilePath(dir.path("no/such/a.mp4"), "-o"); }),
            "-o " + dir.path("no/such/a.mp4") + ": cannot write it: folder " + dir.path("no/such") +
                " does not exist (No such file or directory)");
  Write(dir.path("file"), "x");
  EXPECT_EQ(InputErrorOf([&] { RequireOutputFilePath(dir.path("file/a.csv"), "--out"); }),
            "--out " + dir.path("file/a.csv") + ": cannot write it: " + dir.path("file") +
                " is a regular file, not a folder");
  EXPECT_EQ(InputErrorOf([] { RequireOutputFilePath("", "-o"); }),
            "-o: the path is empty; give a file");
}

TEST(QuotedValue, CutsLongTextAndLineBreaks) {
  EXPECT_EQ(QuotedValue("many"), "'many'");
  EXPECT_EQ(QuotedValue(std::string(5000000, 'x')), "'" + std::string(80, 'x') + "...'");
  EXPECT_EQ(QuotedValue("a\nb\tc"), "'a?b?c'");
  // never inside a multi-byte character: 79 ASCII bytes, then a 2-byte 'é'
  EXPECT_EQ(CappedText(std::string(79, 'a') + "\xc3\xa9" + "zzz"), std::string(79, 'a') + "...");
}

}  // namespace
}  // namespace swarmsense
