// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/feature_matrix.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/objects/object_classifier.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief The per-cell table of a grid as CSV (docs/formats.md): one row per non-empty cell with
 * `cell,row,col,x,y`, the 11 features of Eq. 4.4, `obstacle,classifiable` (0/1) and
 * `ground_truth` (class name; empty when the cell has no labelled point or there are no labels).
 * \param[in] cell_labels a class per cell, or empty for no ground truth
 * \param[in] class_names names of the class indices in cell_labels
 * \ingroup io
 */
std::string
cellTableCsv(const TerrainGrid& grid,
             const LidarCellFeatures& features,
             const std::vector<int>& cell_labels,
             const std::vector<std::string>& class_names);

/** \brief The classified cells of a grid as CSV (docs/formats.md, `classify`): one row per cell
 * with a class, `cell,row,col,x,y,predicted`, with a CRF result also `spatial`, then `p_<class>`
 * per class and with a CRF result `p_crf_<class>` (Eq. 6.7).
 * \param[in] cellwise the cell-wise class of each cell (no_class: not classified, no row)
 * \param[in] probabilities grid.size() × K cell-wise p(y|x)
 * \param[in] classes the K class names
 * \param[in] spatial the CRF's class of each cell, or empty without a CRF
 * \param[in] spatial_probabilities grid.size() × K Eq. 6.7 probabilities (ignored without `spatial`)
 * \throws InvalidParameter if the sizes do not match the grid and the class list
 * \ingroup io
 */
std::string
probabilityTableCsv(const TerrainGrid& grid,
                    const std::vector<int>& cellwise,
                    const FeatureMatrix& probabilities,
                    const std::vector<std::string>& classes,
                    const std::vector<int>& spatial,
                    const FeatureMatrix& spatial_probabilities);

/** \brief The classified objects of a frame as CSV (docs/formats.md, `classify --objects`): one
 * row per cluster, `object,points,centre_x,centre_y,yaw_rad,length_m,width_m,height_m,class`
 * (the box in the frame's ground frame: x forward, y left, metres), then `p_<class>` per class.
 * \param[in] objects the frame's objects (ObjectClassifier::classify())
 * \param[in] classes the M object class names (the columns of objects.probabilities)
 * \throws InvalidParameter if the boxes, clusters, classes and probabilities do not match
 * \ingroup io
 */
std::string
objectTableCsv(const ClassifiedObjects& objects, const std::vector<std::string>& classes);

/** \brief Writes the frame's cloud as binary PCD with the fields x y z intensity (organization
 * kept) and `object` (the index of the point's cluster, the row of objectTableCsv(), or -1),
 * atomically.
 * \param[in] clusters point indices of each cluster, into `cloud`
 * \throws InvalidParameter for a cluster index outside the cloud
 * \throws IoError if the file cannot be written
 * \ingroup io
 */
void
writeObjectCloud(const std::string& path,
                 const pcl::PointCloud<pcl::PointXYZI>& cloud,
                 const std::vector<pcl::PointIndices>& clusters);

/** \brief What became of each point of a frame, as stored in the grid cloud's `status` field. */
enum class PointStatus : std::uint8_t {
  invalid = 0, ///< non-finite or intensity 0
  outlier = 1, ///< removed by radius outlier removal
  outside = 2, ///< kept, but outside the grid extent
  in_cell = 3  ///< kept and in a cell
};

/** \brief Writes the frame's cloud as binary PCD with the fields x y z intensity (the input,
 * organization kept), `cell` (linear cell index or -1), `label` (ground-truth class index per
 * point or -1) and `status` (PointStatus), atomically.
 * \param[in] point_labels class per point, or empty
 * \param[in] kept indices of the points that passed filtering
 * \throws IoError if the file cannot be written
 */
void
writeGridCloud(const std::string& path,
               const pcl::PointCloud<pcl::PointXYZI>& cloud,
               const pcl::Indices& kept,
               const TerrainGrid& grid,
               const std::vector<int>& point_labels);

/** \brief Writes a cloud as binary PCD with the fields x y z intensity and, if `raw_labels` is
 * not empty, `label` (uint32, one raw dataset id per point, as io::readCloud() reads it back
 * through a label map), atomically; organization is kept.
 * \throws InvalidParameter if raw_labels is neither empty nor one per point
 * \throws IoError if the file cannot be written
 */
void
writeLabeledPcd(const std::string& path,
                const pcl::PointCloud<pcl::PointXYZI>& cloud,
                const std::vector<std::uint32_t>& raw_labels);

} // namespace pcl_terrain::io
