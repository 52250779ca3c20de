// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

namespace pcl_terrain {

/** \brief A plane in Hesse normal form `n · p = d` in the sensor frame (§4.3.2).
 * \details `n` is the unit normal pointing from the sensor origin towards the plane and `d >= 0`
 * the distance of the sensor origin from the plane, so for a ground plane below the sensor `n`
 * points down and `d` is the mounting height. The signed distance of a point above the ground is
 * `d − n · p` (positive above).
 * \ingroup segmentation
 */
struct GroundPlane {
  /** \brief Unit normal, pointing from the sensor origin to the plane. */
  Eigen::Vector3f normal{0.0f, 0.0f, -1.0f};
  /** \brief Distance of the sensor origin from the plane in metres, >= 0. */
  float distance{0.0f};

  /** \brief The plane from coefficients `a x + b y + c z + e = 0` (PCL's SACMODEL_PLANE form),
   * normalized and oriented so that distance >= 0.
   * \throws InvalidInput if (a, b, c) is zero or a coefficient is not finite
   */
  static GroundPlane
  fromCoefficients(const Eigen::Vector4f& coefficients);

  /** \brief The ground plane of a sensor mounted `height_m` above flat ground, pitched down by
   * `pitch_rad` (rotation about the sensor's y axis, nose down positive) and rolled by
   * `roll_rad` (about x, left side up positive); sensor frame x forward, y left, z up.
   */
  static GroundPlane
  fromMounting(float height_m, float pitch_rad, float roll_rad);

  /** \brief Height of a sensor-frame point above the plane, in metres. */
  float
  heightOf(const Eigen::Vector3f& point_sensor) const
  {
    return distance - normal.dot(point_sensor);
  }

  /** \brief The transform from the sensor frame into the ground frame.
   * \details Ground frame (§4.3, terrain grid): origin at the foot of the sensor origin on the
   * plane (laser3d_footprint, §3.3), z up along −normal, x along the sensor's x axis projected
   * onto the plane (forward), y = z × x (left). The sensor origin maps to (0, 0, distance).
   * If the sensor's x axis is perpendicular to the plane, its −z axis is projected instead.
   */
  Eigen::Isometry3f
  groundFromSensor() const;
};

} // namespace pcl_terrain
