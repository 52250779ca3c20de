// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The simulated camera's response (issue 16): auto exposure, sensor noise, sRGB encoding, the
// world file's `camera` block, and the renderer's pixels computed by hand.
#include <error_message.h>
#include <pinhole_camera.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/camera_renderer.h>
#include <pcl_terrain/simulation/camera_response.h>
#include <pcl_terrain/simulation/ground_photos.h>
#include <pcl_terrain/simulation/robot.h>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

/** The sRGB curve by IEC 61966-2-1, as the oracle: 255 · (1.055 y^(1/2.4) − 0.055), not rounded. */
double
srgbLevel(double y)
{
  return 255.0 * (y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1.0 / 2.4) - 0.055);
}

CameraResponse::Parameters
noiseless(bool auto_exposure)
{
  CameraResponse::Parameters p;
  p.auto_exposure = auto_exposure;
  p.full_well_electrons = 1e12f; // shot noise of a 1e12-electron well: below 1e-6 of full scale
  p.read_noise_electrons = 0.0f;
  return p;
}

TEST(CameraResponse, ExposureIsTheShutterFirstThenTheGainUpToItsLimit)
{
  const CameraResponse camera; // target 0.18, max gain 16
  const Exposure day = camera.autoExposure(0.36);
  EXPECT_FLOAT_EQ(day.shutter, 0.5f);
  EXPECT_FLOAT_EQ(day.gain, 1.0f);
  const Exposure night = camera.autoExposure(0.02);
  EXPECT_FLOAT_EQ(night.shutter, 1.0f);
  EXPECT_FLOAT_EQ(night.gain, 9.0f);
  const Exposure dark = camera.autoExposure(0.001); // 180 wanted
  EXPECT_FLOAT_EQ(dark.shutter, 1.0f);
  EXPECT_FLOAT_EQ(dark.gain, 16.0f);
  const Exposure black = camera.autoExposure(0.0);
  EXPECT_FLOAT_EQ(black.total(), 16.0f);
  CameraResponse::Parameters fixed;
  fixed.auto_exposure = false;
  fixed.exposure = 2.5f;
  EXPECT_FLOAT_EQ(CameraResponse(fixed).autoExposure(0.5).gain, 2.5f);
  EXPECT_FLOAT_EQ(CameraResponse(fixed).autoExposure(0.001).total(), 2.5f);
}

TEST(CameraResponse, EncodesToTheNearestCodeOfTheCurve)
{
  const CameraResponse srgb;
  // 18 % grey: 1.055 · 0.18^(1/2.4) − 0.055 = 0.46137 → 117.65 → 118.
  EXPECT_EQ(srgb.encode(0.18f), 118);
  // sRGB 128 decodes to ((128/255 + 0.055) / 1.055)^2.4 = 0.215861, and back.
  EXPECT_EQ(srgb.encode(0.215861f), 128);
  EXPECT_EQ(srgb.encode(0.001f), 3); // the linear toe: 255 · 12.92 · 0.001 = 3.29
  EXPECT_EQ(srgb.encode(0.0f), 0);
  EXPECT_EQ(srgb.encode(-0.2f), 0);
  EXPECT_EQ(srgb.encode(1.0f), 255);
  EXPECT_EQ(srgb.encode(3.0f), 255);
  for (int k = 1; k < 1000; ++k) {
    const double y = k / 1000.0;
    EXPECT_EQ(srgb.encode(static_cast<float>(y)), static_cast<int>(std::lround(srgbLevel(y)))) << y;
  }
  CameraResponse::Parameters p;
  p.encoding = CameraResponse::Encoding::linear;
  const CameraResponse linear(p);
  EXPECT_EQ(linear.encode(0.2f), 51);
  EXPECT_EQ(linear.encode(0.5f), 128); // 127.5 rounds up, as the linear camera does
  EXPECT_EQ(linear.encode(0.0019f), 0);
}

