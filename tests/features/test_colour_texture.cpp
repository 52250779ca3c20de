// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "three_by_three.h"

#include <error_message.h>

#include <pcl_terrain/features/colour_texture.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/io/model_io.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

using pcl_terrain::ImageFeatureType;
using pcl_terrain::InvalidInput;
using pcl_terrain_test::errorMessage;

/** Seeded uniform noise 0–255 of the given type. */
cv::Mat
noise(int rows, int cols, int type, std::uint64_t seed)
{
  cv::Mat image(rows, cols, type);
  cv::theRNG().state = seed;
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  return image;
}

/** The grey image as BGR (B = G = R). */
cv::Mat
greyAsBgr(const cv::Mat& grey)
{
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

/** a*, b* of one BGR colour by OpenCV's 8-bit Lab: the oracle of chromaticityStatistics(). */
cv::Vec2i
labChroma(const cv::Vec3b& bgr)
{
  cv::Mat lab;
  cv::cvtColor(cv::Mat(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), lab, cv::COLOR_BGR2Lab);
  const cv::Vec3b value = lab.at<cv::Vec3b>(0, 0);
  return {value[1] - 128, value[2] - 128};
}

int
chromaBin(int value)
{
  return std::clamp((value + pcl_terrain::chromaticity_range) * pcl_terrain::chromaticity_bins /
                        (2 * pcl_terrain::chromaticity_range),
                    0, pcl_terrain::chromaticity_bins - 1);
}

/** A descriptor function (image, bounds, mask, out) of the whole image. */
using Descriptor = void (*)(const cv::Mat&, const cv::Rect&, const cv::Mat&, float*);
std::vector<float>
ofWholeImage(Descriptor descriptor, int length, const cv::Mat& image, const cv::Mat& mask)
{
  std::vector<float> out(static_cast<std::size_t>(length));
  descriptor(image, cv::Rect(0, 0, image.cols, image.rows), mask, out.data());
  return out;
}

std::vector<float>
chromaticity(const cv::Mat& bgr, const cv::Mat& mask = cv::Mat())
{
  return ofWholeImage(pcl_terrain::chromaticityStatistics, pcl_terrain::chromaticity_length, bgr, mask);
}

float
histogramBin(const std::vector<float>& colour, int a_bin, int b_bin)
{
  return colour[static_cast<std::size_t>(4 + a_bin * pcl_terrain::chromaticity_bins + b_bin)];
}

const cv::Vec3b grass_bgr(40, 150, 70), soil_bgr(60, 100, 150);

TEST(ChromaticityStatistics, UniformPatchGivesItsChromaAndOneBin)
{
  const cv::Vec2i ab = labChroma(grass_bgr);
  ASSERT_LT(ab[0], 0); // green: a* < 0, b* > 0
  ASSERT_GT(ab[1], 0);
  const auto colour = chromaticity(cv::Mat(12, 16, CV_8UC3, cv::Scalar(grass_bgr[0], grass_bgr[1], grass_bgr[2])));
  EXPECT_FLOAT_EQ(colour[0], static_cast<float>(ab[0]));
  EXPECT_FLOAT_EQ(colour[1], 0.0f);
  EXPECT_FLOAT_EQ(colour[2], static_cast<float>(ab[1]));
  EXPECT_FLOAT_EQ(colour[3], 0.0f);
  for (int a = 0; a < pcl_terrain::chromaticity_bins; ++a)
    for (int b = 0; b < pcl_terrain::chromaticity_bins; ++b)
      EXPECT_FLOAT_EQ(histogramBin(colour, a, b), a == chromaBin(ab[0]) && b == chromaBin(ab[1]) ? 1.0f : 0.0f);
}

TEST(ChromaticityStatistics, TwoColourSplitGivesMeanHalfDifferenceAndTwoHalfBins)
{
  cv::Mat image(10, 20, CV_8UC3, cv::Scalar(grass_bgr[0], grass_bgr[1], grass_bgr[2]));
  image(cv::Rect(10, 0, 10, 10)).setTo(cv::Scalar(soil_bgr[0], soil_bgr[1], soil_bgr[2]));
  const cv::Vec2i g = labChroma(grass_bgr), s = labChroma(soil_bgr);
  ASSERT_NE(chromaBin(g[0]), chromaBin(s[0]));
  const auto colour = chromaticity(image);
  EXPECT_FLOAT_EQ(colour[0], 0.5f * static_cast<float>(g[0] + s[0]));
  EXPECT_FLOAT_EQ(colour[1], 0.5f * static_cast<float>(std::abs(g[0] - s[0])));
  EXPECT_FLOAT_EQ(colour[2], 0.5f * static_cast<float>(g[1] + s[1]));
  EXPECT_FLOAT_EQ(colour[3], 0.5f * static_cast<float>(std::abs(g[1] - s[1])));
  EXPECT_FLOAT_EQ(histogramBin(colour, chromaBin(g[0]), chromaBin(g[1])), 0.5f);
  EXPECT_FLOAT_EQ(histogramBin(colour, chromaBin(s[0]), chromaBin(s[1])), 0.5f);

  // The mask keeps the grass half only: the uniform grass patch.
  cv::Mat mask = cv::Mat::zeros(10, 20, CV_8U);
  mask(cv::Rect(0, 0, 10, 10)).setTo(255);
  const auto grass = chromaticity(image, mask);
  EXPECT_FLOAT_EQ(grass[0], static_cast<float>(g[0]));
  EXPECT_FLOAT_EQ(grass[1], 0.0f);
  EXPECT_FLOAT_EQ(histogramBin(grass, chromaBin(g[0]), chromaBin(g[1])), 1.0f);
}

TEST(ChromaticityStatistics, GreyImageHasZeroChromaticityWhateverItsBrightness)
{
  const auto colour = chromaticity(greyAsBgr(noise(20, 20, CV_8U, 7)));
  for (int i = 0; i < 4; ++i)
    EXPECT_FLOAT_EQ(colour[static_cast<std::size_t>(i)], 0.0f) << i;
  // a* = b* = 0 is the lower edge of the bin in the middle of each axis.
  EXPECT_FLOAT_EQ(histogramBin(colour, pcl_terrain::chromaticity_bins / 2, pcl_terrain::chromaticity_bins / 2), 1.0f);
}

TEST(ChromaticityStatistics, EmptyMaskedRegionGivesZerosAndBadInputIsRefused)
{
  const cv::Mat bgr(8, 8, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const float value : chromaticity(bgr, cv::Mat::zeros(8, 8, CV_8U)))
    EXPECT_EQ(value, 0.0f);
  float out[pcl_terrain::chromaticity_length];
  EXPECT_EQ(errorMessage<InvalidInput>([&] { pcl_terrain::chromaticityStatistics(cv::Mat(8, 8, CV_8U), {0, 0, 8, 8}, {}, out); }),
            "[pcl_terrain::chromaticityStatistics] image type 0; expected 8-bit BGR");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { pcl_terrain::chromaticityStatistics(bgr, {4, 4, 8, 8}, {}, out); }),
            "[pcl_terrain::chromaticityStatistics] region [8 x 8 from (4, 4)] is not inside the 8 × 8 image");
  EXPECT_EQ(errorMessage<InvalidInput>(
                [&] { pcl_terrain::chromaticityStatistics(bgr, {0, 0, 8, 8}, cv::Mat::zeros(4, 8, CV_8U), out); }),
            "[pcl_terrain::chromaticityStatistics] mask of 8 × 4 px; expected CV_8U of the region's 8 × 8");
}


