// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace pcl_terrain_test {

/** \brief A fresh directory for the running test, removed with this object.
 * \details ctest runs every test as a process of its own, several at once, so the name holds the
 * test suite, the test, the process id and a count of the directories made before in the process;
 * a directory of that name left by an earlier run is removed first. Outside a test (a suite's SetUpTestSuite) the suite's name alone is used. */
class ScratchDirectory {
public:
  ScratchDirectory() : path_(std::filesystem::temp_directory_path() / uniqueName())
  {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory()
  {
    std::error_code ignored; // a test may have made it unremovable on purpose; never throw here
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory&
  operator=(const ScratchDirectory&) = delete;

  /** \brief The directory. */
  const std::filesystem::path&
  path() const
  {
    return path_;
  }

  /** \brief `name` below the directory, as the string the readers and the tool take. */
  std::string
  file(const std::string& name) const
  {
    return (path_ / name).string();
  }

private:
  static std::string
  uniqueName()
  {
    const auto& unit = *::testing::UnitTest::GetInstance();
    std::string name = "pcl_terrain_";
    if (const auto* test = unit.current_test_info())
      name += std::string(test->test_suite_name()) + "_" + test->name();
    else if (const auto* suite = unit.current_test_suite())
      name += suite->name();
    static int made = 0; // a test may hold several
    name += "_" + std::to_string(::getpid()) + "_" + std::to_string(made++);
    std::replace(name.begin(), name.end(), '/', '_'); // parameterized tests are Suite/Name/0
    return name;
  }

  std::filesystem::path path_;
};

/** \brief A fixture whose every test gets its own ScratchDirectory, `dir_`. */
class ScratchDirectoryTest : public ::testing::Test {
protected:
  /** \brief `name` below the test's directory. */
  std::string
  path(const std::string& name) const
  {
    return scratch_.file(name);
  }

  /** \brief Writes `bytes` to `name` below the test's directory (creating the folders `name`
   * names) and returns its path. */
  std::string
  write(const std::string& name, const std::string& bytes) const
  {
    const std::filesystem::path file = dir_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file.string();
  }

  ScratchDirectory scratch_;
  const std::filesystem::path& dir_{scratch_.path()};
};

} // namespace pcl_terrain_test
