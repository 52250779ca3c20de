// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "campus_drive.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::TerrainClassification;
using pcl_terrain::TerrainClassifier;
using pcl_terrain_test::CampusDrive;
using pcl_terrain_test::errorMessage;

/** The first frame that has an image. */
std::size_t
frameWithImage(const CampusDrive& campus)
{
  for (std::size_t i = 0; i < campus.drive.frames.size(); ++i)
    if (!campus.drive.frames[i].image.empty())
      return i;
  return 0;
}

void
expectSameClassification(const TerrainClassification& a, const TerrainClassification& b)
{
  EXPECT_EQ(a.probabilities.values, b.probabilities.values);
  EXPECT_EQ(a.probabilities.seen, b.probabilities.seen);
  EXPECT_EQ(a.cellwise, b.cellwise);
  EXPECT_EQ(a.spatial, b.spatial);
  EXPECT_EQ(a.spatial_probabilities, b.spatial_probabilities);
  EXPECT_EQ(a.inference.labels, b.inference.labels);
  EXPECT_EQ(a.lidar_cells, b.lidar_cells);
  EXPECT_EQ(a.camera_cells, b.camera_cells);
  EXPECT_EQ(a.crf_variables, b.crf_variables);
  EXPECT_EQ(a.patches.size(), b.patches.size());
  EXPECT_EQ(a.patch_colours, b.patch_colours);
}

TEST(TerrainClassifier, LidarStepAloneIsTheLidarOnlyClassification)
{
  const CampusDrive& campus = CampusDrive::get();
  const TerrainClassifier classifier(campus.lidar_forest);
  for (std::size_t i = 0; i < campus.frames.size(); i += 10) {
    const TerrainClassification step = classifier.classifyLidar(campus.frames[i]);
    expectSameClassification(step, classifier.classify(campus.frames[i]));
    // Exactly the classifiable cells are seen, each with the forest's own row.
    int seen = 0;
    for (int c = 0; c < campus.frames[i].grid.size(); ++c)
      seen += step.probabilities.seen[static_cast<std::size_t>(c)] ? 1 : 0;
    EXPECT_EQ(seen, step.lidar_cells);
    EXPECT_GT(step.lidar_cells, 20) << i;
    EXPECT_TRUE(step.spatial.empty());
  }
}

TEST(TerrainClassifier, SpatialStepAloneRefinesTheCellwiseResult)
{
  const CampusDrive& campus = CampusDrive::get();
  TerrainClassifier classifier(campus.lidar_forest);
  classifier.setSpatialModel(campus.spatial);
  const auto& frame = campus.frames[20];
  TerrainClassification steps = classifier.classifyLidar(frame);
  const TerrainClassification cellwise = steps;
  classifier.refineSpatially(frame, steps);
  expectSameClassification(steps, classifier.classify(frame));
  // The CRF's variables are the labelled cells; Eq. 6.7 rows sum to 1 and elsewhere the
  // cell-wise rows stay.
  int labelled = 0;
  for (const int label : cellwise.cellwise)
    labelled += label >= 0 ? 1 : 0;
  EXPECT_EQ(steps.crf_variables, labelled);
  EXPECT_EQ(steps.cellwise, cellwise.cellwise);
  for (int c = 0; c < frame.grid.size(); ++c) {
    if (cellwise.cellwise[static_cast<std::size_t>(c)] >= 0) {
      EXPECT_NEAR(steps.spatial_probabilities.row(c).sum(), 1.0f, 1e-5f);
    }
    else {
      EXPECT_EQ(steps.spatial_probabilities.row(c), cellwise.probabilities.values.row(c));
    }
  }
}

TEST(TerrainClassifier, CameraStepAloneFusesTheImage)
{
  const CampusDrive& campus = CampusDrive::get();
  TerrainClassifier classifier(campus.lidar_forest);
  classifier.setCamera(campus.camera);
  classifier.setSpatialModel(campus.spatial);
  const std::size_t i = frameWithImage(campus);
  const auto& frame = campus.frames[i];
  const auto& image = campus.drive.frames[i].image;
  const auto& camera = campus.drive.info.calibration.camera;
  TerrainClassification steps = classifier.classifyLidar(frame);
  const TerrainClassification lidar_only = steps;
  classifier.addCamera(frame, image, camera, steps);
  EXPECT_GT(steps.camera_cells, 0);
  EXPECT_NE(steps.probabilities.values, lidar_only.probabilities.values);
  classifier.refineSpatially(frame, steps);
  expectSameClassification(steps, classifier.classify(frame, image, camera));
  // A frame without image keeps the LiDAR result.
  TerrainClassification no_image = classifier.classifyLidar(frame);
  classifier.addCamera(frame, cv::Mat(), camera, no_image);
  EXPECT_EQ(no_image.probabilities.values, lidar_only.probabilities.values);
  EXPECT_EQ(no_image.camera_cells, 0);
}

TEST(TerrainClassifier, StepsRefuseWhatTheyCannotUse)
{
  const CampusDrive& campus = CampusDrive::get();
  const TerrainClassifier classifier(campus.lidar_forest);
  const auto& frame = campus.frames[0];
  TerrainClassification result = classifier.classifyLidar(frame);
  EXPECT_NE(errorMessage<InvalidInput>([&] { classifier.refineSpatially(frame, result); }).find("no spatial model"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { classifier.addCamera(frame, cv::Mat(), {}, result); })
                .find("neither a camera forest nor a mean_rgb spatial model"),
            std::string::npos);
  TerrainClassifier spatial(campus.lidar_forest);
  spatial.setSpatialModel(campus.spatial);
  TerrainClassification empty;
  EXPECT_NE(errorMessage<InvalidInput>([&] { spatial.refineSpatially(frame, empty); })
                .find("the result has 0 cells; expected the " + std::to_string(frame.grid.size()) + " of this frame's grid"),
            std::string::npos);
}

} // namespace
