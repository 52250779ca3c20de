// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <scratch_directory.h>

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/image_io.h>
#include <pcl_terrain/training/training_data.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::InvalidInput;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

class TrainingData : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  std::string
  writeCsv(const std::string& name, const std::vector<std::string>& rows)
  {
    std::ofstream out(dir_ / name);
    out << "cell,row,col,x,y,h_max,h_sigma,i_min,i_max,i_range,i_mean,i_median,i_sigma,distance,incidence_angle,n_points,"
           "obstacle,classifiable,ground_truth\n";
    for (const auto& row : rows)
      out << row << "\n";
    return (dir_ / name).string();
  }
};

TEST_F(TrainingData, CellTableRowsBecomeSamplesGroupedByFileOrTile)
{
  const std::string a = writeCsv("a.csv", {"0,0,0,0.1,0.1,0.02,0.01,5,9,4,7,7,1,1,0.5,12,0,1,asphalt",
                                           "1,0,1,0.1,0.3,0.03,0.01,5,9,4,7,7,1,1,0.5,12,0,1,grass",
                                           "2,0,2,0.1,0.5,0.5,0.01,5,9,4,7,7,1,1,0.5,12,1,0,obstacle",
                                           "3,0,3,0.1,0.7,0.03,0.01,5,9,4,7,7,1,1,0.5,12,0,1,"});
  const std::string b = writeCsv("b.csv", {"0,0,0,5.1,0.1,0.02,0.01,5,9,4,7,7,1,1,0.5,12,0,1,asphalt"});
  const auto samples = pcl_terrain::training::loadTrainingData({a, b}, {});
  ASSERT_EQ(samples.size(), 3); // the obstacle and the unlabelled cell are left out
  EXPECT_EQ(samples.schema.feature_set, "lidar");
  EXPECT_EQ(samples.schema.class_names, (std::vector<std::string>{"asphalt", "grass"}));
  EXPECT_EQ(samples.labels, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(samples.groups, (std::vector<int>{0, 0, 1}));
  EXPECT_FLOAT_EQ(samples.values(1, 0), 0.03f);
  EXPECT_FLOAT_EQ(samples.values(0, 10), 12.0f);
  pcl_terrain::training::TrainingDataOptions context;
  context.features = "lidar_context";
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { pcl_terrain::training::loadTrainingData({a, b}, context); })
                .find("feature set 'lidar_context': cell tables (.csv) hold the 11 features of Eq. 4.4 only; expected "
                      "-f lidar, or the clouds instead of the tables"),
            std::string::npos);
  pcl_terrain::training::TrainingDataOptions tiles;
  tiles.tile_size_m = 4.0f;
  const auto tiled = pcl_terrain::training::loadTrainingData({a, b}, tiles);
  EXPECT_EQ(tiled.group_names, (std::vector<std::string>{"tile(0,0)", "tile(1,0)"}));
}

TEST_F(TrainingData, EmptySetMissingClassAndCorruptRowsAreClearErrors)
{
  const std::string empty = writeCsv("empty.csv", {"2,0,2,0.1,0.5,0.5,0.01,5,9,4,7,7,1,1,0.5,12,1,0,obstacle"});
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::training::loadTrainingData({empty}, {}); }).find("empty training set"),
            npos);
  const std::string one = writeCsv("one.csv", {"0,0,0,0.1,0.1,0.02,0.01,5,9,4,7,7,1,1,0.5,12,0,1,asphalt"});
  pcl_terrain::training::TrainingDataOptions options;
  options.classes = {"asphalt", "gravel"};
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::training::loadTrainingData({one}, options); })
                .find("class 'gravel' has no samples"),
            npos);
  // A corrupt file is reported and skipped, naming file and line; the others still load.
  const std::string bad = writeCsv("bad.csv", {"0,0,0,0.1,0.1,abc,0.01,5,9,4,7,7,1,1,0.5,12,0,1,asphalt"});
  std::string reported;
  const auto samples = pcl_terrain::training::loadTrainingData(
      {bad, one}, {}, [&](const std::string&, int, const std::string& error) { reported += error; });
  EXPECT_EQ(samples.size(), 1);
  EXPECT_NE(reported.find("bad.csv:2: column 'h_max' = 'abc'; expected a finite number"), npos);
  std::ofstream(dir_ / "foreign.csv") << "a,b,c\n1,2,3\n";
  reported.clear();
  EXPECT_THROW(pcl_terrain::training::loadTrainingData({(dir_ / "foreign.csv").string()}, {},
                                                 [&](const std::string&, int, const std::string& e) { reported += e; }),
               InvalidInput);
  EXPECT_NE(reported.find("no column 'h_max'"), npos);
}

