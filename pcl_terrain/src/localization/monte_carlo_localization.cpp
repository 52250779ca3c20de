// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/localization/monte_carlo_localization.h>
#include <pcl_terrain/localization/resampling.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcl_terrain {

namespace {

std::string
joined(const std::vector<std::string>& names)
{
  std::ostringstream out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out << (i ? ", " : "") << names[i];
  return out.str();
}

void
requireSameClasses(const std::vector<std::string>& map_names, const std::vector<std::string>& names, const char* kind)
{
  if (map_names != names)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization] the map's " << kind << " classes ("
                                        << joined(map_names) << ") differ from the observations' (" << joined(names)
                                        << "); expected a map built with the same model");
}

/** Weighted mean (circular in θ) and covariance of the particles `use` accepts; the weight they
 * hold is returned, 0 if none. */
template <typename Accept>
double
weightedMoments(const Particles& particles, Accept accept, Pose2d& mean, Eigen::Matrix3d& covariance)
{
  double weight = 0.0, x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (const Particle& p : particles)
    if (accept(p)) {
      weight += p.weight;
      x += p.weight * p.x;
      y += p.weight * p.y;
      c += p.weight * std::cos(p.theta);
      s += p.weight * std::sin(p.theta);
    }
  if (!(weight > 0.0))
    return 0.0;
  mean = Pose2d(x / weight, y / weight, std::atan2(s, c));
  covariance.setZero();
  for (const Particle& p : particles)
    if (accept(p)) {
      const Eigen::Vector3d d(p.x - mean.x(), p.y - mean.y(), normalizeAngle(p.theta - mean.z()));
      covariance += p.weight * d * d.transpose();
    }
  covariance /= weight;
  return weight;
}

} // namespace

void
MonteCarloLocalizationParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::MonteCarloLocalizationParameters";
  check::atLeast(where, prefix + "particles", particles, 1);
  check::atLeast(where, prefix + "initial_sigma_m", initial_sigma_m, 0.0);
  check::atLeast(where, prefix + "initial_sigma_rad", initial_sigma_rad, 0.0);
  motion.validate(prefix + "motion.");
  weighting.validate(prefix + "weighting.");
  check::inRange(where, prefix + "resample_threshold", resample_threshold, 0.0, 1.0);
  check::inRange(where, prefix + "alpha_slow", alpha_slow, 0.0, 1.0);
  check::inRange(where, prefix + "alpha_fast", alpha_fast, alpha_slow, 1.0);
  check::greater(where, prefix + "estimate_radius_m", estimate_radius_m, 0.0);
  if (kld.enabled) {
    check::greater(where, prefix + "kld.epsilon", kld.epsilon, 0.0);
    check::greater(where, prefix + "kld.z_quantile", kld.z_quantile, 0.0);
    check::atLeast(where, prefix + "kld.min_particles", kld.min_particles, 1);
    check::atLeast(where, prefix + "kld.max_particles", kld.max_particles, kld.min_particles);
    check::inRange(where, prefix + "particles", particles, kld.min_particles, kld.max_particles);
    check::greater(where, prefix + "kld.bin_size_m", kld.bin_size_m, 0.0);
    check::greater(where, prefix + "kld.bin_size_rad", kld.bin_size_rad, 0.0);
  }
}

MonteCarloLocalization::MonteCarloLocalization(const TerrainMap& map,
                                               const std::vector<std::string>& class_names,
                                               const MonteCarloLocalizationParameters& parameters,
                                               const std::vector<std::string>& object_class_names)
: parameters_((parameters.validate(), parameters))
, motion_(parameters.motion)
, weighting_(map, parameters.weighting)
, resolution_(map.resolution())
, map_box_(map.origin(), map.origin() + map.length().matrix())
, rng_(parameters.seed)
{
  requireSameClasses(map.parameters().class_names, class_names, "terrain");
  if (!object_class_names.empty() && map.objectClassCount() == 0)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization] the map has no object layer; expected one "
                                    "for observations of the object classes ("
                                        << joined(object_class_names) << "), from a map built with objects (§6.6)");
  if (!object_class_names.empty())
    requireSameClasses(map.parameters().object_class_names, object_class_names, "object");
  bin_counts_ = (map.length() / parameters_.estimate_radius_m).ceil().cast<int>().max(1);
  bin_weights_.assign(static_cast<std::size_t>(bin_counts_.prod()), 0.0);
  for (int cell = 0; cell < map.cellCount(); ++cell)
    if (map.observations()[cell] > 0)
      known_cell_corners_.push_back(map.cellBox(map.indexOf(cell)).min());
  if (known_cell_corners_.empty())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization] the map ("
                                        << map.size().x() << " x " << map.size().y()
                                        << " cells) has no cell with terrain data; expected a map built from frames");
}

