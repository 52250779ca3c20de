// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain config`: print the default pipeline parameters, or check a config file.

#include "command.h"

#include <pcl_terrain/io/pipeline_config_io.h>

#include <iostream>
#include <memory>

namespace pcl_terrain::apps {

namespace {

void
setupConfig(CLI::App& app)
{
  auto file = std::make_shared<std::string>();
  CLI::App* config = app.add_subcommand(
      "config", "Print the pipeline parameters: the defaults, or those a YAML file gives after checking it");
  config->add_option("file", *file, "A pipeline config (YAML) to check; absent keys show their defaults")
      ->check(CLI::ExistingFile);
  config->footer(R"(Every key, its default and where the default comes from: docs/parameters.md.

Examples:
  pcl_terrain config > my_config.yaml                      # start a config from the defaults
  pcl_terrain config samples/config/semantickitti.yaml     # check a config, see what it sets)");
  config->callback([file] {
    const PipelineConfig parameters = file->empty() ? PipelineConfig() : io::loadPipelineConfig(*file);
    std::cout << "# pcl_terrain pipeline parameters" << (file->empty() ? " (defaults)" : " from " + *file) << "\n"
              << io::pipelineConfigToYaml(parameters);
  });
}

const bool config_registered = registerCommand("config", &setupConfig);

} // namespace
} // namespace pcl_terrain::apps