TEST_F(TrainingData, ImageFoldersGiveOneSamplePerImageAndClassMapMergesFolders)
{
  for (const char* name : {"sett", "cobblestone", "grass"}) {
    fs::create_directories(dir_ / "images" / name);
    for (int i = 0; i < 2; ++i) {
      cv::Mat image(24, 32, CV_8UC3);
      cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
      // A PNG written under a .jpg name: images are decoded by content.
      cv::imwrite((dir_ / "images" / name / ("crop" + std::to_string(i) + ".png")).string(), image);
      fs::rename(dir_ / "images" / name / ("crop" + std::to_string(i) + ".png"),
                 dir_ / "images" / name / ("crop" + std::to_string(i) + ".jpg"));
    }
  }
  std::ofstream(dir_ / "images" / "grass" / "broken.png") << "not an image";
  pcl_terrain::training::TrainingDataOptions options;
  options.features = "ltp";
  options.class_map = {{"sett", "cobblestones"}, {"cobblestone", "cobblestones"}};
  int failures = 0;
  const auto samples = pcl_terrain::training::loadTrainingData(
      {(dir_ / "images").string()}, options,
      [&](const std::string&, int, const std::string& error) { failures += !error.empty(); });
  EXPECT_EQ(failures, 1);
  EXPECT_EQ(samples.size(), 6);
  EXPECT_EQ(samples.schema.feature_set, "ltp k=9");
  EXPECT_EQ(samples.values.cols(), 512);
  EXPECT_EQ(samples.schema.class_names, (std::vector<std::string>{"cobblestones", "grass"}));
  EXPECT_EQ(samples.group_names.size(), 6u); // one group per image
  options.features = "lidar";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::training::loadTrainingData({(dir_ / "images").string()}, options); })
                .find("no inputs for feature set 'lidar'"),
            npos);
}

TEST_F(TrainingData, ImageClassFoldersDefaultToTheRecommendedCameraSet)
{
  fs::create_directories(dir_ / "images" / "grass");
  cv::Mat crop(16, 16, CV_8UC3);
  cv::randu(crop, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::imwrite((dir_ / "images" / "grass" / "a.png").string(), crop);
  fs::create_directories(dir_ / "clouds");
  const std::string images = (dir_ / "images").string(), clouds = (dir_ / "clouds").string();
  EXPECT_TRUE(pcl_terrain::training::isImageClassFolders(images));
  EXPECT_FALSE(pcl_terrain::training::isImageClassFolders(clouds)); // no subfolder
  EXPECT_FALSE(pcl_terrain::training::isImageClassFolders((dir_ / "images" / "grass" / "a.png").string()));
  EXPECT_EQ(pcl_terrain::training::defaultFeatureSet({images}), "colour_texture");
  EXPECT_EQ(pcl_terrain::training::defaultFeatureSet({images, clouds}), pcl_terrain::training::TrainingDataOptions().features);
  EXPECT_EQ(pcl_terrain::training::defaultFeatureSet({}), pcl_terrain::training::TrainingDataOptions().features);
  pcl_terrain::training::TrainingDataOptions options;
  options.features = pcl_terrain::training::defaultFeatureSet({images});
  const auto samples = pcl_terrain::training::loadTrainingData({images}, options);
  EXPECT_EQ(samples.schema.feature_set, "colour_texture");
  EXPECT_EQ(samples.values.cols(), pcl_terrain::imageFeatureLength(pcl_terrain::ImageFeatureType::colour_texture));
}

TEST_F(TrainingData, ImagesAboveThePixelBudgetAreRefusedBeforeDecoding)
{
  // A PNG and a JPEG header declaring 20000 x 20000 pixels: 1.2 GB decoded, refused from 33 bytes.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0, 0x4E, 0x20, 0, 0, 0x4E, 0x20, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  const unsigned char jpeg[] = {0xFF, 0xD8, 0xFF, 0xE0, 0, 4, 0, 0, 0xFF, 0xC0, 0, 17, 8, 0x4E, 0x20, 0x4E, 0x20, 3};
  for (const auto& [name, bytes, size] :
       {std::make_tuple("huge.png", png, sizeof(png)), std::make_tuple("huge.jpg", jpeg, sizeof(jpeg))}) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes), static_cast<std::streamsize>(size));
    EXPECT_EQ(errorMessage<InvalidInput>([&] { pcl_terrain::io::readImage(path); }),
              path + ": 20000 x 20000 = 400000000 pixels; expected at most 67108864 (raise max_image_pixels)");
  }
  // The budget is the caller's: a real 8 x 8 image against 50 pixels.
  const std::string small = (dir_ / "small.png").string();
  cv::imwrite(small, cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(pcl_terrain::io::readImage(small).cols, 8);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { pcl_terrain::io::readImage(small, 50); }),
            small + ": 8 x 8 = 64 pixels; expected at most 50 (raise max_image_pixels)");
}

