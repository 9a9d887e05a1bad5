// A test fixture with a fresh scratch directory per test, removed afterwards:
// /tmp/sinew-<prefix>-<pid>-<test name>.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace sinew::test {

class TempDirTest : public testing::Test {
 protected:
  explicit TempDirTest(const char* prefix) : prefix_(prefix) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sinew-" + std::string(prefix_) + "-" + std::to_string(::getpid()) + "-" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;

 private:
  const char* prefix_;
};

}  // namespace sinew::test