std::vector<float>
opponentLbp(const cv::Mat& bgr)
{
  return ofWholeImage(pcl_terrain::opponentLbpHistograms, pcl_terrain::opponent_lbp_length, bgr, cv::Mat());
}

void
expectSingleBin(const std::vector<float>& histograms, int channel, int bin)
{
  for (int i = 0; i < 256; ++i)
    EXPECT_FLOAT_EQ(histograms[static_cast<std::size_t>(256 * channel + i)], i == bin ? 1.0f : 0.0f)
        << "channel O" << channel + 1 << " bin " << i;
}

TEST(OpponentLbpHistograms, BlueTextureHandComputed)
{
  // Only blue varies: O1 = R − G is flat (all neighbours equal: 255); O2 = −2B inverts the
  // comparisons (B_p <= B_c: below right, below, below left, above left, above, above right
  // = 2 + 4 + 8 + 32 + 64 + 128 = 238); O3 = B gives the grey-level pattern 85.
  std::vector<cv::Mat> channels{pcl_terrain_test::threeByThree(), cv::Mat::zeros(3, 3, CV_8U), cv::Mat::zeros(3, 3, CV_8U)};
  cv::Mat bgr;
  cv::merge(channels, bgr);
  const auto histograms = opponentLbp(bgr);
  expectSingleBin(histograms, 0, 255);
  expectSingleBin(histograms, 1, 238);
  expectSingleBin(histograms, 2, 85);
}