TEST(TrainingDataDrive, EmbeddedDriveGivesLidarCellsPerFrameAndImageCellsOfCameraFrames)
{
  const std::string drive = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  const auto info = pcl_terrain::io::readDriveInfo(drive);
  const auto lidar = pcl_terrain::training::loadTrainingData({drive}, {});
  EXPECT_GT(lidar.size(), 100);
  // Without a feature set, a drive gives the recommended LiDAR set; -f lidar the 11 of Eq. 4.4.
  EXPECT_EQ(lidar.schema.feature_set, pcl_terrain::recommended_lidar_feature_set);
  EXPECT_EQ(lidar.schema.feature_names,
            pcl_terrain::lidarFeatureSetColumns(pcl_terrain::lidarFeatureSetFromName(lidar.schema.feature_set, "test")));
  pcl_terrain::training::TrainingDataOptions eq_4_4;
  eq_4_4.features = "lidar";
  const auto dissertation = pcl_terrain::training::loadTrainingData({drive}, eq_4_4);
  EXPECT_EQ(dissertation.values.cols(), 11);
  EXPECT_EQ(dissertation.size(), lidar.size());
  EXPECT_EQ(dissertation.values, pcl_terrain::FeatureMatrix(lidar.values.leftCols(11)));
  EXPECT_EQ(lidar.group_names.size(), info.frames.size()); // one group per frame
  for (const auto& name : lidar.schema.class_names)
    EXPECT_NE(std::find(info.class_names.begin(), info.class_names.end(), name), info.class_names.end());
  pcl_terrain::training::TrainingDataOptions options;
  options.features = "ltp";
  const auto image = pcl_terrain::training::loadTrainingData({drive}, options);
  std::size_t camera_frames = 0;
  for (const auto& frame : info.frames)
    camera_frames += !frame.image_file.empty();
  EXPECT_EQ(image.group_names.size(), camera_frames);
  EXPECT_EQ(image.values.cols(), 512);
  EXPECT_GT(image.size(), 50);
}

TEST(GroupFolds, EveryGroupInOneFoldAndFoldsBalanced)
{
  const auto folds = pcl_terrain::groupFolds(23, 5);
  std::vector<int> sizes(5, 0);
  for (const int f : folds)
    ++sizes[static_cast<std::size_t>(f)];
  EXPECT_EQ(*std::max_element(sizes.begin(), sizes.end()) - *std::min_element(sizes.begin(), sizes.end()), 1);
  EXPECT_NE(errorMessage<InvalidInput>([] { pcl_terrain::groupFolds(3, 5); }).find("at least 5 groups"), npos);
}

TEST(CrossValidate, TestFoldsNeverShareAGroupWithTraining)
{
  pcl_terrain::SampleSet samples;
  samples.schema = {"test", {"f"}, {"a", "b"}};
  samples.values.resize(40, 1);
  for (int i = 0; i < 40; ++i) {
    samples.values(i, 0) = static_cast<float>(i);
    samples.labels.push_back(i % 2);
    samples.groups.push_back(i / 4); // 10 groups of 4 samples
  }
  for (int g = 0; g < 10; ++g)
    samples.group_names.push_back("g" + std::to_string(g));
  int calls = 0;
  const auto confusion = pcl_terrain::crossValidate(samples, 5, [&](const pcl_terrain::SampleSet& train, const pcl_terrain::FeatureMatrix& test) {
    ++calls;
    for (Eigen::Index i = 0; i < test.rows(); ++i) {
      const int group = static_cast<int>(test(i, 0)) / 4;
      EXPECT_EQ(std::find(train.groups.begin(), train.groups.end(), group), train.groups.end());
    }
    return std::vector<int>(static_cast<std::size_t>(test.rows()), 0);
  });
  EXPECT_EQ(calls, 5);
  EXPECT_DOUBLE_EQ(confusion.counts().sum(), 40.0);
  EXPECT_DOUBLE_EQ(confusion.classificationRate(), 0.5); // class a all right, class b all wrong
  const std::string table = pcl_terrain::confusionMarkdown(confusion, {"a", "b"});
  EXPECT_NE(table.find("| a | 20 | 0 | 20 | 100.0 |"), npos);
  EXPECT_NE(table.find("Classification rate (mean per-class true-positive rate): 50.0 %"), npos);
}

} // namespace
