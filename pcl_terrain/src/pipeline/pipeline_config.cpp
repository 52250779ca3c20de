// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/pipeline/pipeline_config.h>

namespace pcl_terrain {

void
FilterStageParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::FilterStageParameters";
  check::greater(where, prefix + "radius", radius, 0.0f);
  check::atLeast(where, prefix + "min_neighbours", min_neighbours, 0);
}

void
GridStageParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::GridStageParameters";
  geometry.validate(prefix);
  check::greater(where, prefix + "obstacle_height", obstacle_height, 0.0f);
  check::atLeast(where, prefix + "min_points", min_points, 1);
}

void
MapStageParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::MapStageParameters";
  check::greater(where, prefix + "resolution", resolution, 0.0f);
  check::atLeast(where, prefix + "max_cells", max_cells, 1);
  check::inRange(where, prefix + "min_probability", min_probability, 0.0f, 0.5f);
}

void
PipelineConfig::validate() const
{
  filter.validate("filter.");
  ground.validate("ground.");
  grid.validate("grid.");
  map.validate("map.");
  elevation.validate("elevation.");
}

} // namespace pcl_terrain
