// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain train` and `pcl_terrain evaluate` run as a user would, through the built executable.

#include "run_tool.h"
#include "scratch_directory.h"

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

class ClassificationTool : public pcl_terrain_test::ScratchDirectoryTest {
protected:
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

TEST_F(ClassificationTool, TrainsTheRecommendedSetBalancedAndTunedAndTheDissertationsSetOnRequest)
{
  const std::string model = (dir_ / "tuned.forest").string(), report = (dir_ / "tuned.json").string();
  const auto tuned = runTool("train " + sample_frame + " --tile-size 1 --balance --tune --trees 5 -o " + model +
                             " --report " + report);
  ASSERT_EQ(tuned.exit_code, 0) << tuned.output;
  EXPECT_NE(tuned.output.find("Tuning the forest by 3-fold cross-validation over"), npos) << tuned.output;
  EXPECT_NE(tuned.output.find("  chosen: active "), npos) << tuned.output;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("feature_set").get<std::string>(), "lidar_context_wide");
  EXPECT_TRUE(json.at("forest").at("balanced").get<bool>());
  EXPECT_TRUE(json.at("forest").at("tuned").get<bool>());
  EXPECT_EQ(json.at("trees").get<int>(), 5);
  // The scan's own cells through the context model and the classify command.
  const auto classify = runTool("classify " + sample_frame + " -m " + model + " -o " + (dir_ / "cls").string());
  EXPECT_EQ(classify.exit_code, 0) << classify.output;
  const std::string plain = (dir_ / "plain.json").string();
  ASSERT_EQ(runTool("train " + sample_frame + " -f lidar --trees 5 -o " + (dir_ / "plain.forest").string() +
                    " --report " + plain)
                .exit_code,
            0);
  std::ifstream plain_in(plain);
  EXPECT_EQ(nlohmann::json::parse(plain_in).at("feature_set").get<std::string>(), "lidar");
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
  // A cloud without -f gives the recommended LiDAR set.
  EXPECT_NE(mismatch.output.find("no inputs for feature set 'lidar_context_wide'"), npos) << mismatch.output;
}

TEST_F(ClassificationTool, TrainOnImageFoldersWithoutFeaturesUsesTheRecommendedCameraSet)
{
  const std::string textures = textureFolder(4);
  const std::string model = (dir_ / "textures.forest").string();
  const auto train = runTool("train " + textures + " --trees 5 -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  EXPECT_NE(train.output.find("8 samples (colour_texture, 98 features)"), npos) << train.output;
  // The model carries the set: evaluating it describes the test images the same way.
  const auto test = runTool("evaluate --model " + model + " --test " + textures);
  ASSERT_EQ(test.exit_code, 0) << test.output;
  EXPECT_NE(test.output.find("colour_texture) on a separate test set"), npos) << test.output;
  // The dissertation's sets keep their names; a cloud without -f gets the recommended LiDAR set.
  EXPECT_NE(runTool("train " + textures + " -f ltp --trees 5 -o " + model).output.find("(ltp k=9, 512 features)"), npos);
  const auto cloud = runTool("train " + sample_frame + " --trees 5 -o " + model);
  EXPECT_NE(cloud.output.find("(lidar_context_wide, 32 features)"), npos) << cloud.output;
  const auto unknown = runTool("train " + textures + " -f hsv -o " + model);
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("hsv not in {lidar,lidar_normalized,lidar_context,lidar_context_normalized,"
                                "lidar_context_wide,lbp,ltp,tsurf,mean_rgb,colour,opponent_lbp,lbp_riu2,colour_texture,"
                                "colour_texture_tsurf,colour_texture_rectified}"),
            npos)
      << unknown.output;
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

TEST_F(ClassificationTool, ClassifiesADriveWithTheCameraFusedAndShowsItOverTheImage)
{
  const std::string drive = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  const std::string config = " -c " + std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/fx6_dataset2.yaml";
  const std::string lidar = (dir_ / "lidar.forest").string(), camera = (dir_ / "ltp.forest").string();
  const std::string classes = " --classes asphalt,cobblestones --trees 10";
  ASSERT_EQ(runTool("train " + drive + config + classes + " -o " + lidar).exit_code, 0);
  const auto train_camera = runTool("train " + drive + config + classes + " -f ltp -o " + camera);
  ASSERT_EQ(train_camera.exit_code, 0) << train_camera.output;

  const fs::path out = dir_ / "fused";
  const auto classify = runTool("classify " + drive + " -m " + lidar + " --camera-model " + camera + config +
                                " --fusion max -o " + out.string());
  ASSERT_EQ(classify.exit_code, 0) << classify.output;
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["camera_model"]["fusion"], "max");
  int with_image = 0;
  for (const auto& frame : report["frames"]) {
    ASSERT_EQ(frame["status"], "ok") << frame.dump();
    if (frame["outputs"].contains("camera_png")) {
      ++with_image;
      EXPECT_GT(frame["camera_cells"].get<int>(), 50) << frame["input"];
      const cv::Mat overlay = cv::imread(frame["outputs"]["camera_png"].get<std::string>());
      EXPECT_EQ(overlay.cols, 640);
      EXPECT_GT(overlay.rows, 480); // the image below a title bar, above the legend
    }
    else
      EXPECT_EQ(frame["camera_cells"].get<int>(), 0);
  }
  std::ifstream frames_csv(drive + "/frames.csv");
  int images = 0;
  for (std::string line; std::getline(frames_csv, line);)
    images += line.find(".png") != npos ? 1 : 0;
  EXPECT_EQ(with_image, images);

  // A camera model whose probability columns are other classes (here: the same in another order)
  // cannot be fused.
  const std::string swapped = (dir_ / "swapped.forest").string();
  ASSERT_EQ(runTool("train " + drive + config + " --classes cobblestones,asphalt --trees 5 -f ltp -o " + swapped).exit_code, 0);
  const auto other_classes = runTool("classify " + drive + " -m " + lidar + " --camera-model " + swapped + " -o " + out.string());
  EXPECT_EQ(other_classes.exit_code, 1);
  EXPECT_NE(other_classes.output.find("the camera model's classes differ"), npos) << other_classes.output;
  const auto lidar_as_camera = runTool("classify " + drive + " -m " + lidar + " --camera-model " + lidar + " -o " + out.string());
  EXPECT_EQ(lidar_as_camera.exit_code, 1);
  EXPECT_NE(lidar_as_camera.output.find("not of camera features"), npos) << lidar_as_camera.output;

  // An image of another size than the calibration fails its frame only.
  const fs::path copy = dir_ / "drive";
  fs::copy(drive, copy, fs::copy_options::recursive);
  cv::imwrite((copy / "frames" / "000000.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(90)));
  const auto small = runTool("classify " + copy.string() + " -m " + lidar + " --camera-model " + camera + config +
                             " --no-png -o " + out.string() + " --report " + (dir_ / "small.json").string());
  EXPECT_EQ(small.exit_code, 1);
  EXPECT_NE(small.output.find("320"), npos) << small.output;
  std::ifstream small_in(dir_ / "small.json");
  const auto small_report = nlohmann::json::parse(small_in);
  EXPECT_EQ(small_report["failed"], 1);
  EXPECT_EQ(small_report["frames"][0]["status"], "failed");
  EXPECT_EQ(small_report["frames"][1]["status"], "ok");
}

} // namespace
