// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Intrinsic and LiDAR–camera calibration on simulated checkerboard scenes: the simulator's
// camera model and rig are the ground truth.
#include "calibration_scenes.h"

#include <error_message.h>

#include <pcl_terrain/calibration/camera_intrinsics.h>
#include <pcl_terrain/calibration/checkerboard.h>
#include <pcl_terrain/calibration/lidar_boards.h>
#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/simulation/camera_renderer.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace pcl_terrain;

/** Drives along the whole path of the calibration world, one per head tilt, an image every 16th frame. */
struct Scene {
  std::vector<simulation::SimulatedFrame> frames; // those with an image
  CameraModel camera;                             // the truth
};

Scene
simulateScene(const std::vector<test::HeadTilt>& tilts)
{
  Scene s;
  const simulation::World world = test::calibrationWorld();
  for (const test::HeadTilt& tilt : tilts) {
    simulation::DriveSimulator simulator(world, simulation::worldTrajectory(world), test::tiltedParameters(world, tilt, 0, 16));
    s.camera = simulator.camera();
    while (!simulator.done()) {
      simulation::SimulatedFrame frame = simulator.next();
      if (!frame.camera.image.empty())
        s.frames.push_back(std::move(frame));
    }
  }
  return s;
}

/** The drive of the level head alone: the tests of single frames need no more, and each test
 * runs in a process of its own (gtest_discover_tests), which would simulate all six drives. */
const Scene&
levelScene()
{
  static const Scene scene = simulateScene({test::calibrationTilts().front()});
  return scene;
}

/** The drives of every head tilt of test::calibrationTilts(), the level one first. */
const Scene&
tiltedScene()
{
  static const Scene scene = simulateScene(test::calibrationTilts());
  return scene;
}

const IntrinsicCalibration&
tiltedIntrinsics()
{
  static const IntrinsicCalibration calibration = [] {
    std::vector<CalibrationImageCorners> images;
    for (const auto& frame : tiltedScene().frames)
      images.push_back({"frame " + std::to_string(images.size()), frame.camera.image.size(),
                        findCheckerboards(frame.camera.image, CheckerboardPattern{})});
    return calibrateIntrinsics(images, CheckerboardPattern{});
  }();
  return calibration;
}

double
angleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
{
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * 180.0 / M_PI;
}

TEST(FindCheckerboards, FindsEveryUnoccludedBoardOfARenderedImageAndNoneOnBareGround)
{
  // Two upright boards 1.6 m ahead, side by side, in front of the level rig.
  simulation::World world = simulation::World::flat();
  simulation::Obstacle board;
  board.object_class = "board";
  board.size = {0.02f, 0.5f};
  board.z_min_m = 0.05f;
  board.z_max_m = 0.55f;
  board.reflectance = 0.5f;
  board.checkerboard_squares = 8;
  board.centre = {1.9f, 0.45f};
  world.obstacles.push_back(board);
  board.centre = {1.9f, -0.45f};
  world.obstacles.push_back(board);
  world.finalize();
  const simulation::SensorRig rig;
  const CameraModel camera = simulation::DriveSimulationParameters::defaultCamera();
  const simulation::CameraRenderer renderer(world, camera, simulation::Lighting::morning);
  const cv::Mat image = renderer.render(rig.robot_T_camera, 0.0, 3).image;
  const auto boards = findCheckerboards(image, CheckerboardPattern{});
  ASSERT_EQ(boards.size(), 2u);
  // The left board (y = +0.45) is in the left half of the image, the right one in the right half.
  double u_sum[2] = {0.0, 0.0};
  for (int b = 0; b < 2; ++b)
    for (const auto& c : boards[static_cast<std::size_t>(b)])
      u_sum[b] += c.x / 49.0;
  EXPECT_LT(std::min(u_sum[0], u_sum[1]), 300.0);
  EXPECT_GT(std::max(u_sum[0], u_sum[1]), 340.0);

  simulation::World bare = simulation::World::flat();
  bare.finalize();
  const simulation::CameraRenderer bare_renderer(bare, camera, simulation::Lighting::morning);
  EXPECT_TRUE(findCheckerboards(bare_renderer.render(rig.robot_T_camera, 0.0, 3).image, CheckerboardPattern{}).empty());
  EXPECT_THROW(findCheckerboards(cv::Mat(), CheckerboardPattern{}), InvalidParameter);
}

