// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief How readCloud() reads a cloud and its labels.
 * \ingroup io
 */
struct CloudReadOptions {
  /** \brief Label map: a built-in name (`semantickitti`, `rellis3d`, `fx6sim`) or a YAML path.
   * \details Empty (default) = automatic: `semantickitti` for labels from a `.label` file,
   * `fx6sim` for the `label` field of a PCD.
   * \note RELLIS-3D uses the SemanticKITTI file layout but its own ids: set `rellis3d` for it,
   * the automatic choice would map its ids as SemanticKITTI classes.
   */
  std::string label_map;
  /** \brief Explicit `.label` file (uint32 per point); empty (default) = auto-discover.
   * \details Auto-discovery, for `.bin` only: `<dir>/<stem>.label` (RELLIS-3D layout), then
   * `<dir>/../labels/<stem>.label` (SemanticKITTI: `velodyne/000000.bin` +
   * `labels/000000.label`); no file found means no labels. An explicit file also works for a
   * PCD, and then takes the place of its `label` field.
   */
  std::string label_file;
  /** \brief Factor applied to every intensity (default 1, must be finite and > 0).
   * \details RELLIS-3D's Ouster intensities are tiny (median 0.003), KITTI's remission is in
   * [0, 1), the FX6's is raw counts: scale to the range the classifier was trained on.
   */
  float intensity_scale{1.0f};
};

/** \brief A cloud read from a file, with the terrain class of every point when labels exist.
 * \ingroup io
 */
struct LabeledCloud {
  /** \brief The points, never null. Organized PCDs keep width × height; `.bin` files are
   * unorganized (width = N, height = 1). */
  pcl::PointCloud<pcl::PointXYZI>::Ptr cloud;
  /** \brief Class index (into class_names) per point, or pcl_terrain::no_class for ids the label
   * map does not list; same order and size as the cloud; empty when the input has no labels. */
  std::vector<int> labels;
  /** \brief The instance id per point (the upper 16 bits of a SemanticKITTI `.label` entry: the
   * object a point of a car, person… belongs to, 0 for none), when labels came from a `.label`
   * file; empty otherwise. */
  std::vector<int> instances;
  /** \brief The label map's classes: set when labels were read or a label map was given. */
  std::vector<std::string> class_names;
  /** \brief The path the cloud was read from, as given (for messages). */
  std::string source;
};

/** \brief Reads a LiDAR cloud (and its point labels) from a PCD or a KITTI-style `.bin` file.
 * \details Formats, chosen by extension (case-insensitive):
 * - `.pcd` (ASCII, binary or binary_compressed; organized or not): fields `x y z intensity`
 *   of any numeric PCD type, and optionally an integer field `label` holding a raw id mapped
 *   through the label map. The header is validated with pcl::PCDReader::readHeader and every
 *   problem is reported, not printed: missing fields, wrong counts, truncated binary data, and
 *   for ASCII bodies the line of a short row or a token that is not a number (PCL's own loader
 *   would read such values as 0). VIEWPOINT becomes sensor_origin_ / sensor_orientation_.
 * - `.bin` (KITTI, SemanticKITTI, RELLIS-3D): little-endian float32 records `x y z intensity`,
 *   16 bytes per point, no header. Labels come from a `.label` file (uint32 per point, same
 *   order; the lower 16 bits are the semantic id, the upper 16 the instance id, kept in
 *   LabeledCloud::instances). A point at exactly (0, 0, 0) is a no-return (RELLIS-3D's Ouster writes 53 364 of
 *   them per scan) and is set to NaN in place, so labels stay aligned. The cloud is
 *   unorganized (width = N, height = 1) even for RELLIS-3D, whose scans are 64 rings × 2048
 *   columns in order: without a header the ring layout cannot be verified.
 *
 * NaN coordinates in a PCD are PCL's mark of a point without a return (an organized FX6 frame
 * has them for every invalid pixel): they are passed through (is_dense is then false) and the
 * pipeline treats them as invalid returns. Infinite coordinates, a non-finite intensity of a
 * finite point, and any non-finite value in a `.bin` record (which marks a no-return as
 * (0, 0, 0)) are corruption and throw InvalidInput naming the file and the point. An empty file
 * of either format gives an empty, valid cloud.
 * \param[in] path the file to read
 * \param[in] options label map, label file and intensity scale (see CloudReadOptions)
 * \return the cloud, its labels (or none) and the label map's class names
 * \throws IoError if the file (or the label file) is missing, a directory or unreadable
 * \throws InvalidInput if the extension is not supported (the message lists the supported ones),
 * the data are corrupt, truncated or not finite (see above), a PCD lacks x, y, z or intensity, or the label count
 * differs from the point count (the message names both files and both counts)
 * \throws InvalidParameter if options.intensity_scale is not finite and > 0, or the label map
 * cannot be resolved or parsed (see LabelMap::resolve())
 * \code
 * pcl_terrain::io::CloudReadOptions options;
 * options.label_map = "rellis3d";
 * options.intensity_scale = 100.0f;
 * const auto scan = pcl_terrain::io::readCloud("rellis/000104.bin", options);
 * // scan.labels[i] indexes scan.class_names, or is pcl_terrain::no_class
 * \endcode
 * \ingroup io
 */
LabeledCloud
readCloud(const std::string& path, const CloudReadOptions& options = CloudReadOptions{});

} // namespace pcl_terrain::io
