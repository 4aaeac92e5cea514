// Shared test helpers: paths, temporary folders, and a fixture that fails on MuJoCo warnings.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "src/physics/mujoco_runtime.h"

namespace swarmsense::testing {

// Absolute path of a file in the source tree, e.g. SourcePath("configs/foraging/dynamic.yaml").
inline std::string SourcePath(const std::string& relative) {
  return std::string(SWARMSENSE_SOURCE_DIR) + "/" + relative;
}

// A fresh, empty temporary folder unique to the current test; removed at destruction.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("swarmsense_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string path(const std::string& child = "") const {
    return child.empty() ? path_.string() : (path_ / child).string();
  }

 private:
  std::filesystem::path path_;
};

// Fails the test if `d` has counted any MuJoCo warning.
inline void ExpectNoMujocoWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i)
    EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning " << i << " was raised";
}

}  // namespace swarmsense::testing
