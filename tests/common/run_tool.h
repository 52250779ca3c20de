// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Running the built `pcl_terrain` executable as a user would, for integration tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace pcl_terrain::test {

/** \brief What a run of the tool printed (stdout and stderr) and its exit code. */
struct ToolResult {
  int exit_code;
  std::string output;
};

/** \brief Runs `pcl_terrain ARGUMENTS` (PCL_TERRAIN_TOOL) through the shell; -1 if it did not exit. */
inline ToolResult
runTool(const std::string& arguments)
{
  const std::string command = std::string(PCL_TERRAIN_TOOL) + " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe) != nullptr)
    output += buffer;
  const int status = pipe != nullptr ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

} // namespace pcl_terrain::test
