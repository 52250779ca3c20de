// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/features/colour_texture.h>
#include <pcl_terrain/features/ground_view.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

namespace {

using pcl_terrain::ImageFeatureType;
using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

/** An empty grid (default geometry: x ∈ [0, 8), y ∈ [−4, 4), 20 cm cells, 40 columns) whose ground
 * lies `height` below the LiDAR, level. */
pcl_terrain::TerrainGrid
levelGrid(float height)
{
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setInputCloud(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>());
  builder.setGroundTransform(Eigen::Isometry3f(Eigen::Translation3f(0.0f, 0.0f, height)));
  pcl_terrain::TerrainGrid grid;
  builder.compute(grid);
  return grid;
}

cv::Mat
randomImage(int width, int height, int type)
{
  std::mt19937 rng{42};
  std::uniform_int_distribution<int> value(0, 255);
  cv::Mat image(height, width, type);
  for (auto it = image.begin<std::uint8_t>(); it != image.end<std::uint8_t>(); ++it)
    *it = static_cast<std::uint8_t>(value(rng));
  return image;
}

class DownwardGroundView : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    // 1 m above a level ground, looking straight down with image up = forward (camera x = −y,
    // y = −x, z = −z of the LiDAR) and f = 100 px: one image pixel is 1 cm of ground, pixel
    // (u, v) sees x = (99.5 − v) / 100, y = (99.5 − u) / 100.
    camera_.width = 200;
    camera_.height = 200;
    camera_.fx = camera_.fy = 100.0;
    camera_.cx = camera_.cy = 99.5;
    Eigen::Matrix3d r;
    r << 0, -1, 0, -1, 0, 0, 0, 0, -1;
    camera_.camera_T_lidar.linear() = r;
    grid_ = levelGrid(1.0f);
  }
  pcl_terrain::CameraModel camera_;
  pcl_terrain::TerrainGrid grid_;
};

