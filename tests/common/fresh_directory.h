// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A scratch directory per test and process, for tests that write recordings or maps.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace pcl_terrain_test {

/** \brief An empty directory `pcl_terrain_test_<name>_<pid>` under the temporary directory
 * (removed first if a previous run left it), so that parallel test processes never share one. */
inline std::filesystem::path
freshDirectory(const std::string& name)
{
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pcl_terrain_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace pcl_terrain_test
