// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The quick start's default input must be what the library generates, so it can be remade.

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

bool
sameFloat(float a, float b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

TEST(SampleFrame, ShippedPcdEqualsTheGeneratorForSeedOne)
{
  const auto shipped = pcl_terrain::io::readCloud(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/data/fx6_campus_frame.pcd");
  pcl_terrain::simulation::AngularScanOptions scan;
  scan.seed = 1;
  const auto generated = pcl_terrain::simulation::scanScene(pcl_terrain::simulation::SyntheticScene::campusPatch(), scan);

  ASSERT_EQ(shipped.cloud->width, generated.cloud.width);
  ASSERT_EQ(shipped.cloud->height, generated.cloud.height);
  ASSERT_EQ(shipped.labels.size(), generated.labels.size());
  EXPECT_EQ(shipped.class_names,
            (std::vector<std::string>{"asphalt", "cobblestones", "grass", "gravel", "tiles", "obstacle"}));
  for (std::size_t i = 0; i < generated.cloud.size(); ++i) {
    const auto& a = (*shipped.cloud)[i];
    const auto& b = generated.cloud[i];
    ASSERT_TRUE(sameFloat(a.x, b.x) && sameFloat(a.y, b.y) && sameFloat(a.z, b.z) && a.intensity == b.intensity)
        << "point " << i;
    ASSERT_EQ(shipped.labels[i], generated.labels[i]) << "point " << i;
  }
}

} // namespace