TEST(EstimateBoardPose, RecoversTheBoardPlaneFromExactlyProjectedCorners)
{
  CameraModel camera = simulation::DriveSimulationParameters::defaultCamera();
  const CheckerboardPattern pattern{7, 5, 0.1};
  Eigen::Isometry3d camera_T_board = Eigen::Isometry3d::Identity();
  camera_T_board.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  camera_T_board.translation() = Eigen::Vector3d(-0.3, 0.1, 2.5);
  CheckerboardCorners corners;
  for (const auto& p : pattern.objectPoints()) {
    const Eigen::Vector2d pixel = *camera.projectCamera(camera_T_board * Eigen::Vector3d(p.x, p.y, p.z));
    corners.emplace_back(static_cast<float>(pixel.x()), static_cast<float>(pixel.y()));
  }
  const BoardPose pose = estimateBoardPose(corners, pattern, camera);
  EXPECT_LT((pose.camera_T_board.translation() - camera_T_board.translation()).norm(), 1e-4);
  EXPECT_LT(angleDeg(pose.camera_T_board, camera_T_board), 0.01);
  EXPECT_NEAR(pose.plane.distance, std::abs(camera_T_board.linear().col(2).dot(camera_T_board.translation())), 1e-4);
  EXPECT_LT(pose.rms_reprojection_px, 1e-3);
  corners.pop_back();
  EXPECT_NE(pcl_terrain_test::errorMessage<InvalidParameter>([&] { estimateBoardPose(corners, pattern, camera); })
                .find("34 corners; expected 7 x 5"),
            std::string::npos);
}

TEST(CalibrateIntrinsics, RecoversTheSimulatorsCameraWithin1Percent)
{
  const Scene& scene = tiltedScene();
  const IntrinsicCalibration& result = tiltedIntrinsics();
  EXPECT_GE(result.views, 60);
  EXPECT_NEAR(result.camera.fx, scene.camera.fx, 0.01 * scene.camera.fx);
  EXPECT_NEAR(result.camera.fy, scene.camera.fy, 0.01 * scene.camera.fy);
  EXPECT_NEAR(result.camera.cx, scene.camera.cx, 5.0);
  EXPECT_NEAR(result.camera.cy, scene.camera.cy, 5.0);
  EXPECT_NEAR(result.camera.distortion[0], scene.camera.distortion[0], 0.03);
  EXPECT_EQ(result.camera.distortion[4], 0.0); // k3 fixed
  EXPECT_LT(result.rms_reprojection_px, 0.5);
  EXPECT_EQ(result.images.size(), scene.frames.size());
}

TEST(CalibrateIntrinsics, ImagesOfDifferentSizesAndTooFewBoardsAreRejectedByName)
{
  const Scene& scene = levelScene();
  const auto corners = findCheckerboards(scene.frames.front().camera.image, CheckerboardPattern{});
  ASSERT_FALSE(corners.empty());
  std::vector<CalibrationImageCorners> images{{"a.png", {640, 480}, corners}, {"b.png", {320, 240}, corners}};
  EXPECT_NE(pcl_terrain_test::errorMessage<InvalidInput>([&] { calibrateIntrinsics(images, CheckerboardPattern{}); })
                .find("b.png: image is 320 x 240 px; a.png (the first image) is 640 x 480 px"),
            std::string::npos);
  images = {{"a.png", {640, 480}, {corners.front()}}, {"empty.png", {640, 480}, {}}};
  EXPECT_NE(pcl_terrain_test::errorMessage<InvalidInput>([&] { calibrateIntrinsics(images, CheckerboardPattern{}); })
                .find("1 checkerboard views (7 x 7 inner corners) in 2 images; expected at least 3; no board found in empty.png"),
            std::string::npos);
}

