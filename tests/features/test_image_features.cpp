// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "three_by_three.h"

#include <error_message.h>

#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

using pcl_terrain_test::threeByThree;

TEST(LbpHistogram, HandComputedPattern)
{
  float h[256];
  pcl_terrain::lbpHistogram(threeByThree(), cv::Rect(0, 0, 3, 3), cv::Mat(), h);
  // p >= c: right (bit 0), below (bit 2), left (bit 4), above (bit 6) → 1 + 4 + 16 + 64 = 85.
  for (int i = 0; i < 256; ++i)
    EXPECT_FLOAT_EQ(h[i], i == 85 ? 1.0f : 0.0f) << i;
}

TEST(LtpHistogram, HandComputedUpperAndLowerPatterns)
{
  float h[512];
  pcl_terrain::ltpHistogram(threeByThree(), cv::Rect(0, 0, 3, 3), cv::Mat(), 2, h);
  // p − c > 2: left (9) → bit 4 = 16. p − c < −2: below left 0, above left 1, above right 2 →
  // bits 3, 5, 7 = 168; below right (4, −1) is within ±k and in neither.
  for (int i = 0; i < 512; ++i)
    EXPECT_FLOAT_EQ(h[i], i == 16 || i == 256 + 168 ? 1.0f : 0.0f) << i;
}

TEST(LtpHistogram, ZeroThresholdUpperIsLbpWithoutEquality)
{
  // With k = 0 the upper pattern is p > c, so a flat image gives pattern 0 in both halves.
  const cv::Mat flat(10, 12, CV_8U, cv::Scalar(77));
  float h[512];
  pcl_terrain::ltpHistogram(flat, cv::Rect(0, 0, 12, 10), cv::Mat(), 0, h);
  EXPECT_FLOAT_EQ(h[0], 1.0f);
  EXPECT_FLOAT_EQ(h[256], 1.0f);
  float lbp[256];
  pcl_terrain::lbpHistogram(flat, cv::Rect(0, 0, 12, 10), cv::Mat(), lbp);
  EXPECT_FLOAT_EQ(lbp[255], 1.0f); // p >= c everywhere
}

TEST(LbpHistogram, MaskSelectsPixelsAndHistogramIsNormalized)
{
  std::mt19937 rng{42};
  cv::Mat grey(20, 30, CV_8U);
  cv::randu(grey, 0, 256);
  cv::Mat mask = cv::Mat::zeros(10, 10, CV_8U);
  mask.at<std::uint8_t>(2, 3) = 255;
  mask.at<std::uint8_t>(7, 8) = 255;
  float h[256];
  pcl_terrain::lbpHistogram(grey, cv::Rect(5, 5, 10, 10), mask, h);
  float single[256];
  pcl_terrain::lbpHistogram(grey, cv::Rect(8, 7, 1, 1), cv::Mat(), single);
  float other[256];
  pcl_terrain::lbpHistogram(grey, cv::Rect(13, 12, 1, 1), cv::Mat(), other);
  float sum = 0.0f;
  for (int i = 0; i < 256; ++i) {
    EXPECT_FLOAT_EQ(h[i], 0.5f * (single[i] + other[i]));
    sum += h[i];
  }
  EXPECT_FLOAT_EQ(sum, 1.0f);
}

