// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Running the built `pcl_terrain` executable as a user would, for integration tests.
#pragma once

#include "file_text.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

/** \brief What a run of the tool printed on stdout and on stderr, apart, and its exit code. */
struct SeparateToolResult {
  int exit_code;
  std::string out;
  std::string err;
};

/** \brief Runs `pcl_terrain ARGUMENTS` with stdout and stderr kept apart, for tests of which
 * stream a message goes to; both are captured in files below `scratch`. */
inline SeparateToolResult
runToolApart(const std::string& arguments, const std::filesystem::path& scratch)
{
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = std::string("'") + PCL_TERRAIN_TOOL + "' " + arguments + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, pcl_terrain_test::fileText(out),
          pcl_terrain_test::fileText(err)};
}

} // namespace pcl_terrain::test
