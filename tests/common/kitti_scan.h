// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A real KITTI scan for tests and benchmarks, read directly (not through pcl_terrain's io
// module) so that the filter, ground and grid suites do not depend on the reader under test.

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <string>

namespace pcl_terrain_test {

/** \brief Path of SemanticKITTI sequence 00, scan 0 (an HDL-64E scan, about 124 000 points). */
inline std::string
kittiScanPath()
{
  return std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/semantickitti-00-mini/velodyne/000000.bin";
}

/** \brief Reads a KITTI `.bin` scan (float32 records x y z remission) into an unorganized cloud.
 * \param[in] path the file
 * \param[in] stride keep every stride-th point only (1 = all)
 * \return the cloud, or nullptr when the file is absent or its size is not a multiple of a record
 */
inline pcl::PointCloud<pcl::PointXYZI>::Ptr
readKittiScan(const std::string& path, std::size_t stride = 1)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
    return nullptr;
  const auto bytes = static_cast<std::size_t>(file.tellg());
  constexpr std::size_t record = 4 * sizeof(float);
  if (bytes == 0 || bytes % record != 0)
    return nullptr;
  file.seekg(0);
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  cloud->reserve(bytes / record / stride + 1);
  float values[4];
  for (std::size_t i = 0; i < bytes / record; ++i) {
    if (!file.read(reinterpret_cast<char*>(values), record))
      return nullptr;
    if (i % stride != 0)
      continue;
    pcl::PointXYZI point;
    point.x = values[0];
    point.y = values[1];
    point.z = values[2];
    point.intensity = values[3];
    cloud->push_back(point);
  }
  cloud->is_dense = std::all_of(cloud->begin(), cloud->end(),
                                [](const pcl::PointXYZI& p) { return pcl::isXYZFinite(p); });
  return cloud;
}

/** \brief The message of a test that skips because the shared data is absent. */
inline std::string
missingDataMessage(const std::string& path)
{
  return "real data not found at " + path +
         " (set PCL_TERRAIN_SHARED_DATA_DIR to the shared data folder to run this test)";
}

} // namespace pcl_terrain_test
