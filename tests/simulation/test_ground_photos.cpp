// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Real photographs on the simulated ground (issue 16): preparation, placement, the world file's
// ground_photos block and the camera renderer's use of them, on tiny photo folders the tests write.
#include <error_message.h>
#include <pinhole_camera.h>
#include <scratch_directory.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/camera_renderer.h>
#include <pcl_terrain/simulation/ground_photos.h>
#include <pcl_terrain/simulation/robot.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::ScratchDirectoryTest;

// sRGB → linear by IEC 61966-2-1, ((c / 255 + 0.055) / 1.055)^2.4, worked out by hand.
constexpr float linear_200 = 0.577580f;
constexpr float linear_100 = 0.127438f;
constexpr float linear_50 = 0.031896f;

/** A 4 × 4 photo: the left two columns sRGB (200, 100, 50), the right two (50, 100, 200); BGR. */
cv::Mat
twoColourPhoto()
{
  cv::Mat image(4, 4, CV_8UC3, cv::Scalar(50, 100, 200));
  image.colRange(2, 4).setTo(cv::Scalar(200, 100, 50));
  return image;
}

/** A uniform BGR photo of sRGB (r, g, b). */
cv::Mat
uniformPhoto(int r, int g, int b, int size = 8)
{
  return cv::Mat(size, size, CV_8UC3, cv::Scalar(b, g, r));
}

/** An RGBA photo whose opaque pixels are pure green or blue and whose transparent ones are red. */
cv::Mat
maskedPhoto()
{
  cv::Mat image(6, 8, CV_8UC4, cv::Scalar(0, 0, 255, 0)); // transparent red
  image(cv::Rect(2, 1, 4, 4)).setTo(cv::Scalar(0, 255, 0, 255));
  image(cv::Rect(2, 1, 2, 2)).setTo(cv::Scalar(255, 0, 0, 255));
  image.at<cv::Vec4b>(3, 4) = cv::Vec4b(0, 0, 255, 0); // a transparent hole inside the box
  return image;
}

TEST(GroundPhoto, FromImageDecodesSrgbToLinear)
{
  const GroundPhoto photo = GroundPhoto::fromImage(twoColourPhoto(), "two.png");
  ASSERT_EQ(photo.linear_rgb.size(), cv::Size(4, 4));
  const cv::Vec3f left = photo.linear_rgb.at<cv::Vec3f>(1, 0), right = photo.linear_rgb.at<cv::Vec3f>(1, 3);
  EXPECT_NEAR(left[0], linear_200, 1e-5f);
  EXPECT_NEAR(left[1], linear_100, 1e-5f);
  EXPECT_NEAR(left[2], linear_50, 1e-5f);
  EXPECT_NEAR(right[0], linear_50, 1e-5f);
  EXPECT_NEAR(right[2], linear_200, 1e-5f);
  EXPECT_NEAR(srgbToLinear(0), 0.0f, 1e-7f);
  EXPECT_NEAR(srgbToLinear(10), 10.0f / 255.0f / 12.92f, 1e-7f); // the linear toe
  EXPECT_NEAR(srgbToLinear(255), 1.0f, 1e-6f);
}

TEST(GroundPhoto, SampleIsBilinearAndMirroredBeyondTheEdges)
{
  const GroundPhoto photo = GroundPhoto::fromImage(twoColourPhoto(), "two.png");
  // Halfway between columns 1 and 2: the mean of the two colours.
  EXPECT_NEAR(photo.sample(1.5f, 1.0f).x(), 0.5f * (linear_200 + linear_50), 1e-5f);
  EXPECT_NEAR(photo.sample(1.25f, 2.0f).x(), 0.75f * linear_200 + 0.25f * linear_50, 1e-5f);
  // Mirrored with period 2 · (4 − 1) = 6: u = −1 shows column 1, u = 4 column 2, u = 6 column 0.
  EXPECT_NEAR(photo.sample(-1.0f, 0.0f).x(), linear_200, 1e-5f);
  EXPECT_NEAR(photo.sample(4.0f, 0.0f).x(), linear_50, 1e-5f);
  EXPECT_NEAR(photo.sample(6.0f, 0.0f).x(), linear_200, 1e-5f);
}