TEST(CameraResponse, NoiseIsShotPlusReadNoiseAmplifiedByTheGain)
{
  const CameraResponse camera; // 20 000 e⁻ full well, 12 e⁻ read noise
  // Night: shutter 1, gain 9, E = 0.02 → 400 e⁻; σ = 9 · √(400 + 144) / 20 000 = 0.0104957.
  EXPECT_NEAR(camera.noiseSigma(Exposure{1.0f, 9.0f}, 0.02f), 0.0104957f, 1e-6f);
  // Day: shutter 0.5, gain 1, E = 0.36 → 3 600 e⁻; σ = √(3 600 + 144) / 20 000 = 0.0030594.
  EXPECT_NEAR(camera.noiseSigma(Exposure{0.5f, 1.0f}, 0.36f), 0.0030594f, 1e-6f);
  // Black: the read noise alone, 12 / 20 000.
  EXPECT_NEAR(camera.noiseSigma(Exposure{1.0f, 1.0f}, 0.0f), 0.0006f, 1e-7f);
}

TEST(CameraResponse, WhiteBalanceEqualsTheChannelsToGreenWithinItsLimit)
{
  CameraResponse::Parameters p;
  p.white_balance = CameraResponse::WhiteBalance::grey_world; // limit 4
  const CameraResponse camera(p);
  // Means (0.2, 0.1, 0.05): gains 0.1 / 0.2 and 0.1 / 0.05.
  const std::array<float, 3> warm = camera.whiteBalance({0.2, 0.1, 0.05});
  EXPECT_FLOAT_EQ(warm[0], 0.5f);
  EXPECT_FLOAT_EQ(warm[1], 1.0f);
  EXPECT_FLOAT_EQ(warm[2], 2.0f);
  // (0.5, 0.1, 0.01) would want 0.2 and 10: held to 1/4 and 4.
  const std::array<float, 3> held = camera.whiteBalance({0.5, 0.1, 0.01});
  EXPECT_FLOAT_EQ(held[0], 0.25f);
  EXPECT_FLOAT_EQ(held[2], 4.0f);
  // A channel without light gets the limit; a frame without green is left alone.
  EXPECT_FLOAT_EQ(camera.whiteBalance({0.1, 0.1, 0.0})[2], 4.0f);
  EXPECT_EQ(camera.whiteBalance({0.1, 0.0, 0.1}), (std::array<float, 3>{1.0f, 1.0f, 1.0f}));
  // Without white balance (the default) the gains are 1 whatever the frame.
  EXPECT_EQ(CameraResponse().whiteBalance({0.2, 0.1, 0.05}), (std::array<float, 3>{1.0f, 1.0f, 1.0f}));
}

TEST(CameraResponse, BadParametersAreRefused)
{
  auto refused = [](void (*edit)(CameraResponse::Parameters&)) {
    CameraResponse::Parameters p;
    edit(p);
    return errorMessage<InvalidParameter>([&] { CameraResponse{p}; });
  };
  EXPECT_EQ(refused([](auto& p) { p.target_mean = 1.0f; }),
            "[pcl_terrain::simulation::CameraResponse] target_mean = 1; expected in (0, 1)");
  EXPECT_EQ(refused([](auto& p) { p.exposure = 0.0f; }),
            "[pcl_terrain::simulation::CameraResponse] exposure = 0; expected > 0");
  EXPECT_EQ(refused([](auto& p) { p.max_gain = 0.5f; }),
            "[pcl_terrain::simulation::CameraResponse] max_gain = 0.5; expected >= 1");
  EXPECT_EQ(refused([](auto& p) { p.full_well_electrons = -1.0f; }),
            "[pcl_terrain::simulation::CameraResponse] full_well_electrons = -1; expected > 0");
  EXPECT_EQ(refused([](auto& p) { p.read_noise_electrons = -2.0f; }),
            "[pcl_terrain::simulation::CameraResponse] read_noise_electrons = -2; expected >= 0");
  EXPECT_EQ(refused([](auto& p) { p.max_white_balance_gain = 0.5f; }),
            "[pcl_terrain::simulation::CameraResponse] max_white_balance_gain = 0.5; expected >= 1");
}

/** A camera 1.5 m over the origin looking straight down (all pixels on the ground), 64 × 48 px. */
Eigen::Isometry3d
lookingDown()
{
  Eigen::Isometry3d pose = SensorRig::cameraMounting(0.0, 1.5, 90.0);
  pose.translation() += Eigen::Vector3d(1.0, 1.0, 0.0);
  return pose;
}

CameraModel
tinyPinhole()
{
  return pcl_terrain_test::pinholeCamera(64, 48, 60.0);
}