TEST_F(DownwardGroundView, ViewAtTheImagesOwnScaleIsTheImageShifted)
{
  // Cells (row 0, col 19): x ∈ [0, 0.2), y ∈ [−0.2, 0) and (row 1, col 20): x ∈ [0.2, 0.4),
  // y ∈ [0, 0.2). Their box with a 3 px margin at 1 cm a pixel: x_top = 0.43, y_left = 0.23,
  // 46 × 46 px. View pixel (u, v) is the ground point (0.43 − (v + ½)/100, 0.23 − (u + ½)/100),
  // seen by image pixel (99.5 − 23 + u + ½, 99.5 − 43 + v + ½) = (77 + u, 57 + v).
  const cv::Mat image = randomImage(200, 200, CV_8UC3);
  const int near_right = grid_.cellAt(0.1f, -0.1f), far_left = grid_.cellAt(0.3f, 0.1f);
  const auto view = pcl_terrain::rectifyGroundCells(image, grid_, camera_, {near_right, far_left}, 0.01f, 3);
  ASSERT_EQ(view.image.size(), cv::Size(46, 46));
  EXPECT_NEAR(view.x_top, 0.43f, 1e-6f);
  EXPECT_NEAR(view.y_left, 0.23f, 1e-6f);
  EXPECT_EQ(cv::norm(view.image, image(cv::Rect(77, 57, 46, 46)), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(view.seen), 46 * 46);
  // Forward is up and the right is right: the far left cell is the top left square.
  ASSERT_EQ(view.cells.size(), 2u);
  EXPECT_EQ(view.cells[0], cv::Rect(23, 23, 20, 20));
  EXPECT_EQ(view.cells[1], cv::Rect(3, 3, 20, 20));
  EXPECT_TRUE(view.masks[0].empty());
  EXPECT_TRUE(view.masks[1].empty());
}

TEST_F(DownwardGroundView, HalfResolutionSamplesEveryOtherPixelPair)
{
  // At 2 cm a pixel view pixel (u, v) is the ground point (0.26 − (v + ½)/50, 0.06 − (u + ½)/50)
  // of cell (row 0, col 19) with a 3 px margin: image (99.5 − 6 + 2u + 1, 99.5 − 26 + 2v + 1) =
  // (94.5 + 2u, 74.5 + 2v), the mean of four pixels.
  const cv::Mat image = randomImage(200, 200, CV_8UC1);
  const auto view = pcl_terrain::rectifyGroundCells(image, grid_, camera_, {grid_.cellAt(0.1f, -0.1f)}, 0.02f, 3);
  ASSERT_EQ(view.image.size(), cv::Size(16, 16));
  EXPECT_EQ(view.cells[0], cv::Rect(3, 3, 10, 10));
  for (int v = 0; v < 16; ++v)
    for (int u = 0; u < 16; ++u) {
      const int image_u = 94 + 2 * u, image_v = 74 + 2 * v;
      const double mean = (image.at<std::uint8_t>(image_v, image_u) + image.at<std::uint8_t>(image_v, image_u + 1) +
                           image.at<std::uint8_t>(image_v + 1, image_u) + image.at<std::uint8_t>(image_v + 1, image_u + 1)) /
                          4.0;
      EXPECT_NEAR(view.image.at<std::uint8_t>(v, u), mean, 0.5 + 1e-9) << u << ", " << v;
    }
}

TEST_F(DownwardGroundView, CellBeyondTheImageEdgeIsMaskedWhereUnseen)
{
  // A 190 px wide image sees y > (99.5 − 189.5) / 100 = −0.9: of the cell y ∈ [−1.0, −0.8) (column
  // 15) only the left 10 of its 20 view columns.
  camera_.width = 190;
  const cv::Mat image = randomImage(190, 200, CV_8UC3);
  const auto view = pcl_terrain::rectifyGroundCells(image, grid_, camera_, {grid_.cellAt(0.1f, -0.9f)}, 0.01f, 0);
  ASSERT_EQ(view.masks.size(), 1u);
  ASSERT_EQ(view.masks[0].size(), cv::Size(20, 20));
  EXPECT_EQ(cv::countNonZero(view.masks[0]), 200);
  EXPECT_EQ(cv::countNonZero(view.masks[0].colRange(0, 10)), 200);
}

TEST_F(DownwardGroundView, RectifiedSetAtTheImagesScaleIsColourTextureOfTheSamePixels)
{
  // At 1 cm a pixel the view is the image shifted (above), so each cell's descriptor is
  // colour_texture of its square in the image.
  const cv::Mat image = randomImage(200, 200, CV_8UC3);
  pcl_terrain::ImageFeatureParameters plain, rectified;
  plain.type = ImageFeatureType::colour_texture;
  rectified.type = ImageFeatureType::colour_texture_rectified;
  rectified.ground_resolution_mm = 10.0f;
  const auto features = pcl_terrain::ImageCellFeatureExtractor(rectified).compute(image, grid_, camera_);
  ASSERT_EQ(features.values.cols(), pcl_terrain::imageFeatureLength(ImageFeatureType::colour_texture));
  ASSERT_EQ(features.cells.size(), 50u); // x ∈ [0, 1), y ∈ [−1, 1): 5 × 10 cells of 400 px
  const auto view = pcl_terrain::rectifyGroundCells(image, grid_, camera_, features.cells, 0.01f, 3);
  const cv::Point shift(static_cast<int>(std::lround(100.0f - 100.0f * view.y_left)),
                        static_cast<int>(std::lround(100.0f - 100.0f * view.x_top)));
  std::vector<pcl_terrain::CellPatch> squares;
  std::vector<Eigen::Index> rows;
  for (std::size_t i = 0; i < features.cells.size(); ++i) {
    pcl_terrain::CellPatch square;
    square.bounds = view.cells[i] + shift;
    // At the image's border the patterns' circles leave the image ("outside"), not the view.
    if (square.bounds.x < 3 || square.bounds.y < 3 || square.bounds.br().x > 197 || square.bounds.br().y > 197)
      continue;
    squares.push_back(square);
    rows.push_back(static_cast<Eigen::Index>(i));
  }
  ASSERT_EQ(squares.size(), 4u * 8u); // rows 0–3 and columns 16–23 of the grid
  const auto expected = pcl_terrain::ImageCellFeatureExtractor(plain).computePatches(image, squares);
  for (std::size_t k = 0; k < squares.size(); ++k)
    for (Eigen::Index c = 0; c < expected.cols(); ++c)
      EXPECT_FLOAT_EQ(features.values(rows[k], c), expected(static_cast<Eigen::Index>(k), c))
          << "cell " << features.cells[static_cast<std::size_t>(rows[k])] << ", column " << c;
}

TEST_F(DownwardGroundView, GreyImageGivesTheFeaturesOfItsBgrCopy)
{
  const cv::Mat grey = randomImage(200, 200, CV_8UC1);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture_rectified;
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  const auto from_grey = extractor.compute(grey, grid_, camera_), from_bgr = extractor.compute(bgr, grid_, camera_);
  ASSERT_EQ(from_grey.cells, from_bgr.cells);
  EXPECT_EQ(from_grey.values, from_bgr.values);
}

/** The simulated FX6 camera (docs/simulation.md): 640 × 480, f = 500 px, k1 = −0.12, k2 = 0.03,
 * pitched 25° down; at the LiDAR's origin, 0.7 m above a level ground (levelGrid(camera_height)). */
constexpr double camera_height = 0.7;

pcl_terrain::CameraModel
slantedCamera()
{
  pcl_terrain::CameraModel camera;
  camera.fx = camera.fy = 500.0;
  camera.distortion = {-0.12, 0.03, 0.0, 0.0, 0.0};
  camera.cx = 319.5;
  camera.cy = 239.5;
  const double pitch = 25.0 * M_PI / 180.0;
  // LiDAR axes (x forward, y left, z up) → camera (x right, y down, z forward), then pitched down.
  Eigen::Matrix3d axes;
  axes << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  camera.camera_T_lidar.linear() = axes * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return camera;
}

/** Renders the level ground seen by `camera` from camera_height: pixel = the ground texture at
 * its ray's hit point, shifted by `shift_x` metres along x. The texture: sinusoids of 7–10 cm
 * periods in grey with a colour cast, sampled by ≥ 5 image pixels a period where the cells below
 * lie, so that neither the image nor the 4 mm view aliases it. */
cv::Mat
renderGround(const pcl_terrain::CameraModel& camera, double shift_x)
{
  const Eigen::Isometry3d ground_T_camera =
      (camera.camera_T_lidar * Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -camera_height))).inverse();
  cv::Mat image(camera.height, camera.width, CV_8UC3);
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray = ground_T_camera.linear() * camera.pixelRay(Eigen::Vector2d(u, v));
      cv::Vec3b& pixel = image.at<cv::Vec3b>(v, u);
      if (ray.z() >= 0.0) {
        pixel = cv::Vec3b(0, 0, 0);
        continue;
      }
      const Eigen::Vector3d hit = ground_T_camera.translation() - ground_T_camera.translation().z() / ray.z() * ray;
      const double x = hit.x() - shift_x, y = hit.y();
      const double grey = 128.0 + 40.0 * std::sin(2.0 * M_PI * x / 0.08) * std::cos(2.0 * M_PI * y / 0.10) +
                          30.0 * std::sin(2.0 * M_PI * (x + y) / 0.07 + 1.0);
      pixel = cv::Vec3b(cv::saturate_cast<std::uint8_t>(grey - 20.0), cv::saturate_cast<std::uint8_t>(grey),
                        cv::saturate_cast<std::uint8_t>(grey + 25.0));
    }
  return image;
}