TEST(GroundPhoto, TransparentPixelsTakeTheNearestOpaqueColour)
{
  const GroundPhoto photo = GroundPhoto::fromImage(maskedPhoto(), "masked.png");
  // Cropped to the opaque box (4 × 4), the hole filled from an opaque neighbour: never red.
  ASSERT_EQ(photo.linear_rgb.size(), cv::Size(4, 4));
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 4; ++u) {
      const cv::Vec3f p = photo.linear_rgb.at<cv::Vec3f>(v, u);
      EXPECT_EQ(p[0], 0.0f) << u << "," << v;
      EXPECT_NEAR(p[1] + p[2], 1.0f, 1e-6f) << u << "," << v;
    }
  EXPECT_NEAR(photo.linear_rgb.at<cv::Vec3f>(0, 0)[2], 1.0f, 1e-6f); // the blue corner
  EXPECT_NEAR(photo.linear_rgb.at<cv::Vec3f>(2, 2)[1], 1.0f, 1e-6f); // the hole: its green neighbours
}

TEST(GroundPhoto, ImageWithoutOpaquePixelOrOfAnotherTypeIsRefused)
{
  const cv::Mat clear(4, 4, CV_8UC4, cv::Scalar(10, 20, 30, 0));
  EXPECT_EQ(errorMessage<InvalidInput>([&] { GroundPhoto::fromImage(clear, "clear.png"); }),
            "clear.png: the ground photo has no opaque pixel (alpha >= 128); expected a surface to show");
  const cv::Mat deep(4, 4, CV_16UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(errorMessage<InvalidInput>([&] { GroundPhoto::fromImage(deep, "deep.tif"); }),
            "deep.tif: a ground photo of 3 channel(s) of depth 2; expected 8-bit grey, BGR or BGRA");
}

GroundPhotoLibrary
twoPhotoLibrary(std::uint32_t seed, float metres_per_pixel = 0.01f)
{
  GroundPhotoLibrary library(seed);
  library.addClass(0, {GroundPhoto::fromImage(twoColourPhoto(), "a"), GroundPhoto::fromImage(uniformPhoto(30, 60, 90), "b")},
                   metres_per_pixel);
  return library;
}

TEST(GroundPhotoLibrary, PixelStepFollowsMetresPerPixelWithinTheJitter)
{
  const GroundPhotoLibrary library = twoPhotoLibrary(7, 0.01f);
  for (const Eigen::Vector2f& at : {Eigen::Vector2f(0.3f, 0.4f), Eigen::Vector2f(-5.1f, 7.7f), Eigen::Vector2f(9.2f, 1.1f)}) {
    const PhotoPlacement p = library.placement(0, 2, at.x(), at.y());
    // 0.01 m a pixel, ± 10 %: 1 / (0.01 · 1.1) … 1 / (0.01 · 0.9) pixels a metre.
    EXPECT_GE(p.pixels_per_metre, 1.0f / 0.011f - 1e-3f);
    EXPECT_LE(p.pixels_per_metre, 1.0f / 0.009f + 1e-3f);
    // 5 cm along any direction inside the tile moves 5 cm · pixels_per_metre in the photo.
    const Eigen::Vector2f a = GroundPhotoLibrary::photoPixel(p, at.x(), at.y());
    const Eigen::Vector2f b = GroundPhotoLibrary::photoPixel(p, at.x() + 0.03f, at.y() + 0.04f);
    EXPECT_NEAR((b - a).norm(), 0.05f * p.pixels_per_metre, 1e-3f);
    const Eigen::Vector2f centre = GroundPhotoLibrary::photoPixel(p, p.tile_centre.x(), p.tile_centre.y());
    EXPECT_NEAR((centre - p.offset_px).norm(), 0.0f, 1e-5f);
  }
}

TEST(GroundPhotoLibrary, PlacementDiffersBetweenRegionsAndTilesAndRepeatsForTheSeed)
{
  const GroundPhotoLibrary library = twoPhotoLibrary(7), again = twoPhotoLibrary(7), other = twoPhotoLibrary(8);
  const PhotoPlacement r1 = library.placement(0, 1, 0.5f, 0.5f), r2 = library.placement(0, 2, 0.5f, 0.5f);
  EXPECT_NE(r1.cos_yaw, r2.cos_yaw);
  EXPECT_NE(r1.offset_px, r2.offset_px);
  // The same tile (2 m) gives the same placement anywhere in it; the next tile another.
  const PhotoPlacement same_tile = library.placement(0, 1, 1.9f, 0.1f), next_tile = library.placement(0, 1, 2.1f, 0.5f);
  EXPECT_EQ(same_tile.cos_yaw, r1.cos_yaw);
  EXPECT_EQ(same_tile.offset_px, r1.offset_px);
  EXPECT_NE(next_tile.cos_yaw, r1.cos_yaw);
  EXPECT_EQ(again.placement(0, 1, 0.5f, 0.5f).offset_px, r1.offset_px);
  EXPECT_NE(other.placement(0, 1, 0.5f, 0.5f).offset_px, r1.offset_px);
  // Both photos are drawn somewhere among 100 tiles.
  int first = 0;
  for (int k = 0; k < 100; ++k)
    first += library.placement(0, 0, 2.0f * static_cast<float>(k) + 1.0f, 1.0f).photo == 0;
  EXPECT_GT(first, 20);
  EXPECT_LT(first, 80);
}

TEST(GroundPhotoLibrary, ColourIsThePhotoAtThePlacedPixel)
{
  const GroundPhotoLibrary library = twoPhotoLibrary(3);
  for (const Eigen::Vector2f& at : {Eigen::Vector2f(0.31f, 0.77f), Eigen::Vector2f(-3.3f, 2.2f)}) {
    const PhotoPlacement p = library.placement(0, 4, at.x(), at.y());
    const Eigen::Vector2f uv = GroundPhotoLibrary::photoPixel(p, at.x(), at.y());
    const Eigen::Vector3f expected = library.photos(0)[static_cast<std::size_t>(p.photo)].sample(uv.x(), uv.y());
    EXPECT_TRUE(library.colour(0, 4, at.x(), at.y()).isApprox(expected));
  }
  EXPECT_FALSE(library.hasPhotos(1));
  EXPECT_TRUE(library.photos(1).empty());
}

TEST(GroundPhotoSampler, ColoursAreTheLibrarysAcrossTilesRegionsAndClasses)
{
  GroundPhotoLibrary library(5, GroundPhotoLibrary::Parameters{0.25f, 0.2f});
  library.addClass(0, {GroundPhoto::fromImage(twoColourPhoto(), "a"), GroundPhoto::fromImage(maskedPhoto(), "b")}, 0.01f);
  library.addClass(2, {GroundPhoto::fromImage(maskedPhoto(), "c")}, 0.02f);
  GroundPhotoSampler sampler(library);
  int compared = 0;
  // A raster crossing many tiles, switching region and class as the renderer's rows do.
  for (float y = -1.0f; y < 1.0f; y += 0.037f)
    for (float x = -1.0f; x < 1.0f; x += 0.013f) {
      const int cls = x < 0.3f ? 0 : 2, region = y < 0.0f ? -1 : 4;
      const Eigen::Vector3f expected = library.colour(cls, region, x, y);
      ASSERT_EQ(sampler.colour(cls, region, x, y), expected) << x << " " << y;
      ++compared;
    }
  EXPECT_GT(compared, 8000);
}

TEST(GroundPhotoLibrary, BadParametersAreRefused)
{
  GroundPhotoLibrary::Parameters bad;
  bad.tile_m = 0.0f;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { GroundPhotoLibrary(1, bad); }).find("tile_m"), std::string::npos);
  GroundPhotoLibrary library(1);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { library.addClass(0, {}, 0.01f); }).find("class 0: no photos; expected at least one"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] {
              library.addClass(0, {GroundPhoto::fromImage(twoColourPhoto(), "a")}, 0.0f);
            }).find("metres_per_pixel"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { library.colour(2, 0, 0.0f, 0.0f); }).find("class 2 has no photos"),
            std::string::npos);
}