TEST(TsurfDescriptor, HorizontalRampGivesEqualDxInEverySubregion)
{
  cv::Mat grey(200, 200, CV_8U);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x)
      grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(x);
  cv::Mat integral;
  cv::integral(grey, integral, CV_32S);
  float d[64];
  pcl_terrain::tsurfDescriptor(integral, {100.0f, 100.0f}, 3.0f, false, d);
  // dx = 2 s³ at every sample, dy = 0: each subregion is (25·2s³, 0, 25·2s³, 0) before scaling
  // to unit length, so the 32 non-zero values are 1/√32.
  for (int r = 0; r < 16; ++r) {
    EXPECT_NEAR(d[4 * r + 0], 1.0f / std::sqrt(32.0f), 1e-6f);
    EXPECT_NEAR(d[4 * r + 1], 0.0f, 1e-6f);
    EXPECT_NEAR(d[4 * r + 2], 1.0f / std::sqrt(32.0f), 1e-6f);
    EXPECT_NEAR(d[4 * r + 3], 0.0f, 1e-6f);
  }
  // Transposed (a vertical ramp), the responses move to dy; a decreasing ramp flips Σdx only.
  cv::Mat transposed, flipped;
  cv::transpose(grey, transposed);
  cv::integral(transposed, integral, CV_32S);
  pcl_terrain::tsurfDescriptor(integral, {100.0f, 100.0f}, 3.0f, false, d);
  EXPECT_NEAR(d[1], 1.0f / std::sqrt(32.0f), 1e-6f);
  EXPECT_NEAR(d[0], 0.0f, 1e-6f);
  cv::flip(grey, flipped, 1);
  cv::integral(flipped, integral, CV_32S);
  pcl_terrain::tsurfDescriptor(integral, {100.0f, 100.0f}, 3.0f, false, d);
  EXPECT_NEAR(d[0], -1.0f / std::sqrt(32.0f), 1e-6f);
  EXPECT_NEAR(d[2], 1.0f / std::sqrt(32.0f), 1e-6f);
}

TEST(TsurfDescriptor, GaussianWeightingIsSymmetricAndFlatImageGivesZeros)
{
  cv::Mat grey(200, 200, CV_8U);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x)
      grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(x);
  cv::Mat integral;
  cv::integral(grey, integral, CV_32S);
  float d[64];
  pcl_terrain::tsurfDescriptor(integral, {100.0f, 100.0f}, 2.0f, true, d);
  // Subregion (i, j) and its mirror (3 − i, 3 − j) weigh the same responses.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(d[4 * (i * 4 + j)], d[4 * ((3 - i) * 4 + (3 - j))], 1e-6f);
  EXPECT_GT(d[4 * 5], d[0]); // inner subregions weigh more than corners
  const cv::Mat flat(200, 200, CV_8U, cv::Scalar(40));
  cv::integral(flat, integral, CV_32S);
  pcl_terrain::tsurfDescriptor(integral, {100.0f, 100.0f}, 2.0f, true, d);
  for (float v : d)
    EXPECT_EQ(v, 0.0f);
}

/** 200 × 200 image of uniform noise (seeded), the context around a patch. */
cv::Mat
noise(unsigned seed)
{
  std::mt19937 rng{seed};
  std::uniform_int_distribution<int> grey(0, 255);
  cv::Mat image(200, 200, CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(grey(rng));
  return image;
}

/** TSURF of one patch (centre at its middle) through the extractor. */
Eigen::VectorXf
tsurfOfPatch(const cv::Mat& grey, const cv::Rect& bounds, float sigma, bool isolated)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = pcl_terrain::ImageFeatureType::tsurf;
  parameters.tsurf_scale = sigma;
  parameters.tsurf_gaussian = false;
  parameters.tsurf_isolated = isolated;
  pcl_terrain::CellPatch patch;
  patch.bounds = bounds;
  patch.centre = {bounds.x + 0.5f * bounds.width, bounds.y + 0.5f * bounds.height};
  return pcl_terrain::ImageCellFeatureExtractor(parameters).computePatches(grey, {patch}).row(0).transpose();
}

