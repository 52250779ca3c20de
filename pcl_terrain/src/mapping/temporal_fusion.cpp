// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/mapping/temporal_fusion.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcl_terrain {

namespace {

constexpr double measurement_guard = 1e-6;
constexpr float sum_tolerance = 1e-3f;

void
validatePriors(const std::vector<float>& priors, int count, const std::string& name)
{
  constexpr const char* where = "pcl_terrain::TemporalFusionParameters";
  if (priors.empty())
    return;
  check::inRange(where, name + " size", static_cast<int>(priors.size()), count, count);
  float sum = 0.0f;
  for (std::size_t i = 0; i < priors.size(); ++i) {
    if (!(priors[i] > 0.0f && priors[i] < 1.0f))
      check::inRange(where, name + "[" + std::to_string(i) + "]", priors[i], 1e-6f, 1.0f - 1e-6f);
    sum += priors[i];
  }
  check::inRange(where, name + " sum", sum, 1.0f - sum_tolerance, 1.0f + sum_tolerance);
}

Eigen::VectorXf
priorsOrUniform(const std::vector<float>& priors, int count)
{
  if (priors.empty())
    return Eigen::VectorXf::Constant(count, 1.0f / static_cast<float>(std::max(count, 1)));
  return Eigen::Map<const Eigen::VectorXf>(priors.data(), static_cast<Eigen::Index>(priors.size()));
}

/** Raises the classes below `bound` to it and rescales the others to keep the sum at 1. */
void
clampFromBelow(Eigen::Ref<Eigen::VectorXd> p, double bound)
{
  if (bound <= 0.0)
    return;
  std::vector<bool> raised(static_cast<std::size_t>(p.size()), false);
  // Each pass raises at least one more class, so K passes suffice.
  for (Eigen::Index pass = 0; pass < p.size(); ++pass) {
    double free_mass = 1.0, free_sum = 0.0;
    bool changed = false;
    for (Eigen::Index y = 0; y < p.size(); ++y) {
      if (!raised[static_cast<std::size_t>(y)] && p[y] < bound) {
        raised[static_cast<std::size_t>(y)] = true;
        changed = true;
      }
      if (raised[static_cast<std::size_t>(y)])
        free_mass -= bound;
      else
        free_sum += p[y];
    }
    if (!changed)
      return;
    for (Eigen::Index y = 0; y < p.size(); ++y)
      p[y] = raised[static_cast<std::size_t>(y)] ? bound : p[y] * free_mass / free_sum;
  }
}

} // namespace

void
TemporalFusionParameters::validate(int classes, int object_classes, const std::string& prefix) const
{
  validatePriors(class_priors, classes, prefix + "class_priors");
  validatePriors(object_priors, object_classes, prefix + "object_priors");
  const float bound = 1.0f / static_cast<float>(std::max(classes, 1)); // K classes at the bound would leave no mass
  if (!(min_probability >= 0.0f && min_probability < bound)) {
    std::ostringstream message;
    message << "[pcl_terrain::TemporalFusionParameters] " << prefix << "min_probability = " << min_probability
            << "; expected in [0, 1/K = " << bound << ")";
    throw InvalidParameter(message.str(), prefix + "min_probability", __FILE__, __func__, __LINE__);
  }
}

void
bayesUpdate(Eigen::Ref<Eigen::VectorXf> cell,
            const Eigen::Ref<const Eigen::VectorXf>& measurement,
            const Eigen::Ref<const Eigen::VectorXf>& prior,
            float min_probability)
{
  const bool no_data = cell.array().isNaN().any();
  Eigen::VectorXd updated(cell.size());
  for (Eigen::Index y = 0; y < cell.size(); ++y) {
    const double p_t = std::clamp(static_cast<double>(measurement[y]), measurement_guard, 1.0 - measurement_guard);
    const double p_y = prior[y];
    const double p_before = no_data ? p_y : static_cast<double>(cell[y]);
    // Eq. 6.4; a stored 0 or 1 gives odds ∞ or 0, which the formula takes to 0 or 1 as it should.
    updated[y] = 1.0 / (1.0 + (1.0 - p_t) / p_t * ((1.0 - p_before) / p_before) * (p_y / (1.0 - p_y)));
  }
  updated /= updated.sum(); // Eq. 6.5–6.6
  clampFromBelow(updated, min_probability);
  cell = updated.cast<float>();
}