double
l1Distance(const Eigen::VectorXf& a, const Eigen::VectorXf& b)
{
  return static_cast<double>((a - b).cwiseAbs().sum());
}

TEST(ColourTextureRectified, OneTextureAtTwoRangesGivesOneDescriptor)
{
  // The same ground texture under the cell x ∈ [1.0, 1.2), y ∈ [0, 0.2) and, in a second image,
  // under the cell x ∈ [2.0, 2.2): from 1.3 m the cell spans ≈ 75 × 40 image px, from 2.2 m
  // ≈ 45 × 14. On the image the patterns see the texture at scales differing by 1.7 across and 3
  // along the view; on the 4 mm view both cells are 50 × 50 squares of the same ground.
  const pcl_terrain::CameraModel camera = slantedCamera();
  const pcl_terrain::TerrainGrid grid = levelGrid(static_cast<float>(camera_height));
  const int near = grid.cellAt(1.1f, 0.1f), far = grid.cellAt(2.1f, 0.1f);
  const cv::Mat near_image = renderGround(camera, 1.0), far_image = renderGround(camera, 2.0);
  const auto describe = [&](ImageFeatureType type, const cv::Mat& image, int cell) {
    pcl_terrain::ImageFeatureParameters parameters;
    parameters.type = type;
    const auto features = pcl_terrain::ImageCellFeatureExtractor(parameters).compute(image, grid, camera);
    const auto it = std::find(features.cells.begin(), features.cells.end(), cell);
    EXPECT_NE(it, features.cells.end()) << "cell " << cell << " is not usable";
    return Eigen::VectorXf(features.values.row(it - features.cells.begin()).transpose());
  };
  const Eigen::VectorXf rectified_near = describe(ImageFeatureType::colour_texture_rectified, near_image, near);
  const Eigen::VectorXf rectified_far = describe(ImageFeatureType::colour_texture_rectified, far_image, far);
  const Eigen::VectorXf plain_near = describe(ImageFeatureType::colour_texture, near_image, near);
  const Eigen::VectorXf plain_far = describe(ImageFeatureType::colour_texture, far_image, far);
  // The riu2 half (30 values, three histograms summing to 1 each: L1 distance ≤ 6).
  const auto riu2 = [](const Eigen::VectorXf& d) { return Eigen::VectorXf(d.head(pcl_terrain::multi_radius_riu2_length)); };
  const double rectified_distance = l1Distance(riu2(rectified_near), riu2(rectified_far));
  const double plain_distance = l1Distance(riu2(plain_near), riu2(plain_far));
  EXPECT_LT(rectified_distance, 0.15);
  EXPECT_GT(plain_distance, 4.0 * rectified_distance);
  // The colour is the same at both ranges either way: mean a*, b* within one Lab unit.
  const Eigen::Index colour = pcl_terrain::multi_radius_riu2_length;
  EXPECT_NEAR(rectified_near(colour), rectified_far(colour), 1.0f);
  EXPECT_NEAR(rectified_near(colour + 2), rectified_far(colour + 2), 1.0f);
}

