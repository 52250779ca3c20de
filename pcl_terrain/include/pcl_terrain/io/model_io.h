// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>

#include <cstdint>
#include <string>

namespace pcl_terrain::io {

/** \brief Version of the model file format written by writeForest() (docs/classification.md). */
inline constexpr std::uint32_t forest_format_version = 1;

/** \brief Serializes a forest into the model file format (little-endian binary):
 * magic `PCLTFRST`, format version, feature set, feature names, class names, tree offsets, nodes,
 * and an FNV-1a 64-bit checksum of everything before it.
 * \ingroup io
 */
std::string
forestToBytes(const RandomForest& forest);

/** \brief Parses the model file format. \param[in] source file name for messages
 * \throws InvalidInput for another magic (not a model file), another format version (the message
 * names both versions), truncation, a checksum mismatch or an invalid forest */
RandomForest
forestFromBytes(const std::string& bytes, const std::string& source = "model");

/** \brief Writes a forest to a model file, atomically. \throws IoError if it cannot be written */
void
writeForest(const std::string& path, const RandomForest& forest);

/** \brief Reads a model file. \throws IoError if it cannot be read; InvalidInput as forestFromBytes() */
RandomForest
readForest(const std::string& path);

} // namespace pcl_terrain::io