TEST(TsurfDescriptor, IsolatedFlatPatchGivesZerosWhateverSurroundsIt)
{
  // A flat patch of grey 60 in noise: cut out, the image is flat (fill = its mean 60), so every
  // wavelet gives 0; with its context the noise and the patch border respond.
  const cv::Rect square(80, 80, 40, 40);
  for (const unsigned seed : {1u, 2u}) {
    cv::Mat grey = noise(seed);
    grey(square).setTo(60);
    EXPECT_TRUE(tsurfOfPatch(grey, square, 3.0f, true).isZero());
    EXPECT_GT(tsurfOfPatch(grey, square, 3.0f, false).norm(), 0.99f);
  }
  cv::Mat grey = noise(3);
  grey(square).setTo(60);
  const cv::Mat isolated = pcl_terrain::isolatedPatchImage(grey, square, cv::Mat());
  EXPECT_EQ(cv::countNonZero(isolated != 60), 0);
  EXPECT_EQ(pcl_terrain::imageFeatureSetName({pcl_terrain::ImageFeatureType::tsurf, 9, 30.0f, true, true}),
            "tsurf sigma=30 isolated");
  EXPECT_EQ(pcl_terrain::imageFeatureSetName({pcl_terrain::ImageFeatureType::tsurf, 9, 30.0f, false, true}),
            "tsurf sigma=30 flat isolated");
}

TEST(TsurfDescriptor, IsolatedStepEdgeHandComputed)
{
  // Patch [90, 110)², left half 0, right half 200, in noise. σ = 1: samples at x, y ∈
  // {91 … 100, 100 … 109} (offsets (2j − 19)/2 truncated), wavelets [x − 1, x + 1) all inside the
  // patch. Only the samples at x = 100 (j = 9, 10) straddle the step: dx = 2·200 − 2·0 = 400, dy = 0.
  // Subregion columns 1 (j = 9) and 2 (j = 10) of each of the 4 subregion rows get 5 such samples:
  // Σdx = Σ|dx| = 2000, 16 equal values → 1/√16 = 0.25 each after scaling, the rest 0.
  const cv::Rect square(90, 90, 20, 20);
  cv::Mat grey = noise(4);
  grey(cv::Rect(90, 90, 10, 20)).setTo(0);
  grey(cv::Rect(100, 90, 10, 20)).setTo(200);
  const Eigen::VectorXf d = tsurfOfPatch(grey, square, 1.0f, true);
  for (int r = 0; r < 16; ++r) {
    const bool step = r % 4 == 1 || r % 4 == 2;
    EXPECT_NEAR(d[4 * r + 0], step ? 0.25f : 0.0f, 1e-6f) << r;
    EXPECT_NEAR(d[4 * r + 1], 0.0f, 1e-6f) << r;
    EXPECT_NEAR(d[4 * r + 2], step ? 0.25f : 0.0f, 1e-6f) << r;
    EXPECT_NEAR(d[4 * r + 3], 0.0f, 1e-6f) << r;
  }
  // Inside the patch the context does not matter even without isolation.
  EXPECT_TRUE(tsurfOfPatch(grey, square, 1.0f, false).isApprox(d));
  // σ = 3: the window (60 px) reaches far beyond the patch. Isolated, two different contexts give
  // the same descriptor, equal to TSURF on the image filled with the patch's mean 100 by hand;
  // with the context they differ.
  cv::Mat other = noise(5);
  grey(square).copyTo(other(square));
  const Eigen::VectorXf a = tsurfOfPatch(grey, square, 3.0f, true), b = tsurfOfPatch(other, square, 3.0f, true);
  EXPECT_EQ(a, b);
  cv::Mat by_hand(200, 200, CV_8U, cv::Scalar(100));
  grey(square).copyTo(by_hand(square));
  EXPECT_TRUE(tsurfOfPatch(by_hand, square, 3.0f, false).isApprox(a));
  EXPECT_FALSE(tsurfOfPatch(grey, square, 3.0f, false).isApprox(tsurfOfPatch(other, square, 3.0f, false), 1e-3f));
}

