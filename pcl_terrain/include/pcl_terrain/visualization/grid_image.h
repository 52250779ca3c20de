// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <opencv2/core/mat.hpp>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain {

/** \brief How bird's-eye grid images are drawn. */
struct GridImageOptions {
  int pixels_per_cell{8};  ///< side of a cell in the image, pixels (>= 1)
  float height_min{-0.1f}; ///< height mapped to the first colour of the height ramp, metres
  float height_max{0.5f};  ///< height mapped to the last colour
};

/** \brief Draws terrain grids seen from above: forward (x) is up, left (y) is left, the sensor
 * footprint is marked at the near edge; empty cells are black, cell borders dark grey.
 * \details Each function returns an 8-bit BGR image (OpenCV's order) with a title bar and a
 * legend. Use composePanels() to put several side by side.
 * \ingroup visualization
 */
namespace grid_image {

/** \brief The colour of a height on the ramp of height(): OpenCV's jet colour map from
 * options.height_min (blue) to options.height_max (red), clamped; BGR. */
cv::Scalar
heightColour(float height, const GridImageOptions& options);

/** \brief The legend of that ramp: its two ends and its middle, as text (metres) and BGR colour. */
std::vector<std::pair<std::string, cv::Scalar>>
heightLegend(const GridImageOptions& options);

/** \brief Cells coloured by height above ground (blue low … red high). */
cv::Mat
height(const TerrainGrid& grid, const GridImageOptions& options = {});

/** \brief Obstacle cells red, classifiable cells green, other non-empty cells grey. */
cv::Mat
obstacles(const TerrainGrid& grid, const GridImageOptions& options = {});

/** \brief Cells coloured by class (classColour()).
 * \param[in] cell_classes a class index per cell (no_class for none), grid.size() entries
 * \param[in] class_names names of the class indices
 * \param[in] title the title bar text, e.g. "ground truth"
 * \throws InvalidParameter if cell_classes has the wrong size or an index out of range
 */
cv::Mat
classes(const TerrainGrid& grid,
        const std::vector<int>& cell_classes,
        const std::vector<std::string>& class_names,
        const std::string& title,
        const GridImageOptions& options = {});

/** \brief The grid over the camera image: each usable cell patch tinted with its class colour
 * (half transparent) and outlined, with a title bar and the legend.
 * \param[in] image CV_8UC3 BGR camera image
 * \param[in] patches the cells' patches (ImageCellFeatures::patches); unusable ones are skipped
 * \param[in] cell_classes a class index per grid cell (no_class: not drawn)
 * \throws InvalidParameter for an empty or non-BGR image, or a class index out of range
 */
cv::Mat
cameraOverlay(const cv::Mat& image,
              const std::vector<CellPatch>& patches,
              const std::vector<int>& cell_classes,
              const std::vector<std::string>& class_names,
              const std::string& title);

/** \brief Places images side by side on a common height (shorter ones padded black). */
cv::Mat
composePanels(const std::vector<cv::Mat>& panels);

/** \brief Writes an image as PNG atomically (io::writeAtomically()).
 * \throws IoError if it cannot be written
 */
void
writePng(const std::string& path, const cv::Mat& image);

} // namespace grid_image
} // namespace pcl_terrain