TEST_F(DownwardGroundView, NoCellGivesAnEmptyView)
{
  const auto view = pcl_terrain::rectifyGroundCells(randomImage(200, 200, CV_8UC3), grid_, camera_, {}, 0.01f, 3);
  EXPECT_TRUE(view.image.empty());
  EXPECT_TRUE(view.cells.empty());
}

TEST_F(DownwardGroundView, BadInputIsRejectedWithItsReason)
{
  const cv::Mat image = randomImage(200, 200, CV_8UC3);
  const std::vector<int> cells{grid_.cellAt(0.1f, -0.1f)};
  EXPECT_NE(errorMessage<InvalidParameter>([&] { pcl_terrain::rectifyGroundCells(image, grid_, camera_, cells, 0.0f, 3); })
                .find("resolution_m = 0"),
            npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { pcl_terrain::rectifyGroundCells(image, grid_, camera_, cells, 0.01f, -1); })
                .find("margin_px = -1"),
            npos);
  // The whole grid's 8 m at 0.5 mm a pixel: 16 000 px a side.
  EXPECT_NE(errorMessage<InvalidParameter>([&] {
              pcl_terrain::rectifyGroundCells(image, grid_, camera_, {0, grid_.size() - 1}, 0.0005f, 3);
            }).find("a view of 16006 × 16006 px"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::rectifyGroundCells(cv::Mat(), grid_, camera_, cells, 0.01f, 3); })
                .find("image is empty"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] {
              pcl_terrain::rectifyGroundCells(cv::Mat(200, 200, CV_32FC1, 0.0f), grid_, camera_, cells, 0.01f, 3);
            }).find("expected 8-bit grey or BGR"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] {
              pcl_terrain::rectifyGroundCells(randomImage(640, 480, CV_8UC3), grid_, camera_, cells, 0.01f, 3);
            }).find("image is 640 × 480 px; the camera calibration is 200 × 200"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::rectifyGroundCells(image, grid_, camera_, {grid_.size()}, 0.01f, 3); })
                .find("cell 1600 is outside the grid of 1600 cells"),
            npos);
}