TEST(MeanRgb, AveragesMaskedPixelsAsRgb)
{
  cv::Mat bgr(4, 4, CV_8UC3, cv::Scalar(10, 20, 30)); // B, G, R
  bgr.at<cv::Vec3b>(1, 1) = cv::Vec3b(50, 60, 70);
  cv::Mat mask = cv::Mat::zeros(2, 2, CV_8U);
  mask.at<std::uint8_t>(0, 0) = 255;
  mask.at<std::uint8_t>(1, 1) = 255;
  float rgb[3];
  pcl_terrain::meanRgb(bgr, cv::Rect(1, 1, 2, 2), mask, rgb);
  EXPECT_FLOAT_EQ(rgb[0], 50.0f);
  EXPECT_FLOAT_EQ(rgb[1], 40.0f);
  EXPECT_FLOAT_EQ(rgb[2], 30.0f);
}

TEST(RasterizePolygon, IntegerSquareCoversItsPixelsAndClipsAtTheBorder)
{
  const auto patch = pcl_terrain::rasterizePolygon({{10, 10}, {30, 10}, {30, 30}, {10, 30}}, 100, 100);
  EXPECT_EQ(patch.pixel_count, 400);
  EXPECT_EQ(patch.bounds, cv::Rect(10, 10, 20, 20));
  EXPECT_TRUE(patch.usable);
  const auto clipped = pcl_terrain::rasterizePolygon({{-10, 90}, {20, 90}, {20, 120}, {-10, 120}}, 100, 100);
  EXPECT_EQ(clipped.pixel_count, 200); // 20 × 10 inside
  EXPECT_EQ(clipped.bounds, cv::Rect(0, 90, 20, 10));
  EXPECT_TRUE(clipped.usable); // exactly 200 px and a 10 px side: both limits are inclusive
  const auto thin = pcl_terrain::rasterizePolygon({{0, 0}, {100, 0}, {100, 9}, {0, 9}}, 100, 100);
  EXPECT_EQ(thin.pixel_count, 900);
  EXPECT_FALSE(thin.usable); // min side 9 < 10
  const auto outside = pcl_terrain::rasterizePolygon({{200, 10}, {230, 10}, {230, 30}}, 100, 100);
  EXPECT_EQ(outside.pixel_count, 0);
  // A triangle: half of a 20 × 20 square, the diagonal pixels decided by their centres.
  const auto triangle = pcl_terrain::rasterizePolygon({{0, 0}, {20, 0}, {0, 20}}, 100, 100);
  EXPECT_EQ(triangle.pixel_count, 190); // Σ_{v=0}^{19} (19 − v) + … = 20·19/2
}

class DownwardCamera : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    // LiDAR 1 m above the ground; the camera at the LiDAR origin looks straight down, image up =
    // forward: camera x = −y_lidar, y = −x_lidar, z = −z_lidar.
    camera_.width = 200;
    camera_.height = 200;
    camera_.fx = camera_.fy = 100.0;
    camera_.cx = camera_.cy = 100.0;
    Eigen::Matrix3d r;
    r << 0, -1, 0, -1, 0, 0, 0, 0, -1;
    camera_.camera_T_lidar.linear() = r;
    pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
    builder.setInputCloud(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>());
    builder.setGroundTransform(Eigen::Isometry3f(Eigen::Translation3f(0.0f, 0.0f, 1.0f)));
    builder.compute(grid_);
  }
  pcl_terrain::CameraModel camera_;
  pcl_terrain::TerrainGrid grid_;
};

TEST_F(DownwardCamera, CellsProjectToTheirHandComputedSquares)
{
  const auto patches = pcl_terrain::projectCellPatches(grid_, camera_);
  // Visible: x in [0, 1) m (5 rows) and y in [−1, 1) m (10 columns), each 20 × 20 px.
  ASSERT_EQ(patches.size(), 50u);
  const int cell = grid_.cellAt(0.1f, -0.1f); // x ∈ [0, 0.2), y ∈ [−0.2, 0)
  const auto it = std::find_if(patches.begin(), patches.end(), [cell](const auto& p) { return p.cell == cell; });
  ASSERT_NE(it, patches.end());
  // u = 100 − 100 y ∈ [100, 120), v = 100 − 100 x ∈ [80, 100).
  EXPECT_EQ(it->bounds, cv::Rect(100, 80, 20, 20));
  EXPECT_EQ(it->pixel_count, 400);
  EXPECT_TRUE(it->usable);
  EXPECT_NEAR(it->centre.x(), 110.0f, 1e-4f);
  EXPECT_NEAR(it->centre.y(), 90.0f, 1e-4f);
  for (const auto& patch : patches)
    EXPECT_EQ(patch.pixel_count, 400);
}

