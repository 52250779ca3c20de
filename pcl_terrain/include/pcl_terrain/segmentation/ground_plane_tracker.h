// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/segmentation/ground_plane.h>

#include <pcl/pcl_base.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Where the sensor sits above flat ground; gives the initial reference plane. */
struct SensorMounting {
  /** \brief Height of the sensor origin above the ground, metres (> 0). */
  float height_m{0.5f};
  /** \brief Downward pitch, radians (about the sensor's y axis, nose down positive). */
  float pitch_rad{0.0f};
  /** \brief Roll, radians (about the sensor's x axis, left side up positive). */
  float roll_rad{0.0f};
};

/** \brief The most MSAC iterations GroundPlaneTrackerParameters accepts: 100 times the
 * dissertation's, far past where MSAC stops improving on a frame of a few thousand points;
 * larger values are typos that stall the pipeline (2^31 iterations take hours per frame).
 * \ingroup segmentation */
constexpr int max_msac_iterations = 10000;

/** \brief Parameters of GroundPlaneTracker; defaults are the dissertation's (§4.6) where it gives them. */
struct GroundPlaneTrackerParameters {
  /** \brief d_min: only points this close to the reference plane are fitted, metres (0.1, §4.6). */
  float candidate_distance{0.1f};
  /** \brief MSAC inlier threshold, metres (0.1, §4.6). */
  float msac_distance{0.1f};
  /** \brief MSAC iterations at most (100, §4.6), in [1, max_msac_iterations]. */
  int max_iterations{100};
  /** \brief m: the reference is updated only if |P̄|/|P| >= this. The dissertation gives no
   * value; 0.2 keeps frames dominated by obstacles from moving the reference. */
  float min_candidate_fraction{0.2f};
  /** \brief Running-average weight limit: k stops growing here, so the reference keeps
   * following a slowly changing ground. 0 = unlimited, the dissertation's plain average. */
  int max_average_count{0};
  /** \brief Initial reference plane; unset = zero plane, i.e. first frame fitted unrestricted. */
  std::optional<SensorMounting> mounting;

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The ground plane of one frame, as found by GroundPlaneTracker. */
struct GroundPlaneEstimate {
  /** \brief The plane to use for this frame: this frame's fit when it was accepted, else the
   * reference plane. */
  GroundPlane plane;
  /** \brief The sensor→ground transform of plane (GroundPlane::groundFromSensor()). */
  Eigen::Isometry3f ground_T_sensor{Eigen::Isometry3f::Identity()};
  /** \brief Whether MSAC found a plane in this frame. */
  bool fitted{false};
  /** \brief Whether the fit was accepted and the reference plane updated (step 3 of §4.3.2). */
  bool reference_updated{false};
  /** \brief |P̄|: finite points within candidate_distance of the reference plane. */
  std::size_t candidates{0};
  /** \brief |P̄| / |P| over the finite input points (0 for an empty input). */
  float candidate_fraction{0.0f};
  /** \brief MSAC inliers, indices into the input cloud. */
  pcl::Indices inliers;
  /** \brief Variance of the inliers' heights above plane, m² (used by elevation mapping, §6.4). */
  float height_variance{0.0f};
};

/** \brief Tracks the ground plane over consecutive frames (§4.3.2, Fig. 4.6).
 * \details For each frame: (1) take the points within `candidate_distance` (d_min) of the
 * reference plane, (2) fit a plane to them with MSAC (PCL's SACMODEL_PLANE + SAC_MSAC, inlier
 * distance 0.1 m, at most 100 iterations, coefficients refined on the inliers; reimplemented with
 * PCL's exact sampling and arithmetic, so the fit equals pcl::SACSegmentation's), (3) if the
 * candidates make up at least `min_candidate_fraction` (m) of the points, move the reference
 * plane towards the fit by the running average ā := ā + (a − ā)/k, k := k + 1.
 *
 * Restricting the fit to points near the reference keeps the ground even when a wall has more
 * points (Fig. 4.6b). Without a mounting the reference starts at zero, so the first frame is an
 * unrestricted fit, as in the dissertation; with a mounting it starts at that plane.
 *
 * \code
 * pcl_terrain::GroundPlaneTracker<pcl::PointXYZI> tracker(parameters);
 * for (const auto& frame : frames) {
 *   tracker.setInputCloud(frame);
 *   pcl_terrain::GroundPlaneEstimate ground;
 *   tracker.segment(ground);
 *   // ground.ground_T_sensor takes the frame into the grid's ground frame
 * }
 * \endcode
 * \note Not thread-safe: one tracker per sensor stream.
 * \ingroup segmentation
 */
template <typename PointT>
class GroundPlaneTracker : public pcl::PCLBase<PointT> {
public:
  using Ptr = pcl::shared_ptr<GroundPlaneTracker<PointT>>;
  using ConstPtr = pcl::shared_ptr<const GroundPlaneTracker<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief The tracker's parameters (GroundPlaneTrackerParameters). */
  using Parameters = GroundPlaneTrackerParameters;

  /** \brief Constructs the tracker. \throws InvalidParameter for invalid parameters */
  explicit GroundPlaneTracker(const Parameters& parameters = Parameters());

  /** \brief Estimates the ground plane of the input cloud and updates the reference plane.
   * \param[out] estimate fully overwritten
   * \details An empty input (or one with no finite point) is legitimate: the estimate then
   * holds the reference plane with fitted = false, and nothing is updated.
   * \throws InvalidInput when no plane can be fitted and there is no reference plane to fall
   * back on (first frame without a mounting).
   */
  void
  segment(GroundPlaneEstimate& estimate);

  /** \brief Forgets the tracked reference (back to the mounting, or to none). */
  void
  reset();

  /** \brief The current reference plane, if there is one. */
  std::optional<GroundPlane>
  referencePlane() const;

  /** \brief The parameters. */
  const Parameters&
  parameters() const
  {
    return parameters_;
  }

private:
  Parameters parameters_;
  Eigen::Vector4f reference_{Eigen::Vector4f::Zero()}; // (ā, b̄, c̄, d̄) of n·p − d = 0
  int average_count_{1};                               // k
  // Scratch kept between frames to avoid reallocation.
  pcl::Indices candidates_;
  pcl::Indices shuffled_;
  std::vector<Eigen::Vector4f, Eigen::aligned_allocator<Eigen::Vector4f>> points_;
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/segmentation/impl/ground_plane_tracker.hpp>
#endif