TEST(OpponentLbpHistograms, GreyImageIsFlatInColourAndLbpInIntensity)
{
  const cv::Mat grey = noise(30, 40, CV_8U, 3), bgr = greyAsBgr(grey);
  cv::Mat mask = cv::Mat::zeros(20, 20, CV_8U);
  cv::circle(mask, {10, 10}, 8, cv::Scalar(255), cv::FILLED);
  const cv::Rect bounds(0, 5, 20, 20); // touches the image's left border
  std::vector<float> histograms(pcl_terrain::opponent_lbp_length);
  pcl_terrain::opponentLbpHistograms(bgr, bounds, mask, histograms.data());
  expectSingleBin(histograms, 0, 255);
  expectSingleBin(histograms, 1, 255);
  float lbp[256];
  pcl_terrain::lbpHistogram(grey, bounds, mask, lbp); // the oracle: O3 = 3 × grey
  for (int i = 0; i < 256; ++i)
    EXPECT_FLOAT_EQ(histograms[static_cast<std::size_t>(512 + i)], lbp[i]) << i;
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::opponentLbpHistograms(grey, bounds, mask, histograms.data()); })
                .find("[pcl_terrain::opponentLbpHistograms] image type 0; expected 8-bit BGR"),
            std::string::npos);
}

std::vector<float>
riu2(const cv::Mat& grey, const cv::Mat& mask = cv::Mat())
{
  return ofWholeImage(pcl_terrain::multiRadiusRiu2Histograms, pcl_terrain::multi_radius_riu2_length, grey, mask);
}

TEST(MultiRadiusRiu2Histograms, UniformPatchIsAllOnesAtEveryRadius)
{
  const auto histograms = riu2(cv::Mat(12, 12, CV_8U, cv::Scalar(90)));
  for (int i = 0; i < pcl_terrain::multi_radius_riu2_length; ++i)
    EXPECT_FLOAT_EQ(histograms[static_cast<std::size_t>(i)], i % pcl_terrain::riu2_bins == 8 ? 1.0f : 0.0f) << i;
}

TEST(MultiRadiusRiu2Histograms, VerticalEdgeHandComputed)
{
  // Columns 0 | 100 | 200, centre 100 at radius 1: right 200, below right and above right
  // (between 100 and 200), below and above (100) are >= 100; below left, left, above left are
  // not: five ones in a row around the circle, uniform, bin 5. The 3 × 3 image has no pixel
  // whose circle of radius 2 or 3 fits.
  const cv::Mat edge = (cv::Mat_<std::uint8_t>(3, 3) << 0, 100, 200, 0, 100, 200, 0, 100, 200);
  const auto histograms = riu2(edge);
  for (int i = 0; i < pcl_terrain::multi_radius_riu2_length; ++i)
    EXPECT_FLOAT_EQ(histograms[static_cast<std::size_t>(i)], i == 5 ? 1.0f : 0.0f) << i;
  // A bright cross around 100: the axial neighbours (200) are >= 100, the diagonals are not
  // (weights 5/16 and 11/16 per axis: (25 · 100 + 2 · 55 · 200 + 121 · 0) / 256 = 95.7): 8 changes,
  // non-uniform, bin 9.
  const cv::Mat cross = (cv::Mat_<std::uint8_t>(3, 3) << 0, 200, 0, 200, 100, 200, 0, 200, 0);
  EXPECT_FLOAT_EQ(riu2(cross)[9], 1.0f);
}

TEST(MultiRadiusRiu2Histograms, RotatedPatternGivesTheSameHistograms)
{
  cv::Mat texture = noise(41, 37, CV_8U, 11);
  cv::GaussianBlur(texture, texture, {5, 5}, 1.0); // a texture with structure, not only noise
  const auto original = riu2(texture);
  for (const auto rotation : {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_COUNTERCLOCKWISE}) {
    cv::Mat rotated;
    cv::rotate(texture, rotated, rotation);
    const auto turned = riu2(rotated);
    for (int i = 0; i < pcl_terrain::multi_radius_riu2_length; ++i)
      EXPECT_FLOAT_EQ(turned[static_cast<std::size_t>(i)], original[static_cast<std::size_t>(i)])
          << "rotation " << rotation << " bin " << i;
  }
  // Plain LBP is not rotation invariant: the same rotation moves its bins.
  cv::Mat rotated;
  cv::rotate(texture, rotated, cv::ROTATE_90_CLOCKWISE);
  float lbp[256], lbp_rotated[256];
  pcl_terrain::lbpHistogram(texture, {0, 0, texture.cols, texture.rows}, {}, lbp);
  pcl_terrain::lbpHistogram(rotated, {0, 0, rotated.cols, rotated.rows}, {}, lbp_rotated);
  EXPECT_NE(std::vector<float>(lbp, lbp + 256), std::vector<float>(lbp_rotated, lbp_rotated + 256));
}

