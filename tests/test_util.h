// Shared test helpers: paths, a scenario's configs, temporary and shared folders, the message of
// an InputError, and a check that fails on MuJoCo warnings.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense::testing {

// Absolute path of a file in the source tree, e.g. SourcePath("configs/foraging/dynamic.yaml").
inline std::string SourcePath(const std::string& relative) {
  return std::string(SWARMSENSE_SOURCE_DIR) + "/" + relative;
}

// The configs of scenario `name` (configs/<name>/*.yaml) relative to the source tree, sorted:
// {"configs/foraging/dynamic.yaml", "configs/foraging/fixed.yaml", ...}. The tests that run
// every scenario take them from here and the scenarios from scenarios/registry.h's table.
inline std::vector<std::string> ScenarioConfigs(const std::string& name) {
  std::vector<std::string> configs;
  const std::filesystem::path dir = SourcePath("configs/" + name);
  if (std::filesystem::is_directory(dir))
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".yaml")
        configs.push_back("configs/" + name + "/" + entry.path().filename().string());
  std::sort(configs.begin(), configs.end());
  return configs;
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

// A folder that the tests of one file share, made on first use by `make(folder)` (ctest runs
// each test in a process of its own, so at most once per test) and removed at exit. Held in a
// function-local static: `static SharedFolder run("swarmsense_x_run", MakeRun); run.path()`.
class SharedFolder {
 public:
  SharedFolder(const std::string& name, std::function<void(const std::string&)> make)
      : path_((std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid())))
                  .string()),
        make_(std::move(make)) {}
  ~SharedFolder() {
    if (made_) std::filesystem::remove_all(path_);
  }
  // Whether path() made it in this process.
  bool made() const { return made_; }
  // The folder, made (empty, then by `make`) on the first call.
  const std::string& path() {
    if (!made_) {
      made_ = true;
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
      make_(path_);
    }
    return path_;
  }

 private:
  std::string path_;
  std::function<void(const std::string&)> make_;
  bool made_ = false;
};

// The message of the InputError that `run` throws ("" and a test failure if it throws none).
inline std::string InputErrorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// Fails the test if `d` has counted any MuJoCo warning.
inline void ExpectNoMujocoWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i)
    EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning " << i << " was raised";
}

}  // namespace swarmsense::testing
