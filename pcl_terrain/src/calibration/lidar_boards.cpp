// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/calibration/lidar_boards.h>
#include <pcl_terrain/common/error.h>

#include "point_spread.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {

/** A board from its points: plane, RMS distance to it, centroid. */
LidarBoard
makeBoard(std::vector<Eigen::Vector3d> points)
{
  LidarBoard board;
  board.plane = fitPlane(points);
  double sum = 0.0;
  for (const auto& p : points) {
    const double d = board.plane.normal.dot(p) - board.plane.distance;
    sum += d * d;
    board.centroid += p;
  }
  board.centroid /= static_cast<double>(points.size());
  board.rms_plane_m = std::sqrt(sum / static_cast<double>(points.size()));
  board.points = std::move(points);
  return board;
}

/** Extents of the points along the two largest principal directions, largest first. */
Eigen::Vector2d
inPlaneExtents(const std::vector<Eigen::Vector3d>& points)
{
  const auto [mean, solver] = calibration_detail::pointSpread(points);
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const auto& p : points) {
    const Eigen::Vector2d q((p - mean).dot(solver.eigenvectors().col(2)), (p - mean).dot(solver.eigenvectors().col(1)));
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  return high - low;
}

double
azimuth(const Eigen::Vector3d& p)
{
  return std::atan2(p.y(), p.x());
}

} // namespace

LidarBoard
boardInBox(const pcl::PointCloud<pcl::PointXYZI>& cloud, const Eigen::AlignedBox3d& box)
{
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : cloud.points) {
    const Eigen::Vector3d q(p.x, p.y, p.z);
    if (q.allFinite() && box.contains(q))
      points.push_back(q);
  }
  if (points.size() < 3)
    PCL_TERRAIN_THROW(InvalidInput, points.size() << " points inside the board box; expected at least 3");
  return makeBoard(std::move(points));
}

std::vector<LidarBoard>
findLidarBoards(const pcl::PointCloud<pcl::PointXYZI>& cloud, const LidarBoardSearch& search)
{
  auto remaining = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : cloud.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      remaining->push_back(pcl::PointXYZ(p.x, p.y, p.z));

  const double diagonal = search.board_size_m.norm();
  const double shorter = search.board_size_m.minCoeff();
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setDistanceThreshold(search.plane_distance_m);
  ransac.setMaxIterations(500);
  std::vector<LidarBoard> boards;
  Plane3d ground;
  const double cos_ground = std::cos(search.min_ground_angle_deg * M_PI / 180.0);
  for (int plane = 0; plane < search.max_planes && static_cast<int>(remaining->size()) >= search.min_points; ++plane) {
    auto inliers = pcl::make_shared<pcl::PointIndices>();
    pcl::ModelCoefficients coefficients;
    ransac.setInputCloud(remaining);
    ransac.segment(*inliers, coefficients);
    if (static_cast<int>(inliers->indices.size()) < search.min_points)
      break;
    if (plane == 0) {
      // The largest plane: the ground, oriented so that its normal points to the sensor's side.
      ground.normal = Eigen::Vector3d(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
      ground.distance = -coefficients.values[3] / ground.normal.norm();
      ground.normal.normalize();
      if (ground.distance > 0.0) {
        ground.normal = -ground.normal;
        ground.distance = -ground.distance;
      }
    }
    auto on_plane = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(remaining);
    extract.setIndices(inliers);
    extract.filter(*on_plane);
    extract.setNegative(true);
    auto rest = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    extract.filter(*rest);
    remaining = rest;

    std::vector<pcl::PointIndices> clusters;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> clustering;
    clustering.setClusterTolerance(search.cluster_tolerance_m);
    clustering.setMinClusterSize(search.min_points);
    clustering.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    clustering.setInputCloud(on_plane);
    clustering.extract(clusters);
    for (const auto& cluster : clusters) {
      std::vector<Eigen::Vector3d> points;
      for (const int i : cluster.indices)
        points.push_back((*on_plane)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>());
      const Eigen::Vector2d extents = inPlaneExtents(points);
      if (extents.x() > search.size_tolerance * diagonal || extents.x() < 0.5 * shorter || !(extents.y() > 0.0))
        continue;
      LidarBoard board = makeBoard(std::move(points));
      const double height = ground.normal.dot(board.centroid) - ground.distance;
      if (std::abs(board.plane.normal.dot(ground.normal)) < cos_ground || height > search.min_ground_height_m)
        boards.push_back(std::move(board));
    }
  }
  std::sort(boards.begin(), boards.end(),
            [](const LidarBoard& a, const LidarBoard& b) { return azimuth(a.centroid) > azimuth(b.centroid); });
  return boards;
}

Eigen::Isometry3d
cameraAlongLidarX()
{
  Eigen::Isometry3d camera_T_lidar = Eigen::Isometry3d::Identity();
  camera_T_lidar.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return camera_T_lidar;
}

std::vector<BoardObservation>
matchBoards(const std::vector<BoardPose>& image_boards, const std::vector<LidarBoard>& lidar_boards,
            const Eigen::Isometry3d& camera_T_lidar, double max_angle_deg)
{
  const auto angle = [&](std::size_t i, std::size_t j) {
    const Eigen::Vector3d a = image_boards[i].centre.normalized();
    const Eigen::Vector3d b = (camera_T_lidar * lidar_boards[j].centroid).normalized();
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
  };
  const auto nearest = [&](std::size_t count, auto&& angle_to) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < count; ++k)
      if (angle_to(k) < angle_to(best))
        best = k;
    return best;
  };
  std::vector<BoardObservation> observations;
  if (lidar_boards.empty())
    return observations;
  for (std::size_t i = 0; i < image_boards.size(); ++i) {
    const std::size_t j = nearest(lidar_boards.size(), [&](std::size_t k) { return angle(i, k); });
    const std::size_t back = nearest(image_boards.size(), [&](std::size_t k) { return angle(k, j); });
    if (back == i && angle(i, j) < max_angle_deg)
      observations.push_back({image_boards[i].plane, lidar_boards[j].points});
  }
  return observations;
}

