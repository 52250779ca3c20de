// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain train` and `pcl_terrain evaluate` run as a user would, through the built executable.

#include "run_tool.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
constexpr auto npos = std::string::npos;

using pcl_terrain::test::ToolResult;
using pcl_terrain::test::runTool;

const std::string sample_frame = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/data/fx6_campus_frame.pcd";

class ClassificationTool : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("pcl_terrain_cls_tool_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void
  TearDown() override
  {
    fs::remove_all(dir_);
  }
  /** Two texture classes: vertical stripes and seeded noise, `n` crops each. */
  std::string
  textureFolder(int n)
  {
    cv::theRNG().state = 42;
    for (const char* name : {"stripes", "noise"}) {
      fs::create_directories(dir_ / "textures" / name);
      for (int i = 0; i < n; ++i) {
        cv::Mat image(40, 40, CV_8UC3);
        if (std::string(name) == "stripes")
          for (int x = 0; x < 40; ++x)
            image.col(x).setTo(cv::Scalar::all((x / 2 + i) % 2 ? 200 : 40));
        else
          cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
        cv::imwrite((dir_ / "textures" / name / (std::to_string(i) + ".png")).string(), image);
      }
    }
    return (dir_ / "textures").string();
  }
  fs::path dir_;
};

TEST_F(ClassificationTool, TrainThenEvaluateTheModelOnALabelledFrame)
{
  const std::string model = (dir_ / "campus.forest").string();
  const auto train = runTool("train " + sample_frame + " --trees 20 -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  EXPECT_NE(train.output.find("Trained 20 trees"), npos) << train.output;
  ASSERT_TRUE(fs::exists(model));
  const std::string report = (dir_ / "report.json").string();
  const auto evaluate = runTool("evaluate --model " + model + " --test " + sample_frame + " -o " + (dir_ / "eval").string() +
                                " --report " + report);
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.output;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_GT(json.at("classification_rate").get<double>(), 0.9); // its own training data
  EXPECT_EQ(json.at("confusion_matrix").size(), json.at("classes").size());
  EXPECT_TRUE(fs::exists(dir_ / "eval" / "confusion.png"));
  EXPECT_TRUE(fs::exists(dir_ / "eval" / "confusion.md"));

  const auto classify = runTool("classify " + sample_frame + " -m " + model + " --save-cloud -o " + (dir_ / "cls").string());
  ASSERT_EQ(classify.exit_code, 0) << classify.output;
  EXPECT_TRUE(fs::exists(dir_ / "cls" / "fx6_campus_frame.classes.png"));
  EXPECT_TRUE(fs::exists(dir_ / "cls" / "fx6_campus_frame.classified.pcd"));
  std::ifstream csv(dir_ / "cls" / "fx6_campus_frame.probabilities.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("cell,row,col,x,y,predicted,p_", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, row))
    ++rows;
  EXPECT_EQ(rows, 28); // the frame's classifiable cells
}

TEST_F(ClassificationTool, CrossValidatesTexturesAndRefusesAModelOfOtherFeatures)
{
  const std::string textures = textureFolder(6);
  const std::string report = (dir_ / "cv.json").string();
  const auto cv = runTool("evaluate " + textures + " -f lbp -k 3 --trees 20 --report " + report);
  ASSERT_EQ(cv.exit_code, 0) << cv.output;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(json.at("classification_rate").get<double>(), 1.0);
  EXPECT_NE(cv.output.find("3-fold cross-validation over 12 groups"), npos) << cv.output;

  const std::string model = (dir_ / "lidar.forest").string();
  ASSERT_EQ(runTool("train " + sample_frame + " --trees 5 -o " + model).exit_code, 0);
  const auto mismatch = runTool("evaluate --model " + model + " --test " + textures);
  EXPECT_EQ(mismatch.exit_code, 1);
  EXPECT_NE(mismatch.output.find("no inputs for feature set 'lidar'"), npos) << mismatch.output;
}

TEST_F(ClassificationTool, BadInputsExitWithClearMessages)
{
  std::ofstream(dir_ / "corrupt.forest") << "PCLTFRST garbage";
  const auto corrupt = runTool("evaluate --model " + (dir_ / "corrupt.forest").string() + " --test " + sample_frame);
  EXPECT_EQ(corrupt.exit_code, 1);
  EXPECT_NE(corrupt.output.find("corrupt.forest"), npos) << corrupt.output;
  const auto missing_class = runTool("train " + sample_frame + " --classes asphalt,lava -o " + (dir_ / "m.forest").string());
  EXPECT_EQ(missing_class.exit_code, 1);
  EXPECT_NE(missing_class.output.find("class 'lava' has no samples"), npos) << missing_class.output;
  const auto usage = runTool("evaluate --model " + (dir_ / "corrupt.forest").string());
  EXPECT_EQ(usage.exit_code, 2) << usage.output;
}

} // namespace