TemporalFusion::TemporalFusion(const TemporalFusionParameters& parameters, int classes, int object_classes)
{
  check::atLeast("pcl_terrain::TemporalFusion", "classes", classes, 1);
  check::atLeast("pcl_terrain::TemporalFusion", "object_classes", object_classes, 0);
  parameters.validate(classes, object_classes);
  class_priors_ = priorsOrUniform(parameters.class_priors, classes);
  object_priors_ = priorsOrUniform(parameters.object_priors, object_classes);
  min_probability_ = parameters.min_probability;
}

void
TemporalFusion::update(TerrainMap& map, const MapObservation& observation, double stamp_s) const
{
  if (map.classCount() != class_priors_.size())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TemporalFusion::update] the map has " << map.classCount()
                                        << " classes; expected " << class_priors_.size());
  if (observation.probabilities.rows() != map.classCount() ||
      observation.probabilities.cols() != static_cast<Eigen::Index>(observation.cells.size()))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TemporalFusion::update] observation probabilities are "
                                        << observation.probabilities.rows() << " x " << observation.probabilities.cols()
                                        << "; expected " << map.classCount() << " x " << observation.cells.size());
  for (std::size_t i = 0; i < observation.cells.size(); ++i) {
    const int cell = observation.cells[i];
    if (cell < 0 || cell >= map.cellCount())
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TemporalFusion::update] observation cell " << cell
                                          << " lies outside the map of " << map.cellCount()
                                          << " cells; expected the map it was projected onto");
    bayesUpdate(map.classProbabilities().col(cell), observation.probabilities.col(static_cast<Eigen::Index>(i)),
                class_priors_, min_probability_);
    ++map.observations()[cell];
    map.stamps()[cell] = stamp_s;
  }
}

void
TemporalFusion::updateObjects(TerrainMap& map, const Polygon2f& footprint, const Eigen::VectorXf& probabilities, double stamp_s) const
{
  constexpr const char* where = "pcl_terrain::TemporalFusion::updateObjects";
  if (map.objectClassCount() == 0 || map.objectClassCount() != object_priors_.size())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] the map has " << map.objectClassCount()
                                        << " object classes; expected " << object_priors_.size() << " (and at least 1)");
  if (probabilities.size() != object_priors_.size() || (probabilities.array() < 0.0f).any() || !probabilities.allFinite() ||
      std::abs(probabilities.sum() - 1.0f) > sum_tolerance)
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] probabilities = [" << probabilities.transpose()
                                        << "]; expected " << object_priors_.size() << " values >= 0 summing to 1");
  Eigen::AlignedBox2d bounds;
  for (const Eigen::Vector2f& v : footprint)
    bounds.extend(v.cast<double>());
  if (footprint.size() < 3 || !bounds.min().allFinite() || !bounds.max().allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] footprint has " << footprint.size()
                                        << " vertices (or a non-finite one); expected a polygon of at least 3");
  map.grow(bounds);
  const TerrainMap::Index lo = map.clampedIndex(bounds.min()), hi = map.clampedIndex(bounds.max());
  for (int iy = lo.y(); iy <= hi.y(); ++iy)
    for (int ix = lo.x(); ix <= hi.x(); ++ix) {
      const TerrainMap::Position centre = map.position(TerrainMap::Index(ix, iy));
      if (!pointInPolygon(footprint, static_cast<float>(centre.x()), static_cast<float>(centre.y())))
        continue;
      const int cell = map.linearIndex(TerrainMap::Index(ix, iy));
      bayesUpdate(map.objectProbabilities().col(cell), probabilities, object_priors_, 0.0f);
      map.stamps()[cell] = stamp_s;
    }
}

} // namespace pcl_terrain
