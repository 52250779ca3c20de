// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "campus_drive.h"
#include "error_message.h"

#include <pcl_terrain/io/model_io.h>

#include <gtest/gtest.h>

#include <filesystem>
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

TEST(TerrainClassifier, ContextModelGetsTheContextFeaturesOfEachFrameAndSurvivesItsFile)
{
  const CampusDrive& campus = CampusDrive::get();
  const pcl_terrain::LidarFeatureSet set{true, true};
  // Any labels do: those of the campus forest, learnt again from the richer features.
  pcl_terrain::FeatureMatrix samples(0, 27);
  std::vector<int> labels;
  for (std::size_t i = 0; i < campus.frames.size(); i += 5) {
    const auto& frame = campus.frames[i];
    const pcl_terrain::FeatureMatrix x = pcl_terrain::lidarFeatureMatrix(frame, set);
    const std::vector<int> y = campus.lidar_forest.predict(pcl_terrain::FeatureMatrix(frame.features.values));
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      samples.conservativeResize(samples.rows() + 1, Eigen::NoChange);
      samples.row(samples.rows() - 1) = x.row(r);
      labels.push_back(y[static_cast<std::size_t>(r)]);
    }
  }
  const pcl_terrain::ModelSchema schema{"lidar_context_normalized", pcl_terrain::lidarFeatureSetColumns(set),
                                        campus.lidar_forest.schema().class_names};
  pcl_terrain::RandomForestParameters parameters;
  parameters.tree_count = 10;
  const auto forest = pcl_terrain::RandomForest::train(samples, labels, schema, parameters);
  const std::string path = (std::filesystem::temp_directory_path() / "pcl_terrain_context.forest").string();
  pcl_terrain::io::writeForest(path, forest);
  const auto loaded = pcl_terrain::io::readForest(path);
  std::filesystem::remove(path);
  EXPECT_EQ(loaded.schema().feature_set, "lidar_context_normalized");
  EXPECT_EQ(loaded.schema().feature_names, schema.feature_names);

  const TerrainClassifier classifier(loaded);
  const auto& frame = campus.frames[3];
  const TerrainClassification result = classifier.classifyLidar(frame);
  const pcl_terrain::FeatureMatrix p = forest.probabilities(pcl_terrain::lidarFeatureMatrix(frame, set));
  int checked = 0;
  for (std::size_t r = 0; r < frame.features.cells.size(); ++r) {
    const int cell = frame.features.cells[r];
    EXPECT_EQ(result.probabilities.seen[static_cast<std::size_t>(cell)], frame.grid.isClassifiable(cell));
    if (frame.grid.isClassifiable(cell)) {
      EXPECT_EQ(result.probabilities.values.row(cell), p.row(static_cast<Eigen::Index>(r)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(TerrainClassifier, ModelOfAnotherOrIncompleteFeatureSetIsInvalidInput)
{
  pcl_terrain::FeatureMatrix samples = pcl_terrain::FeatureMatrix::Zero(2, 11);
  samples(1, 0) = 1.0f;
  const std::vector<std::string> classes{"a", "b"};
  const auto names = pcl_terrain::lidarFeatureSetColumns({});
  const auto camera = pcl_terrain::RandomForest::train(samples, {0, 1}, {"ltp k=9", names, classes});
  EXPECT_NE(errorMessage<InvalidInput>([&] { TerrainClassifier{camera}; })
                .find("the LiDAR model: feature set 'ltp k=9' is not a LiDAR feature set"),
            std::string::npos);
  // A context set whose file lists only the 11 columns of Eq. 4.4.
  const auto incomplete = pcl_terrain::RandomForest::train(samples, {0, 1}, {"lidar_context", names, classes});
  EXPECT_NE(errorMessage<InvalidInput>([&] { TerrainClassifier{incomplete}; })
                .find("the model expects 11 features (lidar_context); the data have 27"),
            std::string::npos);
}

} // namespace
