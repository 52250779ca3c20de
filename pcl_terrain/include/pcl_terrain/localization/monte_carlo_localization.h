// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/localization/localization_observation.h>
#include <pcl_terrain/localization/odometry_motion_model.h>
#include <pcl_terrain/localization/particle.h>
#include <pcl_terrain/localization/particle_weighting.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief KLD-sampling (Fox 2003): the particle count adapts at each resampling to the number of
 * (x, y, θ) histogram bins the particles occupy. Defaults are amcl's, but for the limits. */
struct KldSamplingParameters {
  bool enabled{false};                  ///< off: the count stays MonteCarloLocalizationParameters::particles
  double epsilon{0.01};                 ///< ε, the bound on the KL distance (amcl `kld_err`)
  double z_quantile{2.326};             ///< z_{1−δ} for δ = 0.01 (amcl `kld_z` = 0.99)
  int min_particles{500};               ///< lower limit (amcl 100; ours, so that a tight cluster keeps a reserve)
  int max_particles{10000};             ///< upper limit (amcl 5000; ours, 10 000 fit in 5 ms)
  double bin_size_m{0.5};               ///< bin side in x and y, metres (amcl 0.5)
  double bin_size_rad{10.0 * M_PI / 180.0}; ///< bin side in θ (amcl 10°)
};

/** \brief Parameters of MonteCarloLocalization (§2.5, §6.5). */
struct MonteCarloLocalizationParameters {
  /** \brief N, the particle count (2000, §6.7); the initial count with KLD-sampling. */
  int particles{2000};
  /** \brief σ of x and y of initializeAround(), metres (0.5, ours). */
  double initial_sigma_m{0.5};
  /** \brief σ of θ of initializeAround(), radians (0.1, ours). */
  double initial_sigma_rad{0.1};
  /** \brief The odometry motion model (amcl's defaults). */
  OdometryMotionModelParameters motion;
  /** \brief κ, τ and the object share of the importance weights (§6.5.1). */
  ParticleWeightingParameters weighting;
  /** \brief Selective resampling: only when the effective sample size falls below this fraction
   * of N (0.5, Grisetti et al. 2007), in [0, 1]; 1 resamples every frame as Alg. 3. */
  double resample_threshold{0.5};
  /** \brief Augmented MCL (Thrun et al. 2005, Tab. 8.3): decay rates of the long- and short-term
   * averages of the observation likelihood, 0 ≤ α_slow ≤ α_fast ≤ 1 (0.001 and 0.1, as amcl
   * suggests); at resampling a particle is replaced by a random one on the map with probability
   * max(0, 1 − w_fast / w_slow). Both averages start at the first frame's likelihood after an
   * initialization (Thrun starts them at 0, which delays injection by ~1/α_slow frames).
   * α_slow = 0 turns injection off. */
  double alpha_slow{0.001};
  double alpha_fast{0.1};
  /** \brief Optional adaptive particle count. */
  KldSamplingParameters kld;
  /** \brief The estimate is the weighted mean of the particles within this distance of the
   * heaviest one (§2.5), taken from the square bin of this side with the most weight, metres
   * (1 m, ours). */
  double estimate_radius_m{1.0};
  /** \brief Seed of the filter's random generator. */
  std::uint32_t seed{42};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The filter's state after one frame. */
struct LocalizationResult {
  Pose2d pose{Pose2d::Zero()};                       ///< estimate (x, y, θ), map frame (§2.5)
  Eigen::Matrix3d covariance{Eigen::Matrix3d::Zero()}; ///< of the particles within the estimate radius
  Eigen::Matrix3d spread{Eigen::Matrix3d::Zero()};     ///< covariance of all particles (multi-modal belief)
  double estimate_weight{0.0};        ///< share of the weight within the estimate radius, in (0, 1]
  int particles{0};                   ///< N after this frame
  double effective_sample_size{0.0};  ///< N_eff after the sensor update, before resampling
  bool resampled{false};              ///< whether N_eff fell below the threshold
  int injected{0};                    ///< random particles injected by augmented MCL
  double observation_likelihood{0.0}; ///< w_avg = Σ w_{t−1} w: how well the map explains the frame
};

/** \brief Semantic Monte Carlo localization on a prior terrain map (§2.5, Alg. 3, §6.5).
 * \details Each update() moves the particles by the odometry increment since the previous frame
 * (OdometryMotionModel), multiplies their weights by the importance weight of the frame's
 * observation (ParticleWeighting, Eq. 6.8–6.10), estimates the pose as the weighted mean of the
 * particles within estimate_radius_m of the heaviest one (§2.5, with a circular mean of θ) —
 * the heaviest one of the square bin of that side holding the most weight, because right after a
 * resampling the single heaviest particle is one frame's luckiest and may lie anywhere — and
 * resamples by low-variance resampling when the effective sample size falls below
 * resample_threshold · N, injecting random particles (augmented MCL) when the short-term
 * likelihood drops below the long-term one, so that a kidnapped robot is found again, and
 * optionally adapting N (KLD-sampling). Random particles and initializeGlobally() draw poses
 * uniformly over the map's cells with terrain data and uniformly in θ.
 *
 * The filter copies what it needs of the map (ParticleWeighting's tables, the known cells), so
 * the map may change or go after construction. Deterministic for a seed.
 * \code
 * pcl_terrain::MonteCarloLocalizationParameters parameters;
 * parameters.particles = 2000; // §6.7
 * pcl_terrain::MonteCarloLocalization mcl(map, forest.schema().class_names, parameters);
 * mcl.initializeAround(pcl_terrain::Pose2d(0.0, 0.0, 0.0)); // or mcl.initializeGlobally()
 * for (const auto& frame : drive) {
 *   const auto observation = makeLocalizationObservation(frame.grid, labels, robot_T_ground);
 *   const pcl_terrain::LocalizationResult result = mcl.update(frame.odometry, observation);
 *   use(result.pose, result.covariance);
 * }
 * \endcode
 * \note Not thread-safe; one filter per robot.
 * \ingroup localization
 */
class MonteCarloLocalization {
public:
  /** \brief A filter on `map` for observations labelled with `class_names` (the model's).
   * \param[in] map the prior map; copied into lookup tables
   * \param[in] class_names the terrain classes of observation labels, which must be the map's
   * \param[in] parameters the filter's parameters
   * \param[in] object_class_names the object classes of object labels, which must be those of the
   * map's object layer; empty: no object observations
   * \throws InvalidParameter as MonteCarloLocalizationParameters::validate()
   * \throws InvalidInput for a map of other classes or object classes (or without an object
   * layer when object classes are given), or without any cell with terrain data */
  MonteCarloLocalization(const TerrainMap& map,
                         const std::vector<std::string>& class_names,
                         const MonteCarloLocalizationParameters& parameters = MonteCarloLocalizationParameters(),
                         const std::vector<std::string>& object_class_names = {});