TEST_F(DownwardCamera, ExtractorDescribesUsablePatchesOnly)
{
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 200));
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = pcl_terrain::ImageFeatureType::mean_rgb;
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  const auto features = extractor.compute(image, grid_, camera_);
  ASSERT_EQ(features.cells.size(), 50u);
  ASSERT_EQ(features.values.rows(), 50);
  EXPECT_FLOAT_EQ(features.values(0, 0), 200.0f);
  EXPECT_FLOAT_EQ(features.values(0, 2), 0.0f);
  // With a 30 × 30 px minimum no 20 × 20 patch is usable.
  pcl_terrain::CellPatchParameters strict;
  strict.min_side = 30;
  const auto none = pcl_terrain::ImageCellFeatureExtractor(parameters, strict).compute(image, grid_, camera_);
  EXPECT_TRUE(none.cells.empty());
  EXPECT_EQ(none.patches.size(), 50u);
}

TEST_F(DownwardCamera, CameraLookingAwaySeesNoCell)
{
  Eigen::Matrix3d up; // camera z = +z_lidar: the ground lies behind the camera
  up << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  camera_.camera_T_lidar.linear() = up;
  EXPECT_TRUE(pcl_terrain::projectCellPatches(grid_, camera_).empty());
}

TEST_F(DownwardCamera, ImageOfAnotherSizeThanTheCalibrationIsRejected)
{
  const pcl_terrain::ImageCellFeatureExtractor extractor;
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar::all(0));
  EXPECT_NE(errorMessage<InvalidInput>([&] { extractor.compute(image, grid_, camera_); })
                .find("image is 640 × 480 px; the camera calibration is 200 × 200"),
            npos);
}

TEST(ImageCellFeatureExtractor, PatchOutsideTheImageIsRejected)
{
  const pcl_terrain::ImageCellFeatureExtractor extractor;
  pcl_terrain::CellPatch patch;
  patch.cell = 7;
  patch.bounds = cv::Rect(90, 90, 20, 20);
  const cv::Mat image(100, 100, CV_8UC3, cv::Scalar::all(0));
  EXPECT_NE(errorMessage<InvalidInput>([&] { extractor.computePatches(image, {patch}); })
                .find("patch of cell 7 at [20 x 20 from (90, 90)] lies outside the 100 × 100 image"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { extractor.computeImage(cv::Mat()); }).find("empty image"), npos);
}

TEST(ImageCellFeatureExtractor, WholeImageUsesAlphaAsMask)
{
  cv::Mat bgra(10, 10, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  bgra(cv::Rect(0, 0, 5, 10)).setTo(cv::Scalar(30, 20, 10, 255));
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = pcl_terrain::ImageFeatureType::mean_rgb;
  const Eigen::VectorXf rgb = pcl_terrain::ImageCellFeatureExtractor(parameters).computeImage(bgra);
  EXPECT_FLOAT_EQ(rgb[0], 10.0f);
  EXPECT_FLOAT_EQ(rgb[2], 30.0f);
  EXPECT_EQ(pcl_terrain::imageFeatureNames(pcl_terrain::ImageFeatureType::ltp).size(), 512u);
  EXPECT_EQ(pcl_terrain::imageFeatureSetName({}), "ltp k=9");
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([] { pcl_terrain::imageFeatureType("sift"); }).find("'sift'"),
            npos);
}

} // namespace
