// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The demo's bundled models are what their documented command trains, byte for byte.
#include "file_text.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(BundledModels, RetrainingWithSamplesModelsTrainShGivesTheSameBytes)
{
  const fs::path models = fs::path(PCL_TERRAIN_SAMPLES_DIR) / "models";
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& out = scratch.path();
  const std::string command = "bash " + (models / "train.sh").string() + " " + PCL_TERRAIN_TOOL + " " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* model : {"campus_lidar.forest", "campus_lbp.forest"}) {
    const std::string bundled = pcl_terrain_test::fileText(models / model), retrained = pcl_terrain_test::fileText(out / model);
    ASSERT_FALSE(bundled.empty()) << model;
    EXPECT_EQ(retrained.size(), bundled.size()) << model;
    EXPECT_TRUE(retrained == bundled) << model << " differs from what samples/models/train.sh trains";
  }
}

} // namespace
