// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/features/ground_view.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcl_terrain {

GroundView
rectifyGroundCells(const cv::Mat& image,
                   const TerrainGrid& grid,
                   const CameraModel& camera,
                   const std::vector<int>& cells,
                   float resolution_m,
                   int margin_px)
{
  constexpr const char* where = "pcl_terrain::rectifyGroundCells";
  check::greater(where, "resolution_m", resolution_m, 0.0f);
  check::atLeast(where, "margin_px", margin_px, 0);
  camera.validate("camera.");
  if (image.empty() || (image.type() != CV_8UC3 && image.type() != CV_8UC1))
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] image is empty or of type " << image.type()
                                        << "; expected 8-bit grey or BGR");
  if (image.cols != camera.width || image.rows != camera.height)
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] image is " << image.cols << " × " << image.rows
                                        << " px; the camera calibration is " << camera.width << " × " << camera.height);
  GroundView view;
  view.resolution_m = resolution_m;
  if (cells.empty())
    return view;
  int row_low = grid.rows(), row_high = -1, col_low = grid.cols(), col_high = -1;
  for (const int cell : cells) {
    if (cell < 0 || cell >= grid.size())
      PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] cell " << cell << " is outside the grid of " << grid.size()
                                          << " cells");
    row_low = std::min(row_low, cell / grid.cols());
    row_high = std::max(row_high, cell / grid.cols());
    col_low = std::min(col_low, cell % grid.cols());
    col_high = std::max(col_high, cell % grid.cols());
  }
  const GridGeometry& geometry = grid.geometry();
  const double cell_px = static_cast<double>(geometry.cell_size) / resolution_m;
  // Edges are rounded from their ground position, so that rounding never accumulates across cells.
  const auto edge = [cell_px, margin_px](int cells_from_start) {
    return margin_px + static_cast<int>(std::lround(cells_from_start * cell_px));
  };
  view.x_top = geometry.x_min + static_cast<float>(row_high + 1) * geometry.cell_size +
               static_cast<float>(margin_px) * resolution_m;
  view.y_left = geometry.y_min + static_cast<float>(col_high + 1) * geometry.cell_size +
                static_cast<float>(margin_px) * resolution_m;
  const int width = edge(col_high - col_low + 1) + margin_px, height = edge(row_high - row_low + 1) + margin_px;
  if (width > max_ground_view_side || height > max_ground_view_side)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] a view of " << width << " × " << height << " px at "
                                            << resolution_m << " m a pixel; expected at most " << max_ground_view_side
                                            << " px a side: a coarser resolution or fewer cells");

  // Where each view pixel's ground point falls in the camera image. Along a view row the ground
  // point, and so its camera-frame point, moves by a fixed step: one transform per row.
  const Eigen::Isometry3d camera_T_ground = camera.camera_T_lidar * grid.groundFromSensor().inverse().cast<double>();
  const Eigen::Vector3d step = -static_cast<double>(resolution_m) * camera_T_ground.linear().col(1);
  cv::Mat map_u(height, width, CV_32F), map_v(height, width, CV_32F);
  view.seen.create(height, width, CV_8U);
  for (int v = 0; v < height; ++v) {
    const Eigen::Vector3d row_start =
        camera_T_ground * Eigen::Vector3d(view.x_top - (v + 0.5) * resolution_m, view.y_left - 0.5 * resolution_m, 0.0);
    // Behind the camera the map is −1, outside the image, so that the border pixel fills it.
    camera.projectCameraLine(row_start, step, width, map_u.ptr<float>(v), map_v.ptr<float>(v),
                             view.seen.ptr<std::uint8_t>(v));
  }
  cv::remap(image, view.image, map_u, map_v, cv::INTER_LINEAR, cv::BORDER_REPLICATE);

  view.cells.reserve(cells.size());
  view.masks.reserve(cells.size());
  for (const int cell : cells) {
    // Forward is up: the cell's row counted from the view's top row, its column from the left.
    const int from_top = row_high - cell / grid.cols(), from_left = col_high - cell % grid.cols();
    const cv::Rect square(edge(from_left), edge(from_top), edge(from_left + 1) - edge(from_left),
                          edge(from_top + 1) - edge(from_top));
    view.cells.push_back(square);
    const cv::Mat seen = view.seen(square);
    view.masks.push_back(cv::countNonZero(seen) == square.area() ? cv::Mat() : seen.clone());
  }
  return view;
}

} // namespace pcl_terrain