TEST(KnownIntrinsics, CountsEveryBoardAsAViewAndRejectsAnImageOfAnotherSize)
{
  CameraModel camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 500.0;
  const std::vector<CheckerboardCorners> two_boards(2), one_board(1);
  const IntrinsicCalibration known =
      knownIntrinsics(camera, {{"a.png", {640, 480}, two_boards}, {"b.png", {640, 480}, one_board}}, "cam.yaml");
  EXPECT_EQ(known.views, 3);
  EXPECT_EQ(known.camera.fx, 500.0);
  EXPECT_EQ(known.rms_reprojection_px, 0.0);
  ASSERT_EQ(known.images.size(), 2u);
  EXPECT_EQ(known.images[1].name, "b.png");
  EXPECT_EQ(known.images[1].boards, 1);
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidInput>(
                [&] { knownIntrinsics(camera, {{"a.png", {640, 480}, two_boards}, {"c.png", {320, 240}, {}}}, "cam.yaml"); }),
            "c.png: image is 320 x 240 px; the calibration cam.yaml is 640 x 480");
}

/** The image–scan pairs of frames [first, last) of the scene, boards found automatically. */
std::vector<BoardPair>
boardPairs(const Scene& scene, const CameraModel& camera, std::size_t first, std::size_t last)
{
  LidarBoardSearch search;
  search.board_size_m = CheckerboardPattern{}.boardSize();
  std::vector<BoardPair> pairs;
  for (std::size_t f = first; f < last; ++f) {
    BoardPair pair;
    for (const auto& corners : findCheckerboards(scene.frames[f].camera.image, CheckerboardPattern{}))
      pair.image_boards.push_back(estimateBoardPose(corners, CheckerboardPattern{}, camera));
    pair.lidar_boards = findLidarBoards(scene.frames[f].scan.cloud, search);
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

TEST(CalibrateFromBoardPairs, RecoversTheSimulatorsExtrinsicWithin1cmAndHalfADegreeFromFoundBoards)
{
  // With the simulator's intrinsics, so that the extrinsic stage is judged alone (the whole chain,
  // with calibrated intrinsics, is tested through `pcl_terrain calibrate`).
  const Scene& scene = tiltedScene();
  const BoardPairCalibration result = calibrateFromBoardPairs(boardPairs(scene, scene.camera, 0, scene.frames.size()));
  std::size_t matched = 0;
  for (const auto& pair : result.matched)
    matched += pair.size();
  EXPECT_GE(matched, 80u);
  const Eigen::Isometry3d& truth = scene.camera.camera_T_lidar;
  EXPECT_LT((result.extrinsic.camera_T_lidar.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(angleDeg(result.extrinsic.camera_T_lidar, truth), 0.5);
  EXPECT_GT(result.extrinsic.normal_spread_deg, 5.0);
  EXPECT_LT(result.extrinsic.rms_point_to_plane_m, 0.02); // the LiDAR's 8 mm range noise and the board's thickness
  for (const auto& pair : result.plane_rms_m)
    for (const double rms : pair)
      EXPECT_LT(rms, 0.03);
}

TEST(CalibrateFromBoardPairs, UprightBoardsOfALevelRigLeaveTheTranslationUndetermined)
{
  // Only the level drive (its first frames): every board normal is horizontal in the world, so
  // the camera-frame normals lie in one plane up to the robot's shaking.
  const Scene& scene = levelScene();
  EXPECT_NE(pcl_terrain_test::errorMessage<InvalidInput>([&] { calibrateFromBoardPairs(boardPairs(scene, scene.camera, 0, 4)); })
                .find("tilt the boards (or the sensors) about a second axis"),
            std::string::npos);
}

TEST(FindLidarBoards, FindsTheBoardsAsPlanarSegmentsLeftToRightAndBoxesSelectOne)
{
  const Scene& scene = levelScene();
  const auto& frame = scene.frames.front(); // level rig, first frame
  const auto boards = findLidarBoards(frame.scan.cloud);
  ASSERT_GE(boards.size(), 3u);
  for (std::size_t i = 0; i < boards.size(); ++i) {
    EXPECT_LT(boards[i].rms_plane_m, 0.015);
    EXPECT_GE(boards[i].points.size(), 8u);
    // Upright boards: their normals are horizontal in the world (within the fit's noise on sparse
    // far boards; a piece of the ground would be vertical).
    EXPECT_LT(std::abs((frame.world_T_lidar.linear() * boards[i].plane.normal).z()), std::sin(10.0 * M_PI / 180.0));
    if (i > 0) {
      EXPECT_GT(std::atan2(boards[i - 1].centroid.y(), boards[i - 1].centroid.x()),
                std::atan2(boards[i].centroid.y(), boards[i].centroid.x()));
    }
  }
  // A box around the first board's points selects that board.
  Eigen::AlignedBox3d box;
  for (const auto& p : boards.front().points)
    box.extend(p);
  box.min() -= Eigen::Vector3d::Constant(0.02);
  box.max() += Eigen::Vector3d::Constant(0.02);
  const LidarBoard selected = boardInBox(frame.scan.cloud, box);
  EXPECT_GE(selected.points.size(), boards.front().points.size());
  EXPECT_GT(std::abs(selected.plane.normal.dot(boards.front().plane.normal)), 0.99);
  const Eigen::AlignedBox3d empty(Eigen::Vector3d(-10, -10, 50), Eigen::Vector3d(-9, -9, 51));
  EXPECT_NE(pcl_terrain_test::errorMessage<InvalidInput>([&] { boardInBox(frame.scan.cloud, empty); })
                .find("0 points inside the board box; expected at least 3"),
            std::string::npos);
}

TEST(MatchBoards, PairsMutuallyNearestViewingDirectionsAndLeavesBoardsOneSensorMisses)
{
  // The camera at the LiDAR looking along its x axis; boards at (x, y) of the LiDAR frame.
  const Eigen::Isometry3d camera_T_lidar = cameraAlongLidarX();
  const auto image_board = [&](double x, double y) {
    BoardPose pose;
    pose.centre = camera_T_lidar * Eigen::Vector3d(x, y, 0.0);
    pose.plane.distance = x;
    return pose;
  };
  const auto lidar_board = [](double x, double y, std::size_t points) {
    LidarBoard board;
    board.centroid = {x, y, 0.05};
    board.points.assign(points, board.centroid);
    return board;
  };
  const auto matched = matchBoards({image_board(3.0, -0.6), image_board(1.5, 0.5), image_board(2.0, 2.5)},
                                   {lidar_board(1.5, 0.52, 1), lidar_board(3.0, -0.62, 2)}, camera_T_lidar);
  ASSERT_EQ(matched.size(), 2u); // the board at 51 deg to the left has no LiDAR partner
  EXPECT_EQ(matched[0].camera_plane.distance, 3.0);
  EXPECT_EQ(matched[0].lidar_points.size(), 2u);
  EXPECT_EQ(matched[1].camera_plane.distance, 1.5);
  EXPECT_EQ(matched[1].lidar_points.size(), 1u);
  // Two image boards, one LiDAR board between them: only the nearer direction is paired.
  const auto one = matchBoards({image_board(2.5, -0.5), image_board(2.0, 0.3)}, {lidar_board(2.0, 0.1, 3)}, camera_T_lidar);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].camera_plane.distance, 2.0);
  EXPECT_TRUE(matchBoards({image_board(2.0, 0.0)}, {lidar_board(2.0, 1.0, 3)}, camera_T_lidar).empty()); // 26.6 deg apart
}

} // namespace