TEST(MultiRadiusRiu2Histograms, MaskAndImageBorderDecideThePixelsCounted)
{
  // Left half flat (bin 8), right half the vertical edge pattern repeated; masked to the left half.
  cv::Mat image(10, 20, CV_8U, cv::Scalar(50));
  for (int x = 10; x < 20; ++x)
    image.col(x).setTo((x % 2) * 200);
  cv::Mat mask = cv::Mat::zeros(10, 20, CV_8U);
  mask(cv::Rect(0, 0, 7, 10)).setTo(255); // columns 0–6: every circle up to radius 3 sees only 50s
  const auto histograms = riu2(image, mask);
  for (int r = 0; r < 3; ++r)
    EXPECT_FLOAT_EQ(histograms[static_cast<std::size_t>(10 * r + 8)], 1.0f) << "radius " << r + 1;
  EXPECT_EQ(errorMessage<InvalidInput>([&] {
              float out[pcl_terrain::multi_radius_riu2_length];
              pcl_terrain::multiRadiusRiu2Histograms(cv::Mat(5, 5, CV_8UC3), {0, 0, 5, 5}, {}, out);
            }),
            "[pcl_terrain::multiRadiusRiu2Histograms] image type 16; expected 8-bit grey");
}

/** Patches of a width × height frame as a grid's would be: boxes that overlap their neighbours,
 * some cut by the image border, masks of random shape (an ellipse with holes of noise). */
std::vector<pcl_terrain::CellPatch>
randomPatches(int width, int height, int count, std::uint64_t seed)
{
  cv::RNG rng(seed);
  std::vector<pcl_terrain::CellPatch> patches;
  for (int i = 0; i < count; ++i) {
    pcl_terrain::CellPatch patch;
    patch.cell = i;
    const int x = rng.uniform(0, width - 4), y = rng.uniform(0, height - 4);
    patch.bounds = cv::Rect(x, y, rng.uniform(4, width - x + 1), rng.uniform(4, height - y + 1));
    if (i % 5 != 0) { // every fifth patch keeps its whole box (empty mask)
      patch.mask = cv::Mat::zeros(patch.bounds.size(), CV_8U);
      cv::ellipse(patch.mask, {patch.bounds.width / 2, patch.bounds.height / 2},
                  {patch.bounds.width / 2 + 1, patch.bounds.height / 2 + 1}, rng.uniform(0.0, 180.0), 0, 360,
                  cv::Scalar(255), cv::FILLED);
      cv::Mat holes(patch.bounds.size(), CV_8U);
      rng.fill(holes, cv::RNG::UNIFORM, 0, 256);
      patch.mask.setTo(0, holes < 40);
    }
    patches.push_back(std::move(patch));
  }
  return patches;
}

TEST(PixelCodeMaps, PatchHistogramsEqualThePerPatchFunctionsBitForBit)
{
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    cv::Mat bgr = noise(70, 90, CV_8UC3, seed);
    if (seed == 2)
      cv::GaussianBlur(bgr, bgr, {5, 5}, 1.5); // smooth texture: many equal comparisons and uniform patterns
    if (seed == 4)
      bgr.setTo(cv::Scalar(grass_bgr[0], grass_bgr[1], grass_bgr[2])); // one code everywhere
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    const auto patches = randomPatches(bgr.cols, bgr.rows, 40, seed);
    cv::Rect region = patches.front().bounds;
    for (const auto& patch : patches)
      region |= patch.bounds;
    pcl_terrain::PixelCodeMaps codes;
    codes.computeRiu2(grey, region);
    codes.computeChromaticity(bgr, region);
    for (const auto& patch : patches) {
      std::vector<float> fast(pcl_terrain::multi_radius_riu2_length), reference(fast.size());
      codes.riu2Histograms(patch.bounds, patch.mask, fast.data());
      pcl_terrain::multiRadiusRiu2Histograms(grey, patch.bounds, patch.mask, reference.data());
      EXPECT_EQ(fast, reference) << "seed " << seed << " patch " << patch.cell << " at " << patch.bounds;
      fast.assign(pcl_terrain::chromaticity_length, -1.0f);
      reference.assign(fast.size(), -2.0f);
      codes.chromaticityStatistics(patch.bounds, patch.mask, fast.data());
      pcl_terrain::chromaticityStatistics(bgr, patch.bounds, patch.mask, reference.data());
      EXPECT_EQ(fast, reference) << "seed " << seed << " patch " << patch.cell << " at " << patch.bounds;
    }
  }
}

