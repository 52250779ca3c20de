// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <hand_grids.h>

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/grid_output.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::FeatureMatrix;
using pcl_terrain::no_class;

TEST(GridOutput, ProbabilityTableHasARowPerClassifiedCell)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  FeatureMatrix p(3, 2);
  p << 0.25f, 0.75f, 0.5f, 0.5f, 1.0f, 0.0f;
  EXPECT_EQ(pcl_terrain::io::probabilityTableCsv(grid, {1, no_class, 0}, p, {"asphalt", "grass"}, {}, FeatureMatrix()),
            "cell,row,col,x,y,predicted,p_asphalt,p_grass\n"
            "0,0,0,0.5,-1,grass,0.25,0.75\n"
            "2,0,2,0.5,1,asphalt,1,0\n");
}

TEST(GridOutput, ProbabilityTableWithTheCrfAddsItsClassAndProbabilities)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  FeatureMatrix p(3, 2), crf(3, 2);
  p << 0.25f, 0.75f, 0.5f, 0.5f, 1.0f, 0.0f;
  crf << 0.125f, 0.875f, 0.5f, 0.5f, 0.375f, 0.625f;
  EXPECT_EQ(pcl_terrain::io::probabilityTableCsv(grid, {1, no_class, 0}, p, {"asphalt", "grass"}, {1, no_class, 1}, crf),
            "cell,row,col,x,y,predicted,spatial,p_asphalt,p_grass,p_crf_asphalt,p_crf_grass\n"
            "0,0,0,0.5,-1,grass,grass,0.25,0.75,0.125,0.875\n"
            "2,0,2,0.5,1,asphalt,grass,1,0,0.375,0.625\n");
}

TEST(GridOutput, ProbabilityTableRejectsSizesOtherThanTheGrids)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  const FeatureMatrix p = FeatureMatrix::Zero(3, 2);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] {
              pcl_terrain::io::probabilityTableCsv(grid, {0, 0}, p, {"asphalt", "grass"}, {}, FeatureMatrix());
            }).find("2 cell classes and 3 x 2 probabilities; expected 3 and 3 x 2"),
            std::string::npos);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] {
              pcl_terrain::io::probabilityTableCsv(grid, {0, 0, 0}, p, {"asphalt", "grass"}, {0, 0, 0}, FeatureMatrix());
            }).find("3 CRF classes and 0 x 0 CRF probabilities; expected 3 and 3 x 2"),
            std::string::npos);
}

TEST(AtomicFile, FailureMidWriteLeavesTheOldFileAndNoTemporary)
{
  const fs::path dir = fs::temp_directory_path() / ("pcl_terrain_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "report.json";
  pcl_terrain::io::writeTextAtomically(file.string(), "old\n");
  EXPECT_THROW(pcl_terrain::io::writeAtomically(file.string(),
                                                [](const std::string& temporary) {
                                                  std::ofstream(temporary) << "half of the new";
                                                  throw std::runtime_error("disk full");
                                                }),
               std::runtime_error);
  const auto text = [&] {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(text(), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  pcl_terrain::io::writeTextAtomically(file.string(), "new\n");
  EXPECT_EQ(text(), "new\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryIsAnIoErrorNamingThePath)
{
  const std::string path = "/nonexistent_pcl_terrain_dir/report.json";
  const std::string message = pcl_terrain_test::errorMessage<pcl_terrain::IoError>(
      [&] { pcl_terrain::io::writeTextAtomically(path, "text"); });
  EXPECT_NE(message.find("/nonexistent_pcl_terrain_dir/"), std::string::npos) << message;
}

} // namespace
