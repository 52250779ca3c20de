// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pcl_terrain {

namespace {
constexpr float no_data = std::numeric_limits<float>::quiet_NaN();
} // namespace

void
TerrainMapParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::TerrainMapParameters";
  check::atLeast(where, prefix + "classes", static_cast<int>(class_names.size()), 1);
  check::greater(where, prefix + "resolution", resolution, 0.0);
  check::atLeast(where, prefix + "min_cells_x", min_cells_x, 1);
  check::atLeast(where, prefix + "min_cells_y", min_cells_y, 1);
  // Linear indices are int.
  check::inRange(where, prefix + "max_cells", max_cells,
                 static_cast<std::size_t>(min_cells_x) * static_cast<std::size_t>(min_cells_y),
                 static_cast<std::size_t>(std::numeric_limits<int>::max()));
}

TerrainMap::TerrainMap(const TerrainMapParameters& parameters, const Position& centre)
: TerrainMap(parameters,
             centre - 0.5 * parameters.resolution * Position(parameters.min_cells_x, parameters.min_cells_y),
             Size(parameters.min_cells_x, parameters.min_cells_y))
{}

TerrainMap::TerrainMap(const TerrainMapParameters& parameters, const Position& origin, const Size& size)
: parameters_(parameters)
{
  parameters_.validate();
  if (!origin.allFinite())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::TerrainMap] origin = (" << origin.x() << ", " << origin.y()
                                                                                << "); expected finite coordinates");
  if ((size < 1).any() || static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(size.y()) > parameters_.max_cells)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::TerrainMap] size = " << size.x() << " x " << size.y()
                                            << " cells; expected at least 1 x 1 and at most max_cells = "
                                            << parameters_.max_cells << " cells");
  origin_ = origin;
  size_ = Size::Zero();
  resize(size, Index::Zero());
}

TerrainMap::Index
TerrainMap::grow(const Eigen::AlignedBox2d& region)
{
  if (!region.min().allFinite() || !region.max().allFinite() || region.isEmpty())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::TerrainMap::grow] region = [" << region.min().transpose() << "] - ["
                                                                                     << region.max().transpose()
                                                                                     << "]; expected a finite, non-empty box");
  const double s = resolution();
  std::int64_t size[2] = {size_.x(), size_.y()}, added[2] = {0, 0};
  const auto limit = static_cast<std::int64_t>(parameters_.max_cells);
  for (int axis = 0; axis < 2; ++axis) {
    const std::int64_t other = size[1 - axis];
    auto doubling = [&]() {
      if (2 * size[axis] * other > limit)
        PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainMap::grow] covering x in [" << region.min().x() << ", "
                              << region.max().x() << "], y in [" << region.min().y() << ", " << region.max().y()
                              << "] m needs more than max_cells = " << parameters_.max_cells << " cells (map of "
                              << size_.x() << " x " << size_.y() << " cells at " << s << " m from ("
                              << origin_.x() << ", " << origin_.y() << ")); expected a region near the map "
                              << "(is a pose far from the others?)");
      size[axis] *= 2;
    };
    // Lower side: the new half goes below, so the old cells move up by the old size.
    while (region.min()[axis] < origin_[axis] - static_cast<double>(added[axis]) * s) {
      const std::int64_t before = size[axis];
      doubling();
      added[axis] += before;
    }
    // Upper side (half-open cells: a region ending exactly on the border needs the next cell).
    while (region.max()[axis] >= origin_[axis] + static_cast<double>(size[axis] - added[axis]) * s)
      doubling();
  }
  const Index shift(static_cast<int>(added[0]), static_cast<int>(added[1]));
  if (size[0] != size_.x() || size[1] != size_.y()) {
    resize(Size(static_cast<int>(size[0]), static_cast<int>(size[1])), shift);
    ++growth_count_;
  }
  return shift;
}

void
TerrainMap::shrinkToFit()
{
  Index lo(size_.x(), size_.y()), hi(-1, -1);
  for (auto it = begin(); it != end(); ++it)
    if (hasData(it.linearIndex())) {
      lo = lo.min(*it);
      hi = hi.max(*it);
    }
  if ((hi < 0).any())
    lo = hi = Index::Zero();
  resize(hi - lo + 1, -lo);
}