TEST(BgrToLabChroma, EqualsOpenCvLabForEveryColour)
{
  // All 2^24 colours: a 4096 × 4096 image whose pixel (x, y) is colour y · 4096 + x.
  cv::Mat bgr(4096, 4096, CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const int colour = y * bgr.cols + x;
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(colour & 0xff, (colour >> 8) & 0xff, colour >> 16);
    }
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  std::vector<std::int8_t> a(static_cast<std::size_t>(bgr.cols)), b(a.size());
  int mismatches = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    // Rows of 4096 pixels: several of bgrToLabChroma()'s blocks per call.
    pcl_terrain::bgrToLabChroma(bgr.ptr<std::uint8_t>(y), bgr.cols, a.data(), b.data());
    const cv::Vec3b* expected = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x)
      if (a[static_cast<std::size_t>(x)] != expected[x][1] - 128 || b[static_cast<std::size_t>(x)] != expected[x][2] - 128) {
        if (++mismatches <= 5)
          ADD_FAILURE() << "BGR " << bgr.at<cv::Vec3b>(y, x) << ": a*, b* " << int{a[static_cast<std::size_t>(x)]} << ", "
                        << int{b[static_cast<std::size_t>(x)]} << "; cv::cvtColor " << expected[x][1] - 128 << ", "
                        << expected[x][2] - 128;
      }
  }
  EXPECT_EQ(mismatches, 0);
  // A count that is not a multiple of the block, and none.
  std::vector<cv::Vec3b> pixels(300, grass_bgr);
  pcl_terrain::bgrToLabChroma(pixels[0].val, 300, a.data(), b.data());
  EXPECT_EQ(std::vector<std::int8_t>(a.begin(), a.begin() + 300), std::vector<std::int8_t>(300, a[0]));
  EXPECT_EQ(cv::Vec2i(a[299], b[299]), labChroma(grass_bgr));
  a[0] = 99;
  pcl_terrain::bgrToLabChroma(pixels[0].val, 0, a.data(), b.data());
  EXPECT_EQ(a[0], 99);
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([&] { pcl_terrain::bgrToLabChroma(pixels[0].val, -1, a.data(), b.data()); }),
            "[pcl_terrain::bgrToLabChroma] count = -1; expected >= 0");
}

TEST(BgrToLabChroma, EveryCountAndStartEqualsOpenCvLab)
{
  // Rows are converted in blocks, the last one shifted back to end at the row's end: every count
  // from one pixel to several blocks, from several starts, against cv::cvtColor.
  const cv::Mat bgr = noise(1, 300, CV_8UC3, 31);
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  std::vector<std::int8_t> a(static_cast<std::size_t>(bgr.cols)), b(a.size());
  for (const int start : {0, 1, 7}) {
    for (int count = 1; start + count <= bgr.cols; ++count) {
      std::fill(a.begin(), a.end(), std::int8_t{0});
      pcl_terrain::bgrToLabChroma(bgr.ptr<std::uint8_t>(0) + 3 * start, count, a.data(), b.data());
      int wrong = 0;
      for (int x = 0; x < count; ++x) {
        const cv::Vec3b expected = lab.at<cv::Vec3b>(0, start + x);
        wrong += a[static_cast<std::size_t>(x)] != expected[1] - 128 || b[static_cast<std::size_t>(x)] != expected[2] - 128;
      }
      EXPECT_EQ(wrong, 0) << count << " pixels from " << start;
    }
  }
}

