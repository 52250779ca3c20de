// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The camera image resampled onto the ground plane at a fixed metric resolution (a bird's-eye,
// inverse-perspective view), so that texture is measured at the same scale in every cell
// whatever its range and slant (issue 16; docs/results-cellwise.md, "Texture at a fixed metric
// scale").

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <opencv2/core/mat.hpp>

#include <vector>

namespace pcl_terrain {

/** \brief Grid cells seen from above: the camera image resampled on the ground plane.
 * \details View pixel (u, v) is the ground point x = x_top − (v + ½)·r, y = y_left − (u + ½)·r
 * (ground frame: x forward, y left; r = resolution_m), so forward is up and the robot's right is
 * right, as on a map. Its value is the camera image bilinearly interpolated at that point's
 * projection (CameraModel::projectCamera(), lens distortion included; OpenCV's convention, pixel
 * centres at integer coordinates).
 * \ingroup features
 */
struct GroundView {
  cv::Mat image;                ///< the view, of the camera image's type
  cv::Mat seen;                 ///< CV_8U, image's size: 255 where the ground point projects into the camera image
  std::vector<cv::Rect> cells;  ///< per requested cell, its square in view pixels (side ≈ cell_size / r)
  std::vector<cv::Mat> masks;   ///< per requested cell, seen within its square; empty when all of it is seen
  float resolution_m{0.0f};     ///< r, metres per view pixel
  float x_top{0.0f};            ///< ground x of the view's top edge, metres
  float y_left{0.0f};           ///< ground y of the view's left edge, metres
};

/** \brief The largest side of a GroundView, pixels: 8 m of ground at 1 mm a pixel (a whole default
 * grid at 4 mm is 2 000 px). */
inline constexpr int max_ground_view_side = 8192;

/** \brief Resamples the camera image onto the ground squares of the given cells.
 * \details The view spans the bounding box of the cells' rows and columns, widened by
 * `margin_px` view pixels on every side so that neighbourhood operators (lbp_riu2's circles) at a
 * cell's edge see the ground beyond it. Cell edges fall on view pixels rounded from their ground
 * position, so every cell is a square of ⌊s/r⌋ or ⌈s/r⌉ pixels a side (s = cell size). Pixels
 * whose ground point projects outside the image, or lies behind the camera, are not `seen`; they
 * take the nearest image border pixel (the same rule as cv::BORDER_REPLICATE).
 * Each view pixel is one bilinear sample: at a resolution coarser than the image's own ground
 * sampling, near cells are subsampled, not averaged (the antialiasing question is measured in
 * docs/results-cellwise.md).
 * \param[in] image CV_8UC3 or CV_8UC1 camera image of camera's size
 * \param[in] grid the grid; its groundFromSensor() takes LiDAR-frame points into the ground frame
 * \param[in] camera intrinsics, distortion and camera_T_lidar
 * \param[in] cells linear indices of grid cells
 * \param[in] resolution_m metres per view pixel
 * \param[in] margin_px view pixels added around the cells' bounding box
 * \throws InvalidParameter if resolution_m ≤ 0, margin_px < 0, or the view would exceed
 * max_ground_view_side pixels a side
 * \throws InvalidInput if the image is empty, not 8-bit grey or BGR, of another size than the
 * camera, or a cell index is outside the grid
 * \code
 * const auto view = pcl_terrain::rectifyGroundCells(image, grid, camera, cells, 0.004f, 3);
 * // view.image(view.cells[i]) is cell cells[i] seen from above, 4 mm a pixel
 * \endcode
 * \ingroup features
 */
GroundView
rectifyGroundCells(const cv::Mat& image,
                   const TerrainGrid& grid,
                   const CameraModel& camera,
                   const std::vector<int>& cells,
                   float resolution_m,
                   int margin_px);

} // namespace pcl_terrain
