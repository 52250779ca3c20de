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
PipelineConfig::validate() const
{
  filter.validate("filter.");
  ground.validate("ground.");
  grid.validate("grid.");
}

} // namespace pcl_terrain