TEST(PixelCodeMaps, RegionsOfEveryWidthAndPlaceEqualThePerPatchFunctionsBitForBit)
{
  // The codes run over each row in blocks and the image's border rows and columns leave out the
  // circles that do not fit: regions narrower than a block, of whole blocks and between, at the
  // image's edges and inside, unmasked and under a mask with holes.
  for (const std::uint64_t seed : {5u, 6u}) {
    cv::Mat bgr = noise(24, 300, CV_8UC3, seed);
    if (seed == 6)
      cv::GaussianBlur(bgr, bgr, {5, 5}, 1.5);
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    for (const int width : {1, 2, 5, 63, 64, 65, 127, 128, 129, 200, 300})
      for (const int x : {0, 1, 2, 3, 4, 150, bgr.cols - width - 2, bgr.cols - width})
        for (const int y : {0, 3, 21}) {
          if (x < 0 || x + width > bgr.cols)
            continue;
          const cv::Rect region(x, y, width, y == 21 ? 3 : (y == 0 ? 24 : 10));
          pcl_terrain::PixelCodeMaps codes;
          codes.computeRiu2(grey, region);
          codes.computeChromaticity(bgr, region);
          cv::Mat holes = noise(region.height, region.width, CV_8U, seed + static_cast<std::uint64_t>(width));
          const cv::Mat mask = holes >= 60;
          for (const cv::Mat& patch_mask : {cv::Mat(), mask}) {
            std::vector<float> fast(pcl_terrain::multi_radius_riu2_length), reference(fast.size());
            codes.riu2Histograms(region, patch_mask, fast.data());
            pcl_terrain::multiRadiusRiu2Histograms(grey, region, patch_mask, reference.data());
            EXPECT_EQ(fast, reference) << "seed " << seed << " region " << region << " masked " << !patch_mask.empty();
            fast.assign(pcl_terrain::chromaticity_length, -1.0f);
            reference.assign(fast.size(), -2.0f);
            codes.chromaticityStatistics(region, patch_mask, fast.data());
            pcl_terrain::chromaticityStatistics(bgr, region, patch_mask, reference.data());
            EXPECT_EQ(fast, reference) << "seed " << seed << " region " << region << " masked " << !patch_mask.empty();
          }
        }
  }
}

TEST(ImageCellFeatureExtractor, ThreadsSharingOneExtractorGetTheSerialResults)
{
  // The frame's pixel codes are kept per thread: concurrent frames must not see each other's.
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture;
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  std::vector<cv::Mat> images;
  std::vector<std::vector<pcl_terrain::CellPatch>> patches;
  std::vector<pcl_terrain::FeatureMatrix> serial;
  for (const std::uint64_t seed : {31u, 32u, 33u, 34u}) {
    images.push_back(noise(60 + 5 * static_cast<int>(seed % 4), 90, CV_8UC3, seed));
    patches.push_back(randomPatches(images.back().cols, images.back().rows, 12, seed));
    serial.push_back(extractor.computePatches(images.back(), patches.back()));
  }
  std::vector<pcl_terrain::FeatureMatrix> parallel(images.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < images.size(); ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 20; ++repeat)
        parallel[t] = extractor.computePatches(images[t], patches[t]);
    });
  for (auto& thread : threads)
    thread.join();
  for (std::size_t t = 0; t < images.size(); ++t)
    EXPECT_EQ(parallel[t], serial[t]) << "image " << t;
}

TEST(PixelCodeMaps, PatchOutsideTheCodedRegionOrBadImageIsRejectedByName)
{
  const cv::Mat bgr = noise(20, 30, CV_8UC3, 4);
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  pcl_terrain::PixelCodeMaps codes;
  codes.computeRiu2(grey, {5, 5, 10, 10});
  codes.computeChromaticity(bgr, {5, 5, 10, 10});
  float out[pcl_terrain::chromaticity_length];
  EXPECT_EQ(errorMessage<InvalidInput>([&] { codes.riu2Histograms({10, 10, 8, 8}, {}, out); }),
            "[pcl_terrain::PixelCodeMaps::riu2Histograms] region [8 x 8 from (10, 10)] is not inside the coded region "
            "[10 x 10 from (5, 5)]");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { codes.chromaticityStatistics({5, 5, 4, 4}, cv::Mat::zeros(3, 4, CV_8U), out); }),
            "[pcl_terrain::PixelCodeMaps::chromaticityStatistics] mask of 4 × 3 px; expected CV_8U of the region's 4 × 4");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { codes.computeRiu2(bgr, {0, 0, 5, 5}); }),
            "[pcl_terrain::PixelCodeMaps::computeRiu2] image type 16; expected 8-bit grey");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { codes.computeChromaticity(bgr, {25, 0, 10, 5}); }),
            "[pcl_terrain::PixelCodeMaps::computeChromaticity] region [10 x 5 from (25, 0)] is not inside the 30 × 20 image");
  // Nothing coded yet: every patch is outside.
  EXPECT_EQ(errorMessage<InvalidInput>([&] { pcl_terrain::PixelCodeMaps().riu2Histograms({0, 0, 4, 4}, {}, out); }),
            "[pcl_terrain::PixelCodeMaps::riu2Histograms] region [4 x 4 from (0, 0)] is not inside the coded region "
            "[0 x 0 from (0, 0)]");
}

