// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The demo's bundled models are what their documented command trains, byte for byte.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string
bytesOf(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BundledModels, RetrainingWithSamplesModelsTrainShGivesTheSameBytes)
{
  const fs::path models = fs::path(PCL_TERRAIN_SAMPLES_DIR) / "models";
  const fs::path out = fs::temp_directory_path() / ("pcl_terrain_bundled_models_" + std::to_string(::getpid()));
  const std::string command = "bash " + (models / "train.sh").string() + " " + PCL_TERRAIN_TOOL + " " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* model : {"campus_lidar.forest", "campus_lbp.forest"}) {
    const std::string bundled = bytesOf(models / model), retrained = bytesOf(out / model);
    ASSERT_FALSE(bundled.empty()) << model;
    EXPECT_EQ(retrained.size(), bundled.size()) << model;
    EXPECT_TRUE(retrained == bundled) << model << " differs from what samples/models/train.sh trains";
  }
  fs::remove_all(out);
}

} // namespace
