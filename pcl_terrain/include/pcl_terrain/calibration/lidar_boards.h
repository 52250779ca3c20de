// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/calibration/checkerboard.h>
#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl_terrain {

/** \brief A calibration board's points in one LiDAR scan.
 * \ingroup calibration
 */
struct LidarBoard {
  std::vector<Eigen::Vector3d> points;    ///< LiDAR frame, metres
  Plane3d plane;                          ///< fitPlane() of the points
  double rms_plane_m{0.0};                ///< RMS distance of the points to that plane
  Eigen::Vector3d centroid{0.0, 0.0, 0.0}; ///< mean of the points
};

/** \brief The finite points of a cloud inside an axis-aligned box of the LiDAR frame, as a board.
 * \details The dissertation selects the board's points by hand (§4.5); a box around where the
 * board stands does the same for a series of scans.
 * \throws InvalidInput if fewer than 3 points are inside or they are collinear (naming the count)
 * \ingroup calibration
 */
LidarBoard
boardInBox(const pcl::PointCloud<pcl::PointXYZI>& cloud, const Eigen::AlignedBox3d& box);

/** \brief How findLidarBoards() searches a scan for boards.
 * \ingroup calibration
 */
struct LidarBoardSearch {
  Eigen::Vector2d board_size_m{0.5, 0.5}; ///< the board's sides (CheckerboardPattern::boardSize() at least), metres
  double plane_distance_m{0.03};  ///< RANSAC inlier distance, metres (a few times the range noise)
  double cluster_tolerance_m{0.25}; ///< Euclidean clustering of a plane's inliers; above the point spacing on the board
  int min_points{8};              ///< fewer points on a board are not used
  int max_planes{12};             ///< planes extracted one after another
  double size_tolerance{1.3};     ///< a board's point extent may reach this times its diagonal
  double min_ground_angle_deg{20.0}; ///< a board near the ground plane must be tilted at least this much against it
  double min_ground_height_m{0.1};   ///< … unless its centroid is this high above the ground plane
};

/** \brief Finds calibration boards in a scan automatically.
 * \details Sequential RANSAC (pcl::SACSegmentation, plane model): the largest plane is taken as
 * the ground; then, plane after plane, the inliers of each plane are split into Euclidean
 * clusters, and a cluster of at least min_points whose in-plane extent fits the board (longest
 * extent ≤ size_tolerance × diagonal, and at least half the shorter side) and that stands out of
 * the ground (tilted by min_ground_angle_deg against it or min_ground_height_m above it) is a
 * board; larger ones (walls) and pieces of the ground are dropped. Deterministic (PCL's RANSAC
 * has a fixed seed).
 * \return the boards found, from left to right as the LiDAR sees them (decreasing azimuth
 * atan2(y, x), LiDAR frame x forward, y left)
 * \note Other planar objects of a board's size are found too; keep the scene clear of them or
 * select the board with boardInBox().
 * \ingroup calibration
 */
std::vector<LidarBoard>
findLidarBoards(const pcl::PointCloud<pcl::PointXYZI>& cloud, const LidarBoardSearch& search = LidarBoardSearch{});

/** \brief The camera pose assumed before calibration: at the LiDAR, looking along its x axis
 * (camera x = −y, y = −z, z = x of the LiDAR). */
Eigen::Isometry3d
cameraAlongLidarX();

/** \brief Pairs the boards of one image with those of the simultaneous scan.
 * \details Each LiDAR board's centroid is brought into the camera frame with `camera_T_lidar`
 * (a guess such as cameraAlongLidarX(), or an earlier calibration); an image board and a LiDAR
 * board are paired when each is the other's nearest in viewing direction (the angle between the
 * camera-frame board centre and the transformed centroid) and that angle is below max_angle_deg.
 * Boards of one sensor that the other does not see stay unpaired.
 * \ingroup calibration
 */
std::vector<BoardObservation>
matchBoards(const std::vector<BoardPose>& image_boards, const std::vector<LidarBoard>& lidar_boards,
            const Eigen::Isometry3d& camera_T_lidar, double max_angle_deg = 10.0);

/** \brief The boards of one image–scan pair.
 * \ingroup calibration
 */
struct BoardPair {
  std::vector<BoardPose> image_boards;  ///< estimateBoardPose() of each board found in the image
  std::vector<LidarBoard> lidar_boards; ///< findLidarBoards() or boardInBox() of the scan
};

/** \brief Result of calibrateFromBoardPairs().
 * \ingroup calibration
 */
struct BoardPairCalibration {
  ExtrinsicCalibration extrinsic;                      ///< from every matched board
  std::vector<std::vector<BoardObservation>> matched;  ///< per pair, the boards matched in the last round
  std::vector<std::vector<double>> plane_rms_m;        ///< per pair and matched board, RMS point-to-plane distance after calibration
  int rounds{0};                                       ///< match–calibrate rounds run
  int rejected{0};                                     ///< matched boards dropped as outliers
};

/** \brief The LiDAR–camera extrinsic from image–scan pairs whose boards are not yet paired.
 * \details Alternates matchBoards() over all pairs with calibrateLidarCamera(), starting from
 * `camera_T_lidar_guess`, until the number of boards matched in each pair no longer changes (at
 * most max_rounds): the first round
 * relies on the guess only to tell boards apart, later rounds match with the calibration itself.
 * Then boards whose RMS point-to-plane distance exceeds 3 × the median (LiDAR points of
 * something else, a poor board pose) are dropped and the extrinsic is computed once more.
 * \throws InvalidInput as calibrateLidarCamera() (e.g. fewer than 3 boards matched)
 * \ingroup calibration
 */
BoardPairCalibration
calibrateFromBoardPairs(const std::vector<BoardPair>& pairs,
                        const Eigen::Isometry3d& camera_T_lidar_guess = cameraAlongLidarX(), int max_rounds = 4,
                        double max_angle_deg = 10.0);

} // namespace pcl_terrain