Particle
MonteCarloLocalization::randomParticle()
{
  std::uniform_int_distribution<std::size_t> pick(0, known_cell_corners_.size() - 1);
  std::uniform_real_distribution<double> in_cell(0.0, resolution_);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  const Eigen::Vector2d& corner = known_cell_corners_[pick(rng_)];
  Particle particle;
  particle.x = corner.x() + in_cell(rng_);
  particle.y = corner.y() + in_cell(rng_);
  particle.theta = heading(rng_);
  return particle;
}

void
MonteCarloLocalization::initializeAround(const Pose2d& pose)
{
  if (!pose.allFinite() || !map_box_.contains(pose.head<2>()))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization::initializeAround] pose = ("
                                        << pose.transpose() << "); expected a finite position on the map ["
                                        << map_box_.min().transpose() << "] - [" << map_box_.max().transpose() << "]");
  std::normal_distribution<double> position(0.0, 1.0);
  particles_.resize(static_cast<std::size_t>(parameters_.particles));
  for (Particle& particle : particles_) {
    particle.x = pose.x() + parameters_.initial_sigma_m * position(rng_);
    particle.y = pose.y() + parameters_.initial_sigma_m * position(rng_);
    particle.theta = normalizeAngle(pose.z() + parameters_.initial_sigma_rad * position(rng_));
    particle.weight = 1.0 / parameters_.particles;
  }
  has_odometry_ = false;
  has_likelihood_averages_ = false;
}

void
MonteCarloLocalization::displace(const Eigen::Isometry2d& moved_T_current)
{
  if (!moved_T_current.matrix().allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization::displace] moved_T_current is not finite");
  if (particles_.empty())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization::displace] no particles; expected "
                                    "initializeAround() or initializeGlobally() first");
  const double turn = std::atan2(moved_T_current.linear()(1, 0), moved_T_current.linear()(0, 0));
  for (Particle& particle : particles_) {
    const Eigen::Vector2d moved = moved_T_current * Eigen::Vector2d(particle.x, particle.y);
    particle.x = moved.x();
    particle.y = moved.y();
    particle.theta = normalizeAngle(particle.theta + turn);
  }
}

void
MonteCarloLocalization::initializeGlobally()
{
  particles_.resize(static_cast<std::size_t>(parameters_.particles));
  for (Particle& particle : particles_) {
    particle = randomParticle();
    particle.weight = 1.0 / parameters_.particles;
  }
  has_odometry_ = false;
  has_likelihood_averages_ = false;
}

LocalizationResult
MonteCarloLocalization::update(const Pose2d& odometry, const LocalizationObservation& observation)
{
  if (particles_.empty())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization::update] no particles; expected "
                                    "initializeAround() or initializeGlobally() first");
  if (!odometry.allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MonteCarloLocalization::update] odometry = ("
                                        << odometry.transpose() << "); expected a finite pose");
  weighting_.setObservation(observation);
  if (has_odometry_)
    motion_.apply(particles_, odometry_, odometry, rng_);
  odometry_ = odometry;
  has_odometry_ = true;

  LocalizationResult result;
  double total = 0.0;
  for (Particle& particle : particles_) {
    const double w = weighting_.weigh(particle.pose()).combined;
    result.observation_likelihood += particle.weight * w;
    particle.weight *= w;
    total += particle.weight;
  }
  // No particle explains the frame: keep the belief as it was predicted rather than divide by 0.
  for (Particle& particle : particles_)
    particle.weight = total > 0.0 ? particle.weight / total : 1.0 / static_cast<double>(particles_.size());

  // Seeded with the first likelihood rather than 0 (Thrun's Tab. 8.3), so that injection works
  // from the start instead of after the ~1/α_slow frames that w_slow would need to build up.
  if (!has_likelihood_averages_) {
    w_slow_ = w_fast_ = result.observation_likelihood;
    has_likelihood_averages_ = true;
  }
  w_slow_ += parameters_.alpha_slow * (result.observation_likelihood - w_slow_);
  w_fast_ += parameters_.alpha_fast * (result.observation_likelihood - w_fast_);

  estimate(result);
  weights_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    weights_[i] = particles_[i].weight;
  result.effective_sample_size = effectiveSampleSize(weights_);
  if (result.effective_sample_size < parameters_.resample_threshold * static_cast<double>(particles_.size()))
    resample(result);
  result.particles = static_cast<int>(particles_.size());
  return result;
}

