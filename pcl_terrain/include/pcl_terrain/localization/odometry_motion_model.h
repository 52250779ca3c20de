// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/localization/particle.h>

#include <random>
#include <string>

namespace pcl_terrain {

/** \brief Noise of the odometry motion model, as amcl's `odom_alpha1…4` (Thrun et al. 2005,
 * Tab. 5.6), and the largest increment accepted between two frames. */
struct OdometryMotionModelParameters {
  /** \brief α1: rotation noise from rotation, rad²/rad² (amcl's default 0.2). */
  double alpha1{0.2};
  /** \brief α2: rotation noise from translation, rad²/m² (0.2). */
  double alpha2{0.2};
  /** \brief α3: translation noise from translation, m²/m² (0.2). */
  double alpha3{0.2};
  /** \brief α4: translation noise from rotation, m²/rad² (0.2). */
  double alpha4{0.2};
  /** \brief An odometry step longer than this is a jump (a reset or a corrupt record), not a
   * motion, metres (1 m: 16 m/s at the FX6's 16 Hz, ours). */
  double max_translation_m{1.0};
  /** \brief A heading change larger than this is a jump, radians (π/2, ours). */
  double max_rotation_rad{M_PI / 2.0};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The odometry motion model of §2.5 in amcl's form (`AMCLOdom::UpdateAction`, the
 * "diff" model; Thrun et al. 2005, Tab. 5.6): each particle moves by the odometry increment,
 * decomposed into a rotation δ_rot1, a translation δ_trans and a rotation δ_rot2, each perturbed
 * by zero-mean Gaussian noise.
 * \details With δ_trans = |Δxy|, δ_rot1 = atan2(Δy, Δx) − θ_prev (0 when δ_trans < 1 cm),
 * δ_rot2 = Δθ − δ_rot1, and r1, r2 the smaller of |δ_rot| and |δ_rot − π| (so that driving
 * backwards is as noisy as forwards):
 * - δ̂_rot1 = δ_rot1 − N(0, α1 r1² + α2 δ_trans²),
 * - δ̂_trans = δ_trans − N(0, α3 δ_trans² + α4 (r1² + r2²)),
 * - δ̂_rot2 = δ_rot2 − N(0, α1 r2² + α2 δ_trans²),
 * and the particle moves by δ̂_trans along θ + δ̂_rot1 and turns by δ̂_rot1 + δ̂_rot2.
 * \code
 * pcl_terrain::OdometryMotionModel motion;
 * std::mt19937 rng{42};
 * motion.apply(particles, odometry_previous, odometry_now, rng);
 * \endcode
 * \note Const after construction; the random generator is the caller's.
 * \ingroup localization
 */
class OdometryMotionModel {
public:
  /** \brief \throws InvalidParameter as OdometryMotionModelParameters::validate() */
  explicit OdometryMotionModel(const OdometryMotionModelParameters& parameters = OdometryMotionModelParameters());

  /** \brief Moves every particle by the increment between two odometry poses.
   * \param[in,out] particles poses moved in place; weights unchanged
   * \param[in] odometry_previous the odometry pose (x, y, θ) at the previous frame, odometry frame
   * \param[in] odometry_current the odometry pose at this frame
   * \param[in,out] rng the random generator
   * \throws InvalidInput for a non-finite pose or a step beyond max_translation_m or
   * max_rotation_rad; the particles are then unchanged */
  void
  apply(Particles& particles, const Pose2d& odometry_previous, const Pose2d& odometry_current, std::mt19937& rng) const;

  /** \brief The parameters. */
  const OdometryMotionModelParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  OdometryMotionModelParameters parameters_;
};

} // namespace pcl_terrain