TEST(ImageCellFeatureExtractor, FrameOfTheCombinedSetsEqualsThePerPatchFunctionsBitForBit)
{
  const cv::Mat bgr = noise(80, 100, CV_8UC3, 21);
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const auto patches = randomPatches(bgr.cols, bgr.rows, 30, 21);
  for (const auto type : {ImageFeatureType::colour_texture, ImageFeatureType::colour_texture_tsurf}) {
    pcl_terrain::ImageFeatureParameters parameters;
    parameters.type = type;
    parameters.tsurf_scale = 3.0f;
    const auto values = pcl_terrain::ImageCellFeatureExtractor(parameters).computePatches(bgr, patches);
    cv::Mat integral;
    cv::integral(grey, integral, CV_32S);
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const auto& patch = patches[i];
      std::vector<float> reference(static_cast<std::size_t>(pcl_terrain::imageFeatureLength(type)));
      pcl_terrain::multiRadiusRiu2Histograms(grey, patch.bounds, patch.mask, reference.data());
      pcl_terrain::chromaticityStatistics(bgr, patch.bounds, patch.mask, reference.data() + pcl_terrain::multi_radius_riu2_length);
      if (type == ImageFeatureType::colour_texture_tsurf)
        pcl_terrain::tsurfDescriptor(integral, patch.centre, 3.0f, true, reference.data() + 98);
      const Eigen::RowVectorXf row = values.row(static_cast<Eigen::Index>(i));
      EXPECT_EQ(std::vector<float>(row.data(), row.data() + row.size()), reference)
          << pcl_terrain::imageFeatureTypeName(type) << " patch " << i;
    }
  }
}

TEST(ImageFeatureSets, NewSetsHaveNamedColumnsOfTheirLength)
{
  EXPECT_EQ(pcl_terrain::imageFeatureLength(ImageFeatureType::colour), 68);
  EXPECT_EQ(pcl_terrain::imageFeatureLength(ImageFeatureType::opponent_lbp), 768);
  EXPECT_EQ(pcl_terrain::imageFeatureLength(ImageFeatureType::lbp_riu2), 30);
  int parts = 0;
  for (const auto part : pcl_terrain::imageFeatureParts(ImageFeatureType::colour_texture))
    parts += pcl_terrain::imageFeatureLength(part);
  EXPECT_EQ(pcl_terrain::imageFeatureLength(ImageFeatureType::colour_texture), parts);
  for (const auto type : {ImageFeatureType::colour, ImageFeatureType::opponent_lbp, ImageFeatureType::lbp_riu2,
                          ImageFeatureType::colour_texture, ImageFeatureType::colour_texture_tsurf}) {
    const auto names = pcl_terrain::imageFeatureNames(type);
    EXPECT_EQ(static_cast<int>(names.size()), pcl_terrain::imageFeatureLength(type));
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << "duplicate column names";
    EXPECT_EQ(pcl_terrain::imageFeatureType(pcl_terrain::imageFeatureTypeName(type)), type);
  }
  const auto colour = pcl_terrain::imageFeatureNames(ImageFeatureType::colour);
  EXPECT_EQ(colour.front(), "colour_a_mean");
  EXPECT_EQ(colour.back(), "colour_ab_7_7");
  EXPECT_EQ(pcl_terrain::imageFeatureNames(ImageFeatureType::opponent_lbp)[256], "opponent_lbp_o2_000");
  EXPECT_EQ(pcl_terrain::imageFeatureNames(ImageFeatureType::lbp_riu2)[19], "lbp_riu2_r2_9");
  EXPECT_EQ(pcl_terrain::imageFeatureType(pcl_terrain::recommended_image_feature_set), ImageFeatureType::colour_texture);
  // The ablation's candidate: colour_texture's 98 columns, then TSURF's 64, with TSURF's scale in its name.
  const auto with_tsurf = pcl_terrain::imageFeatureNames(ImageFeatureType::colour_texture_tsurf);
  ASSERT_EQ(with_tsurf.size(), 98u + 64u);
  EXPECT_EQ(with_tsurf[97], "colour_ab_7_7");
  EXPECT_EQ(with_tsurf[98], "tsurf_00_sum_dx");
  pcl_terrain::ImageFeatureParameters tsurf_set;
  tsurf_set.type = ImageFeatureType::colour_texture_tsurf;
  EXPECT_EQ(pcl_terrain::imageFeatureSetName(tsurf_set), "colour_texture_tsurf sigma=30");
  const auto parsed = pcl_terrain::imageFeatureSetParameters("colour_texture_tsurf sigma=12", "model.forest");
  EXPECT_EQ(parsed.type, ImageFeatureType::colour_texture_tsurf);
  EXPECT_FLOAT_EQ(parsed.tsurf_scale, 12.0f);
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([] { pcl_terrain::imageFeatureType("hsv"); }),
            "image feature 'hsv'; expected lbp, ltp, tsurf, mean_rgb, colour, opponent_lbp, lbp_riu2, colour_texture, "
            "colour_texture_tsurf or colour_texture_rectified");
}