const Particle&
MonteCarloLocalization::heaviestOfHeaviestBin()
{
  const double side = parameters_.estimate_radius_m;
  particle_bins_.resize(particles_.size());
  touched_bins_.clear();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Particle& p = particles_[i];
    // Particles off the map fall into its border bins.
    const int bx = std::clamp(static_cast<int>(std::floor((p.x - map_box_.min().x()) / side)), 0, bin_counts_.x() - 1);
    const int by = std::clamp(static_cast<int>(std::floor((p.y - map_box_.min().y()) / side)), 0, bin_counts_.y() - 1);
    const int bin = by * bin_counts_.x() + bx;
    particle_bins_[i] = bin;
    if (bin_weights_[static_cast<std::size_t>(bin)] == 0.0)
      touched_bins_.push_back(bin);
    bin_weights_[static_cast<std::size_t>(bin)] += p.weight;
  }
  int best_bin = touched_bins_.front();
  for (const int bin : touched_bins_)
    if (bin_weights_[static_cast<std::size_t>(bin)] > bin_weights_[static_cast<std::size_t>(best_bin)])
      best_bin = bin;
  for (const int bin : touched_bins_)
    bin_weights_[static_cast<std::size_t>(bin)] = 0.0;
  std::size_t heaviest = particles_.size();
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particle_bins_[i] == best_bin && (heaviest == particles_.size() || particles_[i].weight > particles_[heaviest].weight))
      heaviest = i;
  return particles_[heaviest];
}

void
MonteCarloLocalization::estimate(LocalizationResult& result)
{
  const Particle& heaviest = heaviestOfHeaviestBin();
  const double r2 = parameters_.estimate_radius_m * parameters_.estimate_radius_m;
  result.estimate_weight = weightedMoments(
      particles_,
      [&](const Particle& p) {
        const double dx = p.x - heaviest.x, dy = p.y - heaviest.y;
        return dx * dx + dy * dy <= r2;
      },
      result.pose, result.covariance);
  Pose2d mean_of_all;
  weightedMoments(particles_, [](const Particle&) { return true; }, mean_of_all, result.spread);
}

int
MonteCarloLocalization::kldCount(const std::vector<int>& drawn)
{
  const KldSamplingParameters& kld = parameters_.kld;
  bins_.resize(drawn.size());
  for (std::size_t m = 0; m < drawn.size(); ++m) {
    const Particle& p = particles_[static_cast<std::size_t>(drawn[m])];
    // 21 bits per axis: unique for 1 M bins each way, far beyond any map.
    const auto bin = [](double value, double size) {
      return static_cast<std::int64_t>(std::floor(value / size)) & ((std::int64_t{1} << 21) - 1);
    };
    bins_[m] = (bin(p.x, kld.bin_size_m) << 42) | (bin(p.y, kld.bin_size_m) << 21) | bin(p.theta, kld.bin_size_rad);
  }
  std::sort(bins_.begin(), bins_.end());
  const int occupied = static_cast<int>(std::unique(bins_.begin(), bins_.end()) - bins_.begin());
  return std::clamp(kldSampleSize(occupied, kld.epsilon, kld.z_quantile), kld.min_particles, kld.max_particles);
}

void
MonteCarloLocalization::resample(LocalizationResult& result)
{
  result.resampled = true;
  lowVarianceResample(weights_, static_cast<int>(particles_.size()), rng_, drawn_);
  if (parameters_.kld.enabled) {
    const int count = kldCount(drawn_);
    if (count != static_cast<int>(drawn_.size()))
      lowVarianceResample(weights_, count, rng_, drawn_);
  }

  const double injection =
      parameters_.alpha_slow > 0.0 && w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  resampled_.resize(drawn_.size());
  const double weight = 1.0 / static_cast<double>(drawn_.size());
  for (std::size_t m = 0; m < drawn_.size(); ++m) {
    if (injection > 0.0 && uniform(rng_) < injection) {
      resampled_[m] = randomParticle();
      ++result.injected;
    }
    else
      resampled_[m] = particles_[static_cast<std::size_t>(drawn_[m])];
    resampled_[m].weight = weight;
  }
  particles_.swap(resampled_);
}

} // namespace pcl_terrain
