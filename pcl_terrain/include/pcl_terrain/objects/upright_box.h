// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

namespace pcl_terrain {

/** \brief The upright oriented bounding box of an object (§6.6), in the ground frame.
 * \details Ground frame as the terrain grid's (x forward, y left, z up, ground at z = 0). The
 * box stands on the ground: its footprint is the rectangle of the cluster's x–y projection
 * along the projection's principal axes, and its height is that of the highest point (§6.6,
 * "the height of the bounding box results from the highest cluster point").
 * \ingroup objects
 */
struct UprightBox {
  Eigen::Vector2f centre{0.0f, 0.0f}; ///< centre of the footprint, metres
  float yaw_rad{0.0f};                ///< direction of the length axis from x, in (−π/2, π/2]
  float length_m{0.0f};               ///< extent along the first principal axis (the larger spread)
  float width_m{0.0f};                ///< extent along the second principal axis
  float height_m{0.0f};               ///< from the ground to the highest point

  /** \brief The footprint's corners in the ground frame, counter-clockwise, starting at
   * centre − (length/2) · axis − (width/2) · normal. */
  std::array<Eigen::Vector2f, 4>
  footprint() const;

  /** \brief The footprint in another planar frame, e.g. the map's: each corner (x, y, 0) taken
   * through `map_T_ground`, keeping x and y. \param[in] map_T_ground ground → map transform */
  std::array<Eigen::Vector2d, 4>
  footprintIn(const Eigen::Isometry3d& map_T_ground) const;

  /** \brief The eight corners in the ground frame: the footprint at z = 0, then at z = height. */
  std::array<Eigen::Vector3f, 8>
  corners() const;
};

/** \brief Fits the upright box of points given in the ground frame (§6.6).
 * \details The axes are the eigenvectors of the 2 × 2 covariance of the x–y projection, the
 * first that of the larger eigenvalue; the extents are the projections' ranges along them. One
 * point (or points on one vertical line) gives a footprint of zero size at the point, yaw 0.
 * \code
 * std::vector<Eigen::Vector3f> points_ground; // ground_T_sensor * each cluster point
 * const pcl_terrain::UprightBox box = pcl_terrain::fitUprightBox(points_ground);
 * \endcode
 * \throws InvalidInput for no point or a non-finite one
 * \ingroup objects
 */
UprightBox
fitUprightBox(const std::vector<Eigen::Vector3f>& points_ground);

/** \brief The box's eight corners (order of UprightBox::corners()) in the camera image (Fig. 6.5a).
 * \param[in] box the box, ground frame
 * \param[in] camera intrinsics, distortion and camera_T_lidar
 * \param[in] ground_T_lidar the LiDAR → ground transform of the frame (GroundPlaneEstimate::ground_T_sensor)
 * \return per corner its pixel, or nullopt for a corner behind the camera; pixels may lie outside
 * the image (CameraModel::inImage())
 * \ingroup objects
 */
std::array<std::optional<Eigen::Vector2d>, 8>
projectUprightBox(const UprightBox& box, const CameraModel& camera, const Eigen::Isometry3f& ground_T_lidar);

} // namespace pcl_terrain
