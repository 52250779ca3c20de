// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain --help` and each command's `--help`, as a newcomer reads them.
#include "run_tool.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using pcl_terrain::test::runTool;

const std::vector<std::string> commands{"calibrate", "classify", "config",   "evaluate", "grid",
                                        "live",      "localize", "map",      "record",   "replay",
                                        "simulate",  "train",    "view"};

} // namespace

TEST(ToolHelp, ListsEveryCommandInAlphabeticalOrderWhateverTheLinkOrder)
{
  const auto help = runTool("--help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  const std::size_t subcommands = help.output.find("Subcommands:");
  ASSERT_NE(subcommands, std::string::npos) << help.output;
  std::size_t previous = subcommands;
  for (const auto& command : commands) {
    const std::size_t at = help.output.find("\n  " + command + " ", subcommands);
    ASSERT_NE(at, std::string::npos) << command << " missing from\n" << help.output;
    EXPECT_GT(at, previous) << command << " out of order in\n" << help.output;
    previous = at;
  }
}

TEST(ToolHelp, EveryCommandsHelpExitsZeroAndShowsExamples)
{
  for (const auto& command : commands) {
    const auto help = runTool(command + " --help");
    EXPECT_EQ(help.exit_code, 0) << command << ":\n" << help.output;
    EXPECT_NE(help.output.find("Examples:"), std::string::npos) << command << ":\n" << help.output;
  }
}