/** Tiny photo folders and a world file naming them, below the test's directory. */
class GroundPhotosWorld : public ScratchDirectoryTest {
protected:
  void
  SetUp() override
  {
    ScratchDirectoryTest::SetUp();
    std::filesystem::create_directories(path("photos/flat"));
    std::filesystem::create_directories(path("photos/rough"));
    for (int k = 0; k < 4; ++k)
      cv::imwrite(path("photos/flat/" + std::to_string(k) + ".png"), uniformPhoto(40 * (k + 1), 100, 50));
    cv::imwrite(path("photos/rough/0.png"), maskedPhoto());
  }

  /** The world: asphalt everywhere, gravel in a square; `block` is its ground_photos block. */
  std::string
  worldFile(const std::string& block)
  {
    write("world.yaml", "classes: [asphalt, gravel]\n"
                            "default_class: asphalt\n"
                            "regions:\n"
                            "  - {class: gravel, rectangle: [2, 2, 6, 6]}\n" +
                                block);
    return path("world.yaml");
  }

  std::string
  readError(const std::string& block, const io::WorldReadOptions& options = {})
  {
    const std::string file = worldFile(block);
    return errorMessage<InvalidInput>([&] { io::readWorld(file, options); });
  }
};

const std::string good_block = "ground_photos:\n"
                               "  root: photos\n"
                               "  metres_per_pixel: 0.01\n"
                               "  classes:\n"
                               "    asphalt: [flat]\n"
                               "    gravel: {folders: [rough, flat], metres_per_pixel: 0.02}\n";