TEST_F(DownwardGroundView, RectifiedSetNeedsTheGridNotPatches)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture_rectified;
  const auto patches = pcl_terrain::projectCellPatches(grid_, camera_);
  EXPECT_NE(errorMessage<InvalidInput>([&] {
              pcl_terrain::ImageCellFeatureExtractor(parameters).computePatches(randomImage(200, 200, CV_8UC3), patches);
            }).find("use compute() with the grid and camera"),
            npos);
}

TEST(ColourTextureRectified, CropWithoutGeometryIsDescribedAsItIs)
{
  const cv::Mat crop = randomImage(64, 48, CV_8UC3);
  pcl_terrain::ImageFeatureParameters plain, rectified;
  plain.type = ImageFeatureType::colour_texture;
  rectified.type = ImageFeatureType::colour_texture_rectified;
  EXPECT_EQ(pcl_terrain::ImageCellFeatureExtractor(rectified).computeImage(crop),
            pcl_terrain::ImageCellFeatureExtractor(plain).computeImage(crop));
}

TEST(ColourTextureRectified, ModelRecordsItsGroundResolution)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture_rectified;
  EXPECT_EQ(pcl_terrain::imageFeatureSetName(parameters), "colour_texture_rectified mm=4");
  parameters.ground_resolution_mm = 4.5f;
  EXPECT_EQ(pcl_terrain::imageFeatureSetName(parameters), "colour_texture_rectified mm=4.5");
  const auto parsed = pcl_terrain::imageFeatureSetParameters("colour_texture_rectified mm=4.5", "model.forest");
  EXPECT_EQ(parsed.type, ImageFeatureType::colour_texture_rectified);
  EXPECT_FLOAT_EQ(parsed.ground_resolution_mm, 4.5f);
  EXPECT_EQ(pcl_terrain::imageFeatureNames(ImageFeatureType::colour_texture_rectified),
            pcl_terrain::imageFeatureNames(ImageFeatureType::colour_texture));
  // The other sets do not name it.
  parameters.type = ImageFeatureType::colour_texture;
  EXPECT_EQ(pcl_terrain::imageFeatureSetName(parameters), "colour_texture");
}

TEST(ColourTextureRectified, GroundResolutionOutOfRangeIsRejected)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = ImageFeatureType::colour_texture_rectified;
  for (const float mm : {0.0f, 0.4f, 101.0f}) {
    parameters.ground_resolution_mm = mm;
    EXPECT_NE(errorMessage<InvalidParameter>([&] { pcl_terrain::ImageCellFeatureExtractor extractor(parameters); })
                  .find("ground_resolution_mm"),
              npos)
        << mm;
  }
}

} // namespace