void
TerrainMap::resize(const Size& size, const Index& offset)
{
  const int cells = size.prod(), classes = classCount(), objects = objectClassCount();
  Eigen::MatrixXf class_probabilities = Eigen::MatrixXf::Constant(classes, cells, no_data);
  Eigen::MatrixXf object_probabilities = Eigen::MatrixXf::Constant(objects, cells, no_data);
  Eigen::VectorXf heights = Eigen::VectorXf::Constant(cells, no_data);
  Eigen::VectorXf height_variances = Eigen::VectorXf::Constant(cells, no_data);
  Counts observations = Counts::Zero(cells);
  Eigen::VectorXd stamps = Eigen::VectorXd::Constant(cells, std::numeric_limits<double>::quiet_NaN());

  // Old cell (ix, iy) becomes new cell (ix, iy) + offset; each old row's overlap moves as a block.
  const int x_first = std::max(0, -offset.x()), x_last = std::min(size_.x(), size.x() - offset.x());
  const int y_first = std::max(0, -offset.y()), y_last = std::min(size_.y(), size.y() - offset.y());
  const int run = x_last - x_first;
  for (int iy = y_first; run > 0 && iy < y_last; ++iy) {
    const int from = iy * size_.x() + x_first;
    const int to = (iy + offset.y()) * size.x() + x_first + offset.x();
    class_probabilities.middleCols(to, run) = class_probabilities_.middleCols(from, run);
    object_probabilities.middleCols(to, run) = object_probabilities_.middleCols(from, run);
    heights.segment(to, run) = heights_.segment(from, run);
    height_variances.segment(to, run) = height_variances_.segment(from, run);
    observations.segment(to, run) = observations_.segment(from, run);
    stamps.segment(to, run) = stamps_.segment(from, run);
  }
  class_probabilities_.swap(class_probabilities);
  object_probabilities_.swap(object_probabilities);
  heights_.swap(heights);
  height_variances_.swap(height_variances);
  observations_.swap(observations);
  stamps_.swap(stamps);
  origin_ -= offset.cast<double>().matrix() * resolution();
  size_ = size;
}

bool
TerrainMap::index(const Position& position, Index& index) const
{
  const Eigen::Array2d cell = ((position - origin_).array() / resolution()).floor();
  if (!cell.allFinite() || (cell < 0.0).any() || (cell >= size_.cast<double>()).any())
    return false;
  index = cell.cast<int>();
  return true;
}

void
TerrainMap::crop(const Eigen::AlignedBox2d& window)
{
  if (!window.min().allFinite() || !window.max().allFinite() || (window.min().array() >= window.max().array()).any())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::TerrainMap::crop] window x in [" << window.min().x() << ", "
                          << window.max().x() << "], y in [" << window.min().y() << ", " << window.max().y()
                          << "] m; expected finite bounds with min < max on both axes");
  // Cells [lo, hi]: the first whose square ends past window.min, the last that starts before window.max.
  const Eigen::Array2d lo = ((window.min() - origin_).array() / resolution()).floor();
  const Eigen::Array2d hi = ((window.max() - origin_).array() / resolution()).ceil() - 1.0;
  if ((lo > (size_ - 1).cast<double>()).any() || (hi < 0.0).any())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainMap::crop] window x in [" << window.min().x() << ", "
                          << window.max().x() << "], y in [" << window.min().y() << ", " << window.max().y()
                          << "] m is off the map, which covers x in [" << origin_.x() << ", " << origin_.x() + length().x()
                          << "], y in [" << origin_.y() << ", " << origin_.y() + length().y()
                          << "] m; expected a window overlapping the map");
  const Eigen::Array2d cells = hi - lo + 1.0;
  if (cells.prod() > static_cast<double>(parameters_.max_cells))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainMap::crop] window x in [" << window.min().x() << ", "
                          << window.max().x() << "], y in [" << window.min().y() << ", " << window.max().y() << "] m needs "
                          << cells.x() << " x " << cells.y() << " cells; expected at most max_cells = " << parameters_.max_cells);
  resize(cells.cast<int>(), -lo.cast<int>());
}

TerrainMap::Index
TerrainMap::clampedIndex(const Position& position) const
{
  const Eigen::Array2d cell = ((position - origin_).array() / resolution()).floor();
  return cell.max(0.0).min((size_ - 1).cast<double>()).cast<int>();
}

TerrainMap::Position
TerrainMap::position(const Index& index) const
{
  return origin_ + ((index.cast<double>() + 0.5) * resolution()).matrix();
}

Eigen::AlignedBox2d
TerrainMap::cellBox(const Index& index) const
{
  const Position lo = origin_ + (index.cast<double>() * resolution()).matrix();
  return Eigen::AlignedBox2d(lo, lo + Position::Constant(resolution()));
}

bool
TerrainMap::isInside(const Position& position) const
{
  Index unused;
  return index(position, unused);
}

bool
TerrainMap::hasData(int cell) const
{
  return observations_[cell] > 0 || !std::isnan(heights_[cell]) ||
         (objectClassCount() > 0 && !std::isnan(object_probabilities_(0, cell)));
}

int
TerrainMap::mostProbableClass(int cell) const
{
  if (observations_[cell] == 0)
    return no_class;
  Eigen::Index best = 0;
  class_probabilities_.col(cell).maxCoeff(&best);
  return static_cast<int>(best);
}

std::size_t
TerrainMap::bytesPerCell() const
{
  return sizeof(float) * static_cast<std::size_t>(classCount() + objectClassCount() + 2) + sizeof(std::uint32_t) +
         sizeof(double);
}

} // namespace pcl_terrain