TEST_F(GroundPhotosWorld, ReaderLoadsTheClassFoldersRelativeToTheWorldFile)
{
  const World world = io::readWorld(worldFile(good_block));
  ASSERT_TRUE(world.ground_photos);
  EXPECT_EQ(world.ground_photos->photos(0).size(), 4u);
  EXPECT_EQ(world.ground_photos->photos(1).size(), 5u);
  EXPECT_EQ(world.ground_photos->photos(1)[0].linear_rgb.size(), cv::Size(4, 4)); // rough/0.png, cropped
  EXPECT_NEAR(world.ground_photos->placement(1, 0, 3.0f, 3.0f).pixels_per_metre, 50.0f, 5.0f + 1e-3f);
  EXPECT_EQ(world.ground_photos->parameters().tile_m, 2.0f);
  // The override of the root: a folder given on the command line.
  io::WorldReadOptions options;
  options.ground_photos_root = path("photos");
  EXPECT_EQ(io::readWorld(worldFile("ground_photos:\n  root: elsewhere\n  classes: {asphalt: [flat]}\n"), options)
                .ground_photos->photos(0)
                .size(),
            4u);
}

TEST_F(GroundPhotosWorld, EvenAndOddSubsetsAreDisjointHalvesBySortedName)
{
  const std::string block = "ground_photos:\n  root: photos\n  subset: even\n  classes: {asphalt: [flat]}\n";
  const World even = io::readWorld(worldFile(block));
  io::WorldReadOptions odd_options;
  odd_options.ground_photos_subset = "odd";
  const World odd = io::readWorld(worldFile(block), odd_options);
  // flat/0.png … 3.png are sRGB red 40, 80, 120, 160: even = {0, 2}, odd = {1, 3}.
  ASSERT_EQ(even.ground_photos->photos(0).size(), 2u);
  ASSERT_EQ(odd.ground_photos->photos(0).size(), 2u);
  auto red = [](const World& w, std::size_t k) { return w.ground_photos->photos(0)[k].linear_rgb.at<cv::Vec3f>(0, 0)[0]; };
  EXPECT_NEAR(red(even, 0), srgbToLinear(40), 1e-6f);
  EXPECT_NEAR(red(even, 1), srgbToLinear(120), 1e-6f);
  EXPECT_NEAR(red(odd, 0), srgbToLinear(80), 1e-6f);
  EXPECT_NEAR(red(odd, 1), srgbToLinear(160), 1e-6f);
}

