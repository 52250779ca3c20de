// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/lidar_context_features.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {

constexpr int i_mean_column = lidarFeatureColumn("i_mean");

/** Running mean and population deviation of a ring's values. */
struct RingStatistics {
  int count{0};
  double sum{0.0};
  double squares{0.0};

  void
  add(float value)
  {
    ++count;
    sum += value;
    squares += static_cast<double>(value) * value;
  }
  float
  mean() const
  {
    return static_cast<float>(sum / count);
  }
  float
  sigma() const
  {
    const double m = sum / count;
    return static_cast<float>(std::sqrt(std::max(0.0, squares / count - m * m)));
  }
};

} // namespace

void
LidarContextExtractor::cellMeans(const TerrainGrid& grid, const LidarCellFeatures& features, const char* method)
{
  constexpr float missing = std::numeric_limits<float>::quiet_NaN();
  mean_heights_.assign(static_cast<std::size_t>(grid.size()), missing);
  mean_intensities_.assign(static_cast<std::size_t>(grid.size()), missing);
  for (std::size_t row = 0; row < features.cells.size(); ++row) {
    const int cell = features.cells[row];
    if (cell < 0 || cell >= grid.size() || grid.pointCount(cell) == 0)
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LidarContextExtractor::" << method << "] feature row "
                                          << row << " is of cell " << cell << "; expected a non-empty cell of the "
                                          << grid.size() << "-cell grid the features were computed on");
    double sum = 0.0;
    for (const float h : grid.pointHeights(cell))
      sum += h;
    mean_heights_[static_cast<std::size_t>(cell)] = static_cast<float>(sum / grid.pointCount(cell));
    mean_intensities_[static_cast<std::size_t>(cell)] = features.values(static_cast<Eigen::Index>(row), i_mean_column);
  }
}

void
LidarContextExtractor::compute(const TerrainGrid& grid, const LidarCellFeatures& features, FeatureMatrix& context)
{
  constexpr float missing = std::numeric_limits<float>::quiet_NaN();
  cellMeans(grid, features, "compute");

  const int rows = grid.rows(), cols = grid.cols();
  // NaN outside the grid and for empty cells: the one test for a missing neighbour.
  const auto at = [&](const std::vector<float>& values, int r, int c) {
    return r < 0 || r >= rows || c < 0 || c >= cols ? missing : values[static_cast<std::size_t>(r * cols + c)];
  };
  context.resize(static_cast<Eigen::Index>(features.cells.size()), lidar_context_feature_count);
  for (std::size_t row = 0; row < features.cells.size(); ++row) {
    const int cell = features.cells[row];
    const int r = cell / cols, c = cell % cols;
    const float own_height = mean_heights_[static_cast<std::size_t>(cell)];
    const float own_intensity = mean_intensities_[static_cast<std::size_t>(cell)];
    const auto step = [&](int dr, int dc) {
      const float h = at(mean_heights_, r + dr, c + dc);
      return std::isnan(h) ? 0.0f : h - own_height;
    };
    auto out = context.row(static_cast<Eigen::Index>(row));
    out[0] = step(1, 0);
    out[1] = step(-1, 0);
    out[2] = step(0, 1);
    out[3] = step(0, -1);

    std::array<RingStatistics, 2> heights, intensities;
    float step_max = -std::numeric_limits<float>::infinity(), step_min = std::numeric_limits<float>::infinity();
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc) {
        const int ring = std::max(std::abs(dr), std::abs(dc));
        const float h = at(mean_heights_, r + dr, c + dc);
        if (ring == 0 || std::isnan(h))
          continue;
        heights[static_cast<std::size_t>(ring - 1)].add(h);
        intensities[static_cast<std::size_t>(ring - 1)].add(at(mean_intensities_, r + dr, c + dc));
        if (ring == 1) {
          step_max = std::max(step_max, h - own_height);
          step_min = std::min(step_min, h - own_height);
        }
      }
    const bool has_neighbour = heights[0].count > 0;
    out[4] = has_neighbour ? step_max : 0.0f;
    out[5] = has_neighbour ? step_min : 0.0f;
    for (std::size_t k = 0; k < 2; ++k) {
      const int first = 6 + 5 * static_cast<int>(k);
      const bool empty = heights[k].count == 0;
      out[first] = static_cast<float>(heights[k].count);
      out[first + 1] = empty ? 0.0f : heights[k].mean() - own_height;
      out[first + 2] = empty ? 0.0f : heights[k].sigma();
      out[first + 3] = empty ? own_intensity : intensities[k].mean();
      out[first + 4] = empty ? 0.0f : intensities[k].sigma();
    }
  }
}

void
LidarContextExtractor::computeWide(const TerrainGrid& grid, const LidarCellFeatures& features, FeatureMatrix& wide)
{
  cellMeans(grid, features, "computeWide");
  const int rows = grid.rows(), cols = grid.cols();
  const int radius = std::max(1, static_cast<int>(std::lround(lidar_wide_context_radius_m / grid.geometry().cell_size)));
  const int window = (2 * radius + 1) * (2 * radius + 1) - 1;
  // Nearest-rank quantile; reorders `values`.
  const auto quantile = [](std::vector<float>& values, double q) {
    const auto k = values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), k, values.end());
    return *k;
  };
  wide.resize(static_cast<Eigen::Index>(features.cells.size()), lidar_wide_context_feature_count);
  for (std::size_t row = 0; row < features.cells.size(); ++row) {
    const int cell = features.cells[row];
    const int r = cell / cols, c = cell % cols;
    int seen = 0, obstacles = 0;
    ground_heights_.clear();
    ground_intensities_.clear();
    for (int nr = std::max(0, r - radius); nr <= std::min(rows - 1, r + radius); ++nr)
      for (int nc = std::max(0, c - radius); nc <= std::min(cols - 1, c + radius); ++nc) {
        const int neighbour = nr * cols + nc;
        const float h = mean_heights_[static_cast<std::size_t>(neighbour)];
        if (neighbour == cell || std::isnan(h))
          continue;
        ++seen;
        if (grid.isObstacle(neighbour)) {
          ++obstacles;
          continue;
        }
        ground_heights_.push_back(h);
        ground_intensities_.push_back(mean_intensities_[static_cast<std::size_t>(neighbour)]);
      }
    const float own_height = mean_heights_[static_cast<std::size_t>(cell)];
    const bool ground = !ground_heights_.empty();
    auto out = wide.row(static_cast<Eigen::Index>(row));
    out[0] = static_cast<float>(seen) / static_cast<float>(window);
    out[1] = seen > 0 ? static_cast<float>(obstacles) / static_cast<float>(seen) : 0.0f;
    out[2] = ground ? own_height - quantile(ground_heights_, 0.5) : 0.0f;
    out[3] = ground ? own_height - quantile(ground_heights_, 0.25) : 0.0f;
    out[4] = ground ? mean_intensities_[static_cast<std::size_t>(cell)] - quantile(ground_intensities_, 0.5) : 0.0f;
  }
}

} // namespace pcl_terrain
