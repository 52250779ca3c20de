// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/visualization/localization_image.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vector>

namespace {

using pcl_terrain::LocalizationFrameRecord;
namespace localization_image = pcl_terrain::localization_image;

LocalizationFrameRecord
record(double distance_m, double error_m, double odometry_error_m, bool with_truth)
{
  LocalizationFrameRecord r;
  r.distance_m = distance_m;
  r.error_m = error_m;
  r.odometry_error_m = odometry_error_m;
  if (with_truth)
    r.true_pose = pcl_terrain::Pose2d(distance_m, 0.0, 0.0);
  return r;
}

TEST(ErrorOverDistance, PlotsTheFilterBesideOdometryOverTheFramesWithATruePose)
{
  const std::vector<LocalizationFrameRecord> records{record(0.0, 0.5, 0.1, true), record(1.0, 0.2, 0.4, true),
                                                     record(1.5, 9.0, 9.0, false), record(2.0, 0.1, 0.9, true)};
  const cv::Mat image = localization_image::errorOverDistance(records, "run");
  // The oracle: plot() of the two series by hand, without the frame that has no truth.
  const cv::Mat expected = localization_image::plot(
      {{"with the map (MCL)", {0.0, 1.0, 2.0}, {0.5, 0.2, 0.1}, cv::Scalar(200, 80, 0)},
       {"odometry alone", {0.0, 1.0, 2.0}, {0.1, 0.4, 0.9}, cv::Scalar(0, 0, 200)}},
      "run", "distance driven [m]", "error [m]");
  ASSERT_EQ(image.size(), expected.size());
  EXPECT_EQ(cv::norm(image, expected, cv::NORM_INF), 0.0);
  // The frame without a truth would have raised the error axis to 9 m: the image would differ.
  const cv::Mat with_it = localization_image::plot(
      {{"with the map (MCL)", {0.0, 1.0, 1.5, 2.0}, {0.5, 0.2, 9.0, 0.1}, cv::Scalar(200, 80, 0)}}, "run",
      "distance driven [m]", "error [m]");
  EXPECT_GT(cv::norm(image, with_it, cv::NORM_INF), 0.0);
}

TEST(ErrorOverDistance, SeriesOfUnequalLengthsAreRefusedByName)
{
  EXPECT_EQ(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([] {
              localization_image::plot({{"odometry alone", {0.0, 1.0}, {0.5}, cv::Scalar(0, 0, 200)}}, "t", "x", "y");
            }),
            "[pcl_terrain::localization_image::plot] series 'odometry alone' has 2 x and 1 y values; expected as many");
}

} // namespace