TEST_F(GroundPhotosWorld, BadBlocksAreRefusedNamingFileLineKeyAndPath)
{
  const std::string file = path("world.yaml");
  EXPECT_EQ(readError("ground_photos:\n  root: nowhere\n  classes: {asphalt: [flat]}\n"),
            file + ":6: ground_photos.root '" + path("nowhere") +
                "' is not a folder; expected a folder of class folders (e.g. deep-pavements' images/), or give "
                "`simulate --ground-photos DIR`");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {asphalt: [flat, missing]}\n"),
            file + ":7: ground_photos.classes.asphalt: folder '" + path("photos/missing") +
                "' does not exist; expected a folder of photographs");
  std::filesystem::create_directories(path("photos/empty"));
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {asphalt: [empty]}\n"),
            file + ":7: ground_photos.classes.asphalt: folder '" + path("photos/empty") +
                "' has 0 files, none in subset 'all'; expected at least one photograph");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  subset: odd\n  classes: {gravel: [rough]}\n"),
            file + ":8: ground_photos.classes.gravel: folder '" + path("photos/rough") +
                "' has 1 files, none in subset 'odd'; expected at least one photograph");
  write("photos/flat/4.png", "not an image at all");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {asphalt: [flat]}\n"),
            file + ":7: ground_photos.classes.asphalt: " + path("photos/flat/4.png") +
                ": cannot decode the image (not PNG, JPEG, TIFF, … or corrupt)");
  std::filesystem::remove(path("photos/flat/4.png"));
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  metres_per_pixel: 0\n  classes: {asphalt: [flat]}\n"),
            file + ":7: ground_photos.metres_per_pixel = 0.000000; expected in [0.000100, 0.100000]");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {asphalt: {folders: [flat], metres_per_pixel: 1}}\n"),
            file + ":7: ground_photos.classes.asphalt.metres_per_pixel = 1.000000; expected in [0.000100, 0.100000]");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  tile_m: -1\n  classes: {asphalt: [flat]}\n"),
            file + ":7: ground_photos.tile_m = -1.000000; expected in [0.100000, 100.000000]");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  subset: half\n  classes: {asphalt: [flat]}\n"),
            file + ":7: ground_photos.subset = 'half'; expected all, even or odd");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  scale: 2\n  classes: {asphalt: [flat]}\n"),
            file + ":7: unknown key 'scale' in ground_photos; expected one of root, metres_per_pixel, tile_m, "
                   "scale_jitter, subset, classes");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {sand: [flat]}\n"),
            file + ":7: unknown class 'sand'; expected one of asphalt, gravel");
  EXPECT_EQ(readError("ground_photos:\n  root: photos\n  classes: {asphalt: flat}\n"),
            file + ":7: ground_photos.classes.asphalt is not a list of folders; expected [folder, …] or {folders: [" 
                   "…], metres_per_pixel: m}");
  io::WorldReadOptions options;
  options.ground_photos_root = path("photos");
  EXPECT_EQ(readError("", options), file + ":1: --ground-photos " + path("photos") +
                                        " given, but the world has no ground_photos block; expected one naming the "
                                        "class folders per class");
}

/** A camera 1.5 m over (x, y) looking straight down, and a pinhole of 64 × 48 px. */
Eigen::Isometry3d
downward(double x, double y)
{
  Eigen::Isometry3d pose = SensorRig::cameraMounting(0.0, 1.5, 90.0);
  pose.translation() += Eigen::Vector3d(x, y, 0.0);
  return pose;
}

CameraModel
smallPinhole()
{
  return pcl_terrain_test::pinholeCamera(64, 48, 60.0);
}

TEST(CameraRendererPhotos, GroundBelowShowsThePhotoColourInLinearLight)
{
  World world = World::flat(0);
  auto library = std::make_shared<GroundPhotoLibrary>(world.texture_seed);
  library->addClass(0, {GroundPhoto::fromImage(uniformPhoto(200, 100, 50), "uniform.png")}, 0.004f);
  world.ground_photos = library;
  const CameraRenderer renderer(world, smallPinhole(), Lighting::morning);
  const CameraImage frame = renderer.render(downward(1.0, 1.0), 0.0, 5);
  // Morning, flat open ground: irradiance = ambient (0.92, 0.94, 1.0); 8-bit = 255 · albedo · ambient,
  // the mean of 16 × 16 pixels has noise of 0.012 · 255 / 16 ≈ 0.2 levels.
  const cv::Scalar mean = cv::mean(frame.image(cv::Rect(24, 16, 16, 16)));
  EXPECT_NEAR(mean[2], 255.0 * linear_200 * 0.92 + 0.5, 1.0);
  EXPECT_NEAR(mean[1], 255.0 * linear_100 * 0.94 + 0.5, 1.0);
  EXPECT_NEAR(mean[0], 255.0 * linear_50 * 1.0 + 0.5, 1.0);
}

TEST(CameraRendererPhotos, TransparentPixelsNeverReachTheImage)
{
  World world = World::flat(0);
  auto library = std::make_shared<GroundPhotoLibrary>(world.texture_seed);
  library->addClass(0, {GroundPhoto::fromImage(maskedPhoto(), "masked.png")}, 0.01f);
  world.ground_photos = library;
  const CameraRenderer renderer(world, smallPinhole(), Lighting::midday);
  for (const Eigen::Vector2d& at : {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(-7.0, 3.0), Eigen::Vector2d(5.0, -9.0)}) {
    cv::Mat bgr[3];
    cv::split(renderer.render(downward(at.x(), at.y()), 0.0, 1).image, bgr);
    // Opaque pixels are pure green or blue: red is sensor noise only (σ 0.008 · 255 ≈ 2 levels).
    double red_max = 0.0;
    cv::minMaxLoc(bgr[2], nullptr, &red_max);
    EXPECT_LT(red_max, 15.0) << at.transpose();
    EXPECT_GT(cv::mean(bgr[0])[0] + cv::mean(bgr[1])[0], 100.0) << at.transpose();
  }
}

