// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/features/ground_view.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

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

  // Where each view pixel's ground point falls in the camera image: projected exactly on a lattice
  // of nodes lattice_px apart and interpolated bilinearly between them (the projection, lens
  // distortion included, is smooth at that scale and cost most of the view's time); a block with
  // a node behind the camera is projected pixel by pixel.
  const Eigen::Isometry3d camera_T_ground = camera.camera_T_lidar * grid.groundFromSensor().inverse().cast<double>();
  const auto project = [&](double u, double v) {
    return camera.projectCamera(camera_T_ground * Eigen::Vector3d(view.x_top - (v + 0.5) * resolution_m,
                                                                  view.y_left - (u + 0.5) * resolution_m, 0.0));
  };
  constexpr int lattice_px = 8;
  const int nodes_u = (width - 1) / lattice_px + 2, nodes_v = (height - 1) / lattice_px + 2;
  std::vector<std::optional<Eigen::Vector2d>> nodes(static_cast<std::size_t>(nodes_u * nodes_v));
  for (int j = 0; j < nodes_v; ++j)
    for (int i = 0; i < nodes_u; ++i)
      nodes[static_cast<std::size_t>(j * nodes_u + i)] = project(i * lattice_px, j * lattice_px);
  cv::Mat map_u(height, width, CV_32F), map_v(height, width, CV_32F);
  view.seen = cv::Mat::zeros(height, width, CV_8U);
  const auto set = [&](int u, int v, const std::optional<Eigen::Vector2d>& pixel) {
    // Behind the camera: any coordinate outside the image, so that the border pixel fills it.
    map_u.at<float>(v, u) = pixel ? static_cast<float>(pixel->x()) : -1.0f;
    map_v.at<float>(v, u) = pixel ? static_cast<float>(pixel->y()) : -1.0f;
    view.seen.at<std::uint8_t>(v, u) = pixel && pixel->x() >= -0.5 && pixel->y() >= -0.5 &&
                                               pixel->x() < camera.width - 0.5 && pixel->y() < camera.height - 0.5
                                           ? 255
                                           : 0;
  };
  for (int j = 0; j + 1 < nodes_v; ++j)
    for (int i = 0; i + 1 < nodes_u; ++i) {
      const auto& n00 = nodes[static_cast<std::size_t>(j * nodes_u + i)];
      const auto& n10 = nodes[static_cast<std::size_t>(j * nodes_u + i + 1)];
      const auto& n01 = nodes[static_cast<std::size_t>((j + 1) * nodes_u + i)];
      const auto& n11 = nodes[static_cast<std::size_t>((j + 1) * nodes_u + i + 1)];
      const bool in_front = n00 && n10 && n01 && n11;
      for (int v = j * lattice_px; v < std::min(height, (j + 1) * lattice_px); ++v)
        for (int u = i * lattice_px; u < std::min(width, (i + 1) * lattice_px); ++u) {
          if (!in_front) {
            set(u, v, project(u, v));
            continue;
          }
          const double a = static_cast<double>(u - i * lattice_px) / lattice_px;
          const double b = static_cast<double>(v - j * lattice_px) / lattice_px;
          set(u, v, Eigen::Vector2d((1 - b) * ((1 - a) * *n00 + a * *n10) + b * ((1 - a) * *n01 + a * *n11)));
        }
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