  /** \brief Spreads N particles normally around `pose` (σ initial_sigma_m, initial_sigma_rad),
   * equally weighted, and forgets the previous odometry.
   * \throws InvalidInput for a non-finite pose or a position off the map */
  void
  initializeAround(const Pose2d& pose);

  /** \brief Spreads N particles uniformly over the map's known cells and all headings (global
   * localization), equally weighted, and forgets the previous odometry. */
  void
  initializeGlobally();

  /** \brief Moves every particle rigidly by `moved_T_current` (s ← moved_T_current ∘ s, map
   * frame), keeping the weights, the last odometry and the likelihood averages: the robot's belief
   * "carried away" without its knowledge, for kidnapping experiments (§2.5).
   * \details Unlike initializeAround(), the averages of augmented MCL are kept, so that the drop
   * of the observation likelihood at the wrong place triggers the injection of random particles.
   * Particles moved off the map stay there (they read p = 1/K, Eq. 6.8) until resampled away.
   * \throws InvalidInput for a non-finite transform or before any initialization */
  void
  displace(const Eigen::Isometry2d& moved_T_current);

  /** \brief One frame of Alg. 3: motion update, sensor update, estimate, selective resampling.
   * \param[in] odometry the robot's odometry pose (x, y, θ) at this frame, odometry frame; the
   * first frame after initialization only records it
   * \param[in] observation the frame's labelled and occupied cells, robot frame
   * \return the estimate and the filter's state
   * \throws InvalidInput before any initialization, for a non-finite odometry pose or a jump
   * (OdometryMotionModel::apply()), or a bad observation (ParticleWeighting::setObservation());
   * the filter is then unchanged */
  LocalizationResult
  update(const Pose2d& odometry, const LocalizationObservation& observation);

  /** \brief The particles (weights normalized). */
  const Particles&
  particles() const
  {
    return particles_;
  }

  /** \brief The parameters. */
  const MonteCarloLocalizationParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  /** A pose uniform over the known cells and all headings. */
  Particle
  randomParticle();

  /** The heaviest particle of the square bin (side estimate_radius_m, over the map) that holds
   * the most weight. */
  const Particle&
  heaviestOfHeaviestBin();

  /** Fills the estimate, covariance, spread and estimate weight of `result`. */
  void
  estimate(LocalizationResult& result);

  /** Low-variance resampling with augmented-MCL injection and the KLD count. */
  void
  resample(LocalizationResult& result);

  /** N for the next set by the KLD bound over the bins of `drawn` (indices into particles_). */
  int
  kldCount(const std::vector<int>& drawn);

  MonteCarloLocalizationParameters parameters_;
  OdometryMotionModel motion_;
  ParticleWeighting weighting_;
  std::vector<Eigen::Vector2d> known_cell_corners_; // lower-left corner of each cell with terrain data
  double resolution_;
  Eigen::AlignedBox2d map_box_;
  std::mt19937 rng_;
  Particles particles_;
  Particles resampled_;                // reused buffers: no allocation per frame at a steady N
  std::vector<double> weights_;
  std::vector<int> drawn_;
  std::vector<std::int64_t> bins_;
  Eigen::Array2i bin_counts_;          // estimate bins along x and y over the map
  std::vector<double> bin_weights_;    // all 0 between estimates
  std::vector<int> touched_bins_;
  std::vector<int> particle_bins_;
  bool has_odometry_{false};
  Pose2d odometry_{Pose2d::Zero()};
  bool has_likelihood_averages_{false};
  double w_slow_{0.0};
  double w_fast_{0.0};
};

} // namespace pcl_terrain