TEST(CameraRendererPhotos, SameImageForEveryThreadCountAndRun)
{
  World world = World::flat(0);
  auto library = std::make_shared<GroundPhotoLibrary>(world.texture_seed, GroundPhotoLibrary::Parameters{0.3f, 0.1f});
  library->addClass(0, {GroundPhoto::fromImage(twoColourPhoto(), "a"), GroundPhoto::fromImage(maskedPhoto(), "b")}, 0.02f);
  world.ground_photos = library;
  CameraRenderer renderer(world, smallPinhole(), Lighting::dusk);
  const CameraImage one = renderer.render(downward(0.4, 0.2), 3.0, 9), again = renderer.render(downward(0.4, 0.2), 3.0, 9);
  renderer.setThreads(3);
  const CameraImage three = renderer.render(downward(0.4, 0.2), 3.0, 9);
  EXPECT_EQ(cv::countNonZero(one.image.reshape(1) != again.image.reshape(1)), 0);
  EXPECT_EQ(cv::countNonZero(one.image.reshape(1) != three.image.reshape(1)), 0);
  // 0.3 m tiles under a 1.5 m × 1.1 m view: several placements, so the view is not one colour.
  cv::Scalar mean, spread;
  cv::meanStdDev(one.image, mean, spread);
  EXPECT_GT(spread[0] + spread[2], 10.0);
}

TEST(CameraRendererPhotos, ClassesWithoutPhotosRenderBitIdenticallyToTheProceduralPath)
{
  // Photos for grass only: a world of asphalt renders as without them, a world of grass does not.
  for (const int ground : {0, 2}) {
    const World procedural = World::flat(ground);
    World with_photos = procedural;
    auto library = std::make_shared<GroundPhotoLibrary>(procedural.texture_seed);
    library->addClass(2, {GroundPhoto::fromImage(twoColourPhoto(), "a")}, 0.004f);
    with_photos.ground_photos = library;
    Eigen::Isometry3d pose = SensorRig::cameraMounting(0.0, 0.7, 25.0);
    pose.translation() += Eigen::Vector3d(3.0, 1.0, 0.0);
    const CameraImage a = CameraRenderer(procedural, smallPinhole(), Lighting::midday).render(pose, 0.0, 2);
    const CameraImage b = CameraRenderer(with_photos, smallPinhole(), Lighting::midday).render(pose, 0.0, 2);
    ASSERT_GT(cv::countNonZero(a.labels == ground), 1000);
    EXPECT_EQ(cv::countNonZero(a.labels != b.labels), 0);
    const int differing = cv::countNonZero(a.image.reshape(1) != b.image.reshape(1));
    if (ground == 0)
      EXPECT_EQ(differing, 0);
    else
      EXPECT_GT(differing, 1000);
  }
}

TEST(CampusLoopPhotos, IsTheCampusLoopWithDeepPavementsMappedPerClass)
{
  const std::string photos = std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/deep-pavements/images";
  if (!std::filesystem::is_directory(photos))
    GTEST_SKIP() << "real data not found at " << photos
                 << " (set PCL_TERRAIN_SHARED_DATA_DIR to the shared data folder to run this test)";
  io::WorldReadOptions options;
  options.ground_photos_root = photos;
  options.ground_photos_subset = "odd";
  const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop_photos.yaml", options);
  const World procedural = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  ASSERT_EQ(world.regions.size(), procedural.regions.size());
  for (std::size_t r = 0; r < world.regions.size(); ++r) {
    EXPECT_EQ(world.regions[r].class_index, procedural.regions[r].class_index);
    EXPECT_EQ(world.regions[r].polygon, procedural.regions[r].polygon);
  }
  EXPECT_EQ(world.obstacles.size(), procedural.obstacles.size());
  EXPECT_EQ(world.texture_seed, procedural.texture_seed);
  // 100 files a folder, half of them odd: asphalt 50, cobblestones (cobblestone + sett) 100,
  // grass 50, gravel (gravel + compacted) 100, tiles (paving_stones + concrete_plates) 100.
  const std::vector<std::size_t> expected{50, 100, 50, 100, 100};
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(world.ground_photos->photos(k).size(), expected[static_cast<std::size_t>(k)]) << world.materials[static_cast<std::size_t>(k)].name;
}

} // namespace