namespace {

double
planeRms(const BoardObservation& observation, const Eigen::Isometry3d& camera_T_lidar)
{
  double sum = 0.0;
  for (const auto& p : observation.lidar_points) {
    const double d = observation.camera_plane.normal.dot(camera_T_lidar * p) - observation.camera_plane.distance;
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(observation.lidar_points.size()));
}

} // namespace

BoardPairCalibration
calibrateFromBoardPairs(const std::vector<BoardPair>& pairs, const Eigen::Isometry3d& camera_T_lidar_guess,
                        int max_rounds, double max_angle_deg)
{
  BoardPairCalibration result;
  Eigen::Isometry3d camera_T_lidar = camera_T_lidar_guess;
  std::vector<std::size_t> previous_counts;
  for (result.rounds = 1; result.rounds <= max_rounds; ++result.rounds) {
    result.matched.clear();
    std::vector<BoardObservation> all;
    std::vector<std::size_t> counts;
    for (const BoardPair& pair : pairs) {
      result.matched.push_back(matchBoards(pair.image_boards, pair.lidar_boards, camera_T_lidar, max_angle_deg));
      all.insert(all.end(), result.matched.back().begin(), result.matched.back().end());
      counts.push_back(result.matched.back().size());
    }
    result.extrinsic = calibrateLidarCamera(all);
    camera_T_lidar = result.extrinsic.camera_T_lidar;
    if (counts == previous_counts)
      break;
    previous_counts = counts;
  }
  result.rounds = std::min(result.rounds, max_rounds);

  // Boards far off their camera plane (points of something else, a poor pose) are dropped once.
  std::vector<double> all_rms;
  for (const auto& matched : result.matched)
    for (const BoardObservation& observation : matched)
      all_rms.push_back(planeRms(observation, camera_T_lidar));
  std::nth_element(all_rms.begin(), all_rms.begin() + static_cast<std::ptrdiff_t>(all_rms.size() / 2), all_rms.end());
  const double limit = 3.0 * all_rms[all_rms.size() / 2];
  std::vector<BoardObservation> kept;
  for (auto& matched : result.matched) {
    const auto end = std::remove_if(matched.begin(), matched.end(), [&](const BoardObservation& observation) {
      return planeRms(observation, camera_T_lidar) > limit;
    });
    result.rejected += static_cast<int>(matched.end() - end);
    matched.erase(end, matched.end());
    kept.insert(kept.end(), matched.begin(), matched.end());
  }
  if (result.rejected > 0) {
    result.extrinsic = calibrateLidarCamera(kept);
    camera_T_lidar = result.extrinsic.camera_T_lidar;
  }
  for (const auto& matched : result.matched) {
    std::vector<double> rms;
    for (const BoardObservation& observation : matched)
      rms.push_back(planeRms(observation, camera_T_lidar));
    result.plane_rms_m.push_back(rms);
  }
  return result;
}

} // namespace pcl_terrain