/** A flat world whose ground is a uniform photo of sRGB (r, g, b), and the camera `response`. */
World
photoGround(int r, int g, int b, const CameraResponse::Parameters& response)
{
  World world = World::flat(0);
  auto library = std::make_shared<GroundPhotoLibrary>(world.texture_seed);
  library->addClass(0, {GroundPhoto::fromImage(cv::Mat(8, 8, CV_8UC3, cv::Scalar(b, g, r)), "uniform.png")}, 0.004f);
  world.ground_photos = library;
  world.camera.emplace(response);
  return world;
}

// Morning on open flat ground: the light is the ambient (0.92, 0.94, 1.0) (camera_renderer.cpp).
const Eigen::Vector3d morning_ambient(0.92, 0.94, 1.0);

/** Every pixel's code equals round(level(c)) of its channel c (R, G, B). */
void
expectEveryPixel(const cv::Mat& image, const Eigen::Vector3d& level)
{
  for (int c = 0; c < 3; ++c) {
    cv::Mat channel;
    cv::extractChannel(image, channel, 2 - c);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(channel, &lo, &hi);
    EXPECT_EQ(lo, std::lround(level[c])) << "channel " << c << ", level " << level[c];
    EXPECT_EQ(hi, std::lround(level[c])) << "channel " << c << ", level " << level[c];
  }
}

