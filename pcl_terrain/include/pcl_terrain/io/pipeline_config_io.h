// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/pipeline/pipeline_config.h>

#include <string>

namespace pcl_terrain::io {

/** \brief Reads a PipelineConfig from a YAML file (keys in docs/parameters.md).
 * \details Keys that are absent keep their defaults (the dissertation's values), so an empty
 * file is the default configuration. Strict: an unknown key, a value of the wrong type or out
 * of range is an error naming the file, the line and the key.
 * \throws IoError if the file cannot be read
 * \throws InvalidParameter for YAML syntax errors, unknown keys, wrong types and invalid values
 * \ingroup io
 */
PipelineConfig
loadPipelineConfig(const std::string& path);

/** \brief As loadPipelineConfig(), from YAML text; `source_name` stands for the file in messages. */
PipelineConfig
parsePipelineConfig(const std::string& yaml_text, const std::string& source_name);

/** \brief The config as YAML that parsePipelineConfig() reads back to the same values, one
 * commented line per key. */
std::string
pipelineConfigToYaml(const PipelineConfig& config);

} // namespace pcl_terrain::io
