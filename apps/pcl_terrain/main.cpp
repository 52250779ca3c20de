// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain`: the command-line front end. Exit codes: 0 success, 1 error, 2 usage.

#include "command.h"

#include <pcl_terrain/common/error.h>

#include <pcl/console/print.h>

#include <iostream>

namespace pcl_terrain::apps {

namespace {
std::map<std::string, CommandSetup>&
commandList()
{
  static std::map<std::string, CommandSetup> commands;
  return commands;
}
} // namespace

bool
registerCommand(const std::string& name, CommandSetup setup)
{
  commandList().emplace(name, setup);
  return true;
}

const std::map<std::string, CommandSetup>&
registeredCommands()
{
  return commandList();
}

} // namespace pcl_terrain::apps

int
main(int argc, char** argv)
{
  CLI::App app{"pcl_terrain: terrain classification, terrain/elevation mapping and semantic "
               "localization for outdoor robots with a small 3D LiDAR and a camera.\n"
               "Run `pcl_terrain COMMAND --help` for the options and examples of a command."};
  app.set_version_flag("--version", PCL_TERRAIN_VERSION);
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Show PCL's and pcl_terrain's diagnostic messages");
  // PCL's own error lines (e.g. a failed plane fit) would precede the clear error the tool
  // reports for the same problem, so they are shown only on request.
  app.parse_complete_callback([&verbose] {
    pcl::console::setVerbosityLevel(verbose ? pcl::console::L_DEBUG : pcl::console::L_ALWAYS);
  });
  for (const auto& command : pcl_terrain::apps::registeredCommands())
    command.second(app);

  try {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  }
  catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  }
  catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  }
  catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  catch (const pcl_terrain::Error& e) {
    std::cerr << "pcl_terrain: error: " << e.message() << '\n';
    return 1;
  }
  catch (const std::exception& e) {
    std::cerr << "pcl_terrain: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
