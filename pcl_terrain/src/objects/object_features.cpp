// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/objects/impl/object_features.hpp>

#include <pcl/point_types.h>

namespace pcl_terrain {

std::string
objectFeatureSet(int bins)
{
  check::atLeast("pcl_terrain::objectFeatureSet", "histogram_bins", bins, 1);
  return "object b=" + std::to_string(bins);
}

std::vector<std::string>
objectFeatureNames(int bins)
{
  check::atLeast("pcl_terrain::objectFeatureNames", "histogram_bins", bins, 1);
  std::vector<std::string> names{"length", "width",  "height",   "density",  "i_min",
                                 "i_max",  "i_range", "i_mean", "i_median", "i_sigma"};
  for (int b = 1; b <= bins; ++b)
    names.push_back("h_" + std::to_string(b));
  return names;
}

ModelSchema
objectModelSchema(int bins, const std::vector<std::string>& class_names)
{
  return {objectFeatureSet(bins), objectFeatureNames(bins), class_names};
}

} // namespace pcl_terrain

template class pcl_terrain::ObjectFeatureExtractor<pcl::PointXYZI>;
