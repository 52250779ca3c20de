// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/crf/spatial_model.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace pcl_terrain::io {

/** \brief Version of the model file format written by writeModel() (docs/classification.md);
 * readers also accept version 1 (a forest without sections). */
inline constexpr std::uint32_t forest_format_version = 2;

/** \brief What a model file holds: the forest and, for spatial classification, the CRF part
 * (`pcl_terrain train --spatial`).
 * \ingroup io
 */
struct TerrainModel {
  RandomForest forest;                       ///< cell-wise classifier
  std::optional<crf::SpatialModel> spatial;  ///< λ, β, adjacency statistics… (empty: cell-wise only)
};

/** \brief The model file's checksum, FNV-1a 64-bit of `size` bytes; the file stores it after
 * them, little-endian (the fuzz target of the reader recomputes it to get past it).
 * \param[in] data the bytes before the checksum \param[in] size how many
 * \return the checksum
 * \ingroup io
 */
std::uint64_t
modelChecksum(const char* data, std::size_t size) noexcept;

/** \brief Serializes a model into the model file format (little-endian binary):
 * magic `PCLTFRST`, format version, feature set, feature names, class names, tree offsets, nodes,
 * tagged sections (the spatial model as YAML), and an FNV-1a 64-bit checksum of everything before it.
 * \ingroup io
 */
std::string
modelToBytes(const TerrainModel& model);

/** \brief Parses the model file format. \param[in] source file name for messages
 * \throws InvalidInput for another magic (not a model file), another format version (the message
 * names both versions), truncation, a checksum mismatch, an invalid forest or spatial section */
TerrainModel
modelFromBytes(const std::string& bytes, const std::string& source = "model");

/** \brief Writes a model file, atomically. \throws IoError if it cannot be written */
void
writeModel(const std::string& path, const TerrainModel& model);

/** \brief Reads a model file. \throws IoError if it cannot be read; InvalidInput as modelFromBytes() */
TerrainModel
readModel(const std::string& path);

/** \brief modelToBytes() of a forest alone. */
std::string
forestToBytes(const RandomForest& forest);

/** \brief The forest of modelFromBytes(). */
RandomForest
forestFromBytes(const std::string& bytes, const std::string& source = "model");

/** \brief writeModel() of a forest alone. */
void
writeForest(const std::string& path, const RandomForest& forest);

/** \brief The forest of readModel(). */
RandomForest
readForest(const std::string& path);

} // namespace pcl_terrain::io