TEST(ImageCellFeatureExtractor, CombinedDescriptorConcatenatesItsPartsPerPatch)
{
  const cv::Mat image = noise(60, 80, CV_8UC3, 5);
  pcl_terrain::CellPatch patch;
  patch.cell = 3;
  patch.bounds = cv::Rect(10, 8, 30, 25);
  patch.mask = cv::Mat::zeros(patch.bounds.size(), CV_8U);
  cv::ellipse(patch.mask, {15, 12}, {14, 10}, 0, 0, 360, cv::Scalar(255), cv::FILLED);
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture;
  const auto combined = pcl_terrain::ImageCellFeatureExtractor(parameters).computePatches(image, {patch});
  ASSERT_EQ(combined.cols(), pcl_terrain::imageFeatureLength(ImageFeatureType::colour_texture));
  Eigen::Index column = 0;
  for (const auto part : pcl_terrain::imageFeatureParts(ImageFeatureType::colour_texture)) {
    parameters.type = part;
    const auto alone = pcl_terrain::ImageCellFeatureExtractor(parameters).computePatches(image, {patch});
    EXPECT_EQ(combined.block(0, column, 1, alone.cols()), alone) << pcl_terrain::imageFeatureTypeName(part);
    column += alone.cols();
  }
}

TEST(ImageCellFeatureExtractor, CombinedSetSurvivesAModelRoundTrip)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture;
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  // Two classes of crops: grey noise and green noise.
  pcl_terrain::FeatureMatrix values(20, pcl_terrain::imageFeatureLength(parameters.type));
  std::vector<int> labels;
  cv::theRNG().state = 9;
  for (int i = 0; i < 20; ++i) {
    cv::Mat crop(24, 24, CV_8UC3);
    cv::randu(crop, cv::Scalar::all(60), cv::Scalar::all(120));
    if (i % 2 == 1)
      crop += cv::Scalar(0, 60, 0);
    values.row(i) = extractor.computeImage(crop).transpose();
    labels.push_back(i % 2);
  }
  pcl_terrain::ModelSchema schema{pcl_terrain::imageFeatureSetName(parameters),
                                  pcl_terrain::imageFeatureNames(parameters.type),
                                  {"asphalt", "grass"}};
  EXPECT_EQ(schema.feature_set, "colour_texture");
  pcl_terrain::RandomForestParameters forest;
  forest.tree_count = 5;
  const pcl_terrain::io::TerrainModel model{pcl_terrain::RandomForest::train(values, labels, schema, forest), std::nullopt};
  const auto read = pcl_terrain::io::modelFromBytes(pcl_terrain::io::modelToBytes(model), "crops.forest");
  EXPECT_EQ(read.forest.schema().feature_set, "colour_texture");
  EXPECT_EQ(read.forest.schema().feature_names, schema.feature_names);
  const auto back = pcl_terrain::imageFeatureSetParameters(read.forest.schema().feature_set, "crops.forest");
  EXPECT_EQ(back.type, ImageFeatureType::colour_texture);
  EXPECT_EQ(read.forest.predict(values), model.forest.predict(values));
  EXPECT_EQ(read.forest.predict(values), labels); // the green crops are told apart by colour
}

} // namespace
