// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/mapping/cell_projection.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcl_terrain {

namespace {

constexpr const char* where = "pcl_terrain::CellProjector::project";
// Overlaps below this fraction of a map cell are rounding on coinciding edges, not coverage.
constexpr float min_overlap_fraction = 1e-6f;

void
validateInputs(const GridGeometry& grid, const Eigen::Isometry3d& map_T_ground, const ProbabilityMatrix& probabilities,
               const std::vector<bool>& classified, const TerrainMap& map)
{
  const Eigen::Index cells = static_cast<Eigen::Index>(grid.rows()) * grid.cols();
  if (probabilities.rows() != cells || probabilities.cols() != map.classCount())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] probabilities are " << probabilities.rows() << " x "
                                        << probabilities.cols() << "; expected " << cells << " grid cells x "
                                        << map.classCount() << " map classes");
  if (classified.size() != static_cast<std::size_t>(cells))
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] classified has " << classified.size() << " entries; expected "
                                        << cells << " (one per grid cell)");
  if (!map_T_ground.matrix().allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] map_T_ground is not finite");
  for (Eigen::Index c = 0; c < cells; ++c)
    if (classified[static_cast<std::size_t>(c)]) {
      const auto row = probabilities.row(c);
      if (!row.allFinite() || (row.array() < 0.0f).any() || !(row.sum() > 0.0f)) {
        std::ostringstream values;
        for (Eigen::Index y = 0; y < row.size(); ++y)
          values << (y > 0 ? ", " : "") << row[y];
        PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] probabilities of grid cell " << c << " = (" << values.str()
                                            << "); expected finite values >= 0 with a positive sum");
      }
    }
}

} // namespace

MapObservation
CellProjector::project(const GridGeometry& grid,
                       const Eigen::Isometry3d& map_T_ground,
                       const ProbabilityMatrix& probabilities,
                       const std::vector<bool>& classified,
                       TerrainMap& map) const
{
  validateInputs(grid, map_T_ground, probabilities, classified, map);
  MapObservation observation;
  observation.probabilities.resize(map.classCount(), 0);
  const int rows = grid.rows(), cols = grid.cols();
  std::vector<int> taking_part;
  for (int c = 0; c < rows * cols; ++c)
    if (classified[static_cast<std::size_t>(c)])
      taking_part.push_back(c);
  if (taking_part.empty())
    return observation;

  // Grid corner (r, c) lands on base + r · step_x + c · step_y of the map's xy plane.
  const double s = grid.cell_size;
  const Eigen::Vector2d base = (map_T_ground * Eigen::Vector3d(grid.x_min, grid.y_min, 0.0)).head<2>();
  const Eigen::Vector2d step_x = s * map_T_ground.linear().col(0).head<2>();
  const Eigen::Vector2d step_y = s * map_T_ground.linear().col(1).head<2>();
  auto corner = [&](double r, double c) -> Eigen::Vector2d { return base + r * step_x + c * step_y; };

  Eigen::AlignedBox2d covered;
  for (const int cell : taking_part) {
    const int r = cell / cols, c = cell % cols;
    if (method_ == ProjectionMethod::centre_point)
      covered.extend(corner(r + 0.5, c + 0.5));
    else
      for (const auto& [dr, dc] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}})
        covered.extend(corner(r + dr, c + dc));
  }
  map.grow(covered);

  // The window of map cells under the grid, in coordinates relative to its lower-left corner.
  // Clamped, because a corner on a border may round to just outside the grown map.
  const TerrainMap::Index lo = map.clampedIndex(covered.min()), hi = map.clampedIndex(covered.max());
  const int width = hi.x() - lo.x() + 1, height = hi.y() - lo.y() + 1;
  const Eigen::Vector2d window_origin = map.cellBox(lo).min();
  const double res = map.resolution();
  const int classes = map.classCount();
  Eigen::MatrixXf sums = Eigen::MatrixXf::Zero(classes, width * height);
  std::vector<float> weights(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f);
  auto windowCell = [&](double x, double y, int& wx, int& wy) {
    wx = std::clamp(static_cast<int>(std::floor(x / res)), 0, width - 1);
    wy = std::clamp(static_cast<int>(std::floor(y / res)), 0, height - 1);
  };

  Polygon2f quad(4), piece;
  const float cell_area = static_cast<float>(res * res);
  for (const int cell : taking_part) {
    const int r = cell / cols, c = cell % cols;
    const auto p = probabilities.row(cell).transpose();
    if (method_ == ProjectionMethod::centre_point) {
      const Eigen::Vector2d centre = corner(r + 0.5, c + 0.5) - window_origin;
      int wx, wy;
      windowCell(centre.x(), centre.y(), wx, wy);
      sums.col(wy * width + wx) += p;
      weights[static_cast<std::size_t>(wy * width + wx)] += 1.0f;
      continue;
    }
    quad[0] = (corner(r, c) - window_origin).cast<float>();
    quad[1] = (corner(r + 1, c) - window_origin).cast<float>();
    quad[2] = (corner(r + 1, c + 1) - window_origin).cast<float>();
    quad[3] = (corner(r, c + 1) - window_origin).cast<float>();
    Eigen::AlignedBox2f bounds;
    for (const Eigen::Vector2f& v : quad)
      bounds.extend(v);
    int x0, y0, x1, y1;
    windowCell(bounds.min().x(), bounds.min().y(), x0, y0);
    windowCell(bounds.max().x(), bounds.max().y(), x1, y1);
    for (int wy = y0; wy <= y1; ++wy)
      for (int wx = x0; wx <= x1; ++wx) {
        const Eigen::Vector2f box_lo(static_cast<float>(wx * res), static_cast<float>(wy * res));
        clipToBox(quad, Eigen::AlignedBox2f(box_lo, box_lo + Eigen::Vector2f::Constant(static_cast<float>(res))), piece);
        const float fraction = std::abs(signedArea(piece)) / cell_area; // A_j^i / A_i
        if (fraction < min_overlap_fraction)
          continue;
        sums.col(wy * width + wx) += fraction * p;
        weights[static_cast<std::size_t>(wy * width + wx)] += fraction;
      }
  }

  for (int wy = 0; wy < height; ++wy)
    for (int wx = 0; wx < width; ++wx) {
      const int w = wy * width + wx;
      if (weights[static_cast<std::size_t>(w)] <= 0.0f)
        continue;
      observation.cells.push_back(map.linearIndex(lo + TerrainMap::Index(wx, wy)));
      observation.coverage.push_back(weights[static_cast<std::size_t>(w)]);
    }
  observation.probabilities.resize(classes, static_cast<Eigen::Index>(observation.cells.size()));
  Eigen::Index column = 0;
  for (int w = 0; w < width * height; ++w)
    if (weights[static_cast<std::size_t>(w)] > 0.0f)
      observation.probabilities.col(column++) = sums.col(w) / sums.col(w).sum(); // η of Eq. 6.2
  return observation;
}

const char*
projectionMethodName(ProjectionMethod method)
{
  return method == ProjectionMethod::centre_point ? "centre_point" : "clipped_area";
}

ProjectionMethod
projectionMethodFromName(const std::string& name)
{
  for (const ProjectionMethod method : {ProjectionMethod::clipped_area, ProjectionMethod::centre_point})
    if (name == projectionMethodName(method))
      return method;
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::projectionMethodFromName] projection = " << name
                                          << "; expected clipped_area or centre_point");
}

} // namespace pcl_terrain