TEST(CameraRendererResponse, FlatPhotoUnderAKnownLightGivesTheEncodedValue)
{
  // Photo sRGB (200, 100, 50) → linear (0.577580, 0.127438, 0.031896); × the morning ambient →
  // E = (0.531374, 0.119792, 0.031896); fixed exposure 1 → sRGB 192.69, 97.10, 50.00.
  const World world = photoGround(200, 100, 50, noiseless(false));
  const CameraImage frame = CameraRenderer(world, tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_FLOAT_EQ(frame.exposure.total(), 1.0f);
  const Eigen::Vector3d e = Eigen::Vector3d(0.577580, 0.127438, 0.031896).cwiseProduct(morning_ambient);
  const Eigen::Vector3d level(srgbLevel(e[0]), srgbLevel(e[1]), srgbLevel(e[2]));
  EXPECT_NEAR(level[0], 192.69, 0.01);
  EXPECT_NEAR(level[1], 97.10, 0.01);
  expectEveryPixel(frame.image, level);
}

TEST(CameraRendererResponse, AutoExposureGainComesFromTheSceneMean)
{
  // The same ground, auto exposure to 0.18: mean luminance Y = 0.2126 · 0.531374 + 0.7152 ·
  // 0.119792 + 0.0722 · 0.031896 = 0.200948 → T = 0.18 / Y = 0.895754, all of it shutter.
  const World world = photoGround(200, 100, 50, noiseless(true));
  const CameraImage frame = CameraRenderer(world, tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_NEAR(frame.exposure.shutter, 0.895754f, 1e-5f);
  EXPECT_FLOAT_EQ(frame.exposure.gain, 1.0f);
  const Eigen::Vector3d e = 0.895754 * Eigen::Vector3d(0.577580, 0.127438, 0.031896).cwiseProduct(morning_ambient);
  expectEveryPixel(frame.image, Eigen::Vector3d(srgbLevel(e[0]), srgbLevel(e[1]), srgbLevel(e[2])));

  // A dark ground, sRGB 20 → linear 0.0069954: Y = 0.0069954 · (0.2126 · 0.92 + 0.7152 · 0.94 +
  // 0.0722) = 0.0065762 wants T = 27.4; the gain stops at 16.
  const World dark = photoGround(20, 20, 20, noiseless(true));
  const CameraImage night = CameraRenderer(dark, tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_FLOAT_EQ(night.exposure.shutter, 1.0f);
  EXPECT_FLOAT_EQ(night.exposure.gain, 16.0f);
  const Eigen::Vector3d d = 16.0 * 0.0069954 * morning_ambient;
  expectEveryPixel(night.image, Eigen::Vector3d(srgbLevel(d[0]), srgbLevel(d[1]), srgbLevel(d[2])));
}

TEST(CameraRendererResponse, GreyWorldMakesTheFrameMeanGreyThenExposesIt)
{
  // The ground of FlatPhotoUnderAKnownLightGivesTheEncodedValue, E = (0.531374, 0.119792,
  // 0.031896) everywhere, so the means are E: gains (0.119792 / 0.531374, 1, 0.119792 / 0.031896)
  // = (0.225437, 1, 3.755684), and every channel shows 0.119792 at the fixed exposure 1.
  const Eigen::Vector3d e = Eigen::Vector3d(0.577580, 0.127438, 0.031896).cwiseProduct(morning_ambient);
  CameraResponse::Parameters p = noiseless(false);
  p.white_balance = CameraResponse::WhiteBalance::grey_world;
  p.max_white_balance_gain = 8.0f;
  const CameraImage grey =
      CameraRenderer(photoGround(200, 100, 50, p), tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_NEAR(grey.exposure.white_balance[0], 0.225437f, 1e-5f);
  EXPECT_FLOAT_EQ(grey.exposure.white_balance[1], 1.0f);
  EXPECT_NEAR(grey.exposure.white_balance[2], 3.755684f, 1e-5f);
  expectEveryPixel(grey.image, Eigen::Vector3d::Constant(srgbLevel(e[1])));

  // At the default limit 4 the red gain stops at 0.25: the balanced frame is (0.132844, 0.119792,
  // 0.119792), luminance 0.2126 · 0.132844 + (0.7152 + 0.0722) · 0.119792 = 0.122566, which the
  // auto exposure meters: T = 0.18 / 0.122566 = 1.468593, shutter 1 and gain 1.468593.
  p.max_white_balance_gain = 4.0f;
  p.auto_exposure = true;
  const CameraImage held =
      CameraRenderer(photoGround(200, 100, 50, p), tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_FLOAT_EQ(held.exposure.white_balance[0], 0.25f);
  EXPECT_FLOAT_EQ(held.exposure.shutter, 1.0f);
  EXPECT_NEAR(held.exposure.gain, 1.468593f, 1e-5f);
  const double t = 1.468593;
  expectEveryPixel(held.image,
                   Eigen::Vector3d(srgbLevel(t * 0.25 * e[0]), srgbLevel(t * e[1]), srgbLevel(t * 3.755684 * e[2])));
}

TEST(CameraRendererResponse, WhitePatchMakesTheChannelMaximaWhite)
{
  // Half the photo sRGB (200, 100, 50), half (100, 200, 150): under the morning ambient the channel
  // maxima are R 0.577580 · 0.92 = 0.531374, G 0.577580 · 0.94 = 0.542925 and B 0.304987 · 1.0
  // (sRGB 150), so the gains are (1.021739, 1, 1.780158) and each channel's brightest pixel shows
  // 0.542925.
  CameraResponse::Parameters p = noiseless(false);
  p.white_balance = CameraResponse::WhiteBalance::white_patch;
  World world = World::flat(0);
  cv::Mat photo(8, 8, CV_8UC3, cv::Scalar(50, 100, 200));
  photo.colRange(4, 8).setTo(cv::Scalar(150, 200, 100));
  auto library = std::make_shared<GroundPhotoLibrary>(world.texture_seed);
  library->addClass(0, {GroundPhoto::fromImage(photo, "halves.png")}, 0.004f);
  world.ground_photos = library;
  world.camera.emplace(p);
  const CameraImage frame = CameraRenderer(world, tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 3);
  EXPECT_NEAR(frame.exposure.white_balance[0], 1.021739f, 1e-5f);
  EXPECT_NEAR(frame.exposure.white_balance[2], 1.780158f, 1e-5f);
  const long white = std::lround(srgbLevel(0.542925));
  for (int c = 0; c < 3; ++c) {
    cv::Mat channel;
    cv::extractChannel(frame.image, channel, c);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(channel, &lo, &hi);
    EXPECT_EQ(hi, white) << "channel (BGR) " << c;
  }
}

TEST(CameraRendererResponse, GreyWorldTakesTheLampsCastOutOfTheNight)
{
  // A grey ground under the orange street lamps (1, 0.72, 0.38): without white balance red is
  // brighter than blue; with grey world the frame's channel means agree to a few codes (the noise
  // and the sRGB curve's non-linearity in between).
  CameraResponse::Parameters p;
  const World cast = photoGround(128, 128, 128, p);
  p.white_balance = CameraResponse::WhiteBalance::grey_world;
  const World balanced = photoGround(128, 128, 128, p);
  const Eigen::Isometry3d pose = SensorRig::cameraMounting(0.0, 1.5, 90.0); // under the lamp at the origin
  const cv::Scalar before = cv::mean(CameraRenderer(cast, tinyPinhole(), Lighting::night).render(pose, 0.0, 5).image);
  const cv::Scalar after = cv::mean(CameraRenderer(balanced, tinyPinhole(), Lighting::night).render(pose, 0.0, 5).image);
  EXPECT_GT(before[2] - before[0], 20.0); // BGR: red − blue
  EXPECT_NEAR(after[2], after[1], 3.0);
  EXPECT_NEAR(after[0], after[1], 3.0);
}

TEST(CameraRendererResponse, SensorNoiseGrowsWithTheGain)
{
  // Linear output so that the spread is σ · 255 directly; E_G = 0.127438 · 0.94 = 0.119792.
  CameraResponse::Parameters p;
  p.encoding = CameraResponse::Encoding::linear;
  p.auto_exposure = false;
  for (const float gain : {1.0f, 4.0f}) {
    p.exposure = gain;
    const World world = photoGround(200, 100, 50, p);
    const CameraImage frame = CameraRenderer(world, tinyPinhole(), Lighting::morning).render(lookingDown(), 0.0, 8);
    cv::Mat green;
    cv::extractChannel(frame.image, green, 1);
    cv::Scalar mean, spread;
    cv::meanStdDev(green, mean, spread);
    // σ = gain · √(0.119792 · 20 000 + 144) / 20 000 = gain · 0.0025312 → gain · 0.6455 levels,
    // plus the rounding's 1/√12 = 0.289 levels.
    const double sigma = gain * 0.0025312 * 255.0;
    EXPECT_NEAR(mean[0], gain * 0.119792 * 255.0, 0.1) << gain;
    EXPECT_NEAR(spread[0], std::sqrt(sigma * sigma + 1.0 / 12.0), 0.1 * sigma) << gain;
  }
}

TEST(CameraRendererResponse, SameImageForEveryThreadCount)
{
  CameraResponse::Parameters p; // sRGB, auto exposure, noisy
  const World world = photoGround(120, 140, 90, p);
  CameraRenderer renderer(world, pcl_terrain_test::pinholeCamera(64, 48, 40.0), Lighting::dusk);
  Eigen::Isometry3d pose = SensorRig::cameraMounting(0.0, 0.7, 25.0); // sky in the top rows
  const CameraImage one = renderer.render(pose, 20.0, 4);
  renderer.setThreads(3);
  const CameraImage three = renderer.render(pose, 20.0, 4);
  EXPECT_EQ(one.exposure.total(), three.exposure.total());
  EXPECT_EQ(cv::countNonZero(one.image.reshape(1) != three.image.reshape(1)), 0);
  // Dusk darkens with the stamp: the exposure follows.
  EXPECT_GT(renderer.render(pose, 120.0, 4).exposure.total(), one.exposure.total() * 1.3f);
}

TEST(CameraRendererResponse, WorldWithoutTheBlockKeepsTheLinearCamera)
{
  World world = World::flat(0);
  const CameraImage frame = CameraRenderer(world, tinyPinhole(), Lighting::night).render(lookingDown(), 0.0, 3);
  EXPECT_FLOAT_EQ(frame.exposure.shutter, 1.0f);
  EXPECT_FLOAT_EQ(frame.exposure.gain, 1.0f);
  EXPECT_EQ(frame.exposure.white_balance, (std::array<float, 3>{1.0f, 1.0f, 1.0f}));
}

/** A minimal world file with `camera` lines appended. */
std::string
worldWithCamera(const std::string& camera)
{
  return "classes: [{name: asphalt}]\ndefault_class: asphalt\nregions: []\n" + camera;
}

TEST(WorldReaderCamera, ReadsTheBlockWithItsDefaults)
{
  EXPECT_FALSE(io::parseWorld(worldWithCamera(""), "w.yaml").camera.has_value());
  const World defaults = io::parseWorld(worldWithCamera("camera: {}\n"), "w.yaml");
  ASSERT_TRUE(defaults.camera.has_value());
  const CameraResponse::Parameters& d = defaults.camera->parameters();
  EXPECT_EQ(d.encoding, CameraResponse::Encoding::srgb);
  EXPECT_TRUE(d.auto_exposure);
  EXPECT_FLOAT_EQ(d.target_mean, 0.18f);
  EXPECT_FLOAT_EQ(d.max_gain, 16.0f);
  EXPECT_EQ(d.white_balance, CameraResponse::WhiteBalance::none);
  EXPECT_FLOAT_EQ(d.max_white_balance_gain, 4.0f);
  const World w = io::parseWorld(
      worldWithCamera("camera: {response: linear, auto_exposure: false, target_mean: 0.3, exposure: 2, max_gain: 8, "
                      "full_well: 9000, read_noise: 5, white_balance: grey_world, max_white_balance_gain: 2.5}\n"),
      "w.yaml");
  const CameraResponse::Parameters& p = w.camera->parameters();
  EXPECT_EQ(p.encoding, CameraResponse::Encoding::linear);
  EXPECT_FALSE(p.auto_exposure);
  EXPECT_FLOAT_EQ(p.target_mean, 0.3f);
  EXPECT_FLOAT_EQ(p.exposure, 2.0f);
  EXPECT_FLOAT_EQ(p.max_gain, 8.0f);
  EXPECT_FLOAT_EQ(p.full_well_electrons, 9000.0f);
  EXPECT_FLOAT_EQ(p.read_noise_electrons, 5.0f);
  EXPECT_EQ(p.white_balance, CameraResponse::WhiteBalance::grey_world);
  EXPECT_FLOAT_EQ(p.max_white_balance_gain, 2.5f);
  auto balance = [](const std::string& camera) {
    return io::parseWorld(worldWithCamera(camera), "w.yaml").camera->parameters().white_balance;
  };
  EXPECT_EQ(balance("camera: {white_balance: white_patch}\n"), CameraResponse::WhiteBalance::white_patch);
  EXPECT_EQ(balance("camera: {white_balance: none}\n"), CameraResponse::WhiteBalance::none);
}

TEST(WorldReaderCamera, BadBlocksAreRefusedNamingFileLineAndKey)
{
  auto error = [](const std::string& camera) {
    return errorMessage<InvalidInput>([&] { io::parseWorld(worldWithCamera(camera), "w.yaml"); });
  };
  EXPECT_EQ(error("camera: {response: gamma}\n"), "w.yaml:4: camera.response = 'gamma'; expected linear or srgb");
  EXPECT_EQ(error("camera: {auto_exposure: sometimes}\n"),
            "w.yaml:4: camera.auto_exposure = 'sometimes' is not true or false");
  EXPECT_EQ(error("camera: {target_mean: 1.5}\n"), "w.yaml:4: camera.target_mean = 1.500000; expected in [0.010000, 0.990000]");
  EXPECT_EQ(error("camera: {max_gain: 0.5}\n"), "w.yaml:4: camera.max_gain = 0.500000; expected in [1.000000, 1000.000000]");
  EXPECT_EQ(error("camera: {exposure: dim}\n"), "w.yaml:4: camera.exposure = 'dim' is not a number");
  EXPECT_EQ(error("camera: {full_well: 0}\n"), "w.yaml:4: camera.full_well = 0.000000; expected in [1.000000, 10000000.000000]");
  EXPECT_EQ(error("camera: {read_noise: -1}\n"), "w.yaml:4: camera.read_noise = -1.000000; expected in [0.000000, 10000.000000]");
  EXPECT_EQ(error("camera: {white_balance: auto}\n"),
            "w.yaml:4: camera.white_balance = 'auto'; expected none, grey_world or white_patch");
  EXPECT_EQ(error("camera: {max_white_balance_gain: 0.5}\n"),
            "w.yaml:4: camera.max_white_balance_gain = 0.500000; expected in [1.000000, 100.000000]");
  EXPECT_EQ(error("camera: {gamma: 2.2}\n"),
            "w.yaml:4: unknown key 'gamma' in camera; expected one of response, auto_exposure, target_mean, exposure, "
            "max_gain, full_well, read_noise, white_balance, max_white_balance_gain");
  EXPECT_EQ(error("camera: srgb\n"), "w.yaml:4: camera is not a mapping; expected key: value pairs");
}

} // namespace
