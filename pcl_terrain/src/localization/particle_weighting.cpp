// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/localization/particle_weighting.h>

#include <cmath>

namespace pcl_terrain {

namespace {

/** ⌊f⌋ for |f| < 2³¹ without a libm call (baseline x86-64 has no SSE4.1 round). */
inline int
floorToInt(float f)
{
  const int truncated = static_cast<int>(f);
  return truncated - (f < static_cast<float>(truncated) ? 1 : 0);
}

/** Copies a K × cells layer cell-major with NaN (no data) replaced by 1/K, plus one sentinel
 * cell of 1/K that cells off the map read. */
std::vector<float>
lookupTable(const Eigen::MatrixXf& layer)
{
  const Eigen::Index classes = layer.rows();
  const float uninformed = 1.0f / static_cast<float>(classes);
  std::vector<float> table(static_cast<std::size_t>(classes * (layer.cols() + 1)), uninformed);
  for (Eigen::Index cell = 0; cell < layer.cols(); ++cell)
    if (layer.col(cell).allFinite())
      Eigen::Map<Eigen::VectorXf>(table.data() + cell * classes, classes) = layer.col(cell);
  return table;
}

void
requireLabels(const Eigen::Matrix2Xf& cells, const std::vector<int>& labels, int classes, const char* name)
{
  if (static_cast<Eigen::Index>(labels.size()) != cells.cols())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ParticleWeighting::setObservation] " << labels.size() << " " << name
                                        << " labels for " << cells.cols() << " cells; expected one per cell");
  for (std::size_t j = 0; j < labels.size(); ++j)
    if (labels[j] < 0 || labels[j] >= classes)
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ParticleWeighting::setObservation] " << name << " label " << j
                                          << " = " << labels[j] << "; expected a class of the map in [0, "
                                          << classes - 1 << "]");
}

void
requireFinite(const Eigen::Matrix2Xf& cells, const char* name)
{
  if (!cells.allFinite())
    PCL_TERRAIN_THROW(InvalidInput,
                      "[pcl_terrain::ParticleWeighting::setObservation] " << name << " cell centres are not finite");
}

} // namespace

void
ParticleWeightingParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::ParticleWeightingParameters";
  check::inRange(where, prefix + "kappa", kappa, 0.0, 1.0);
  check::atLeast(where, prefix + "obstacle_height", obstacle_height, 0.0f);
  check::inRange(where, prefix + "object_share", object_share, 0.0, 1.0);
}

void
ParticleWeighting::CellSet::assign(const Eigen::Matrix2Xf& cells, const std::vector<int>* labels, float inverse_resolution)
{
  const std::size_t n = static_cast<std::size_t>(cells.cols());
  u.resize(n);
  v.resize(n);
  label.resize(labels ? n : 0);
  for (std::size_t j = 0; j < n; ++j) {
    u[j] = cells(0, static_cast<Eigen::Index>(j)) * inverse_resolution;
    v[j] = cells(1, static_cast<Eigen::Index>(j)) * inverse_resolution;
    if (labels)
      label[j] = (*labels)[j];
  }
}

ParticleWeighting::ParticleWeighting(const TerrainMap& map, const ParticleWeightingParameters& parameters)
: parameters_(parameters)
, origin_(map.origin())
, inverse_resolution_(1.0 / map.resolution())
, size_x_(map.size().x())
, size_y_(map.size().y())
, classes_(map.classCount())
, object_classes_(map.objectClassCount())
, terrain_table_(lookupTable(map.classProbabilities()))
{
  parameters_.validate();
  if (object_classes_ > 0)
    object_table_ = lookupTable(map.objectProbabilities());
  occupied_.assign(static_cast<std::size_t>(map.cellCount()) + 1, 0);
  for (int cell = 0; cell < map.cellCount(); ++cell)
    occupied_[static_cast<std::size_t>(cell)] = map.heights()[cell] > parameters_.obstacle_height ? 1 : 0;
}

void
ParticleWeighting::setObservation(const LocalizationObservation& observation)
{
  requireFinite(observation.terrain_cells, "terrain");
  requireFinite(observation.occupied_cells, "occupied");
  requireFinite(observation.object_cells, "object");
  requireLabels(observation.terrain_cells, observation.terrain_labels, classes_, "terrain");
  if (object_classes_ > 0)
    requireLabels(observation.object_cells, observation.object_labels, object_classes_, "object");
  const auto inverse_resolution = static_cast<float>(inverse_resolution_);
  terrain_cells_.assign(observation.terrain_cells, &observation.terrain_labels, inverse_resolution);
  occupied_cells_.assign(observation.occupied_cells, nullptr, inverse_resolution);
  // Without an object layer there is nothing to compare object cells with.
  object_cells_.assign(object_classes_ > 0 ? observation.object_cells : Eigen::Matrix2Xf(), &observation.object_labels,
                       inverse_resolution);
}

template <typename UseCell>
void
ParticleWeighting::forEachMapCell(const Pose2d& pose, const CellSet& cells, UseCell use) const
{
  const auto a = static_cast<float>((pose.x() - origin_.x()) * inverse_resolution_);
  const auto b = static_cast<float>((pose.y() - origin_.y()) * inverse_resolution_);
  const auto c = static_cast<float>(std::cos(pose.z()));
  const auto s = static_cast<float>(std::sin(pose.z()));
  const int off_map = size_x_ * size_y_; // the tables' sentinel cell
  for (std::size_t j = 0; j < cells.u.size(); ++j) {
    const int ix = floorToInt(a + c * cells.u[j] - s * cells.v[j]);
    const int iy = floorToInt(b + s * cells.u[j] + c * cells.v[j]);
    const bool inside = static_cast<unsigned>(ix) < static_cast<unsigned>(size_x_) &&
                        static_cast<unsigned>(iy) < static_cast<unsigned>(size_y_);
    use(j, inside ? iy * size_x_ + ix : off_map);
  }
}

MeasurementWeights
ParticleWeighting::weigh(const Pose2d& pose) const
{
  MeasurementWeights weights;
  double share_sum = 0.0, weighted_sum = 0.0;
  const double object_share = object_table_.empty() ? 0.0 : parameters_.object_share;
  const auto addTerm = [&](double weight, double share) {
    share_sum += share;
    weighted_sum += share * weight;
  };

  if (!terrain_cells_.u.empty()) {
    float sum = 0.0f;
    forEachMapCell(pose, terrain_cells_, [&](std::size_t j, int cell) {
      sum += terrain_table_[static_cast<std::size_t>(cell * classes_ + terrain_cells_.label[j])];
    });
    weights.terrain = sum / static_cast<double>(terrain_cells_.u.size());
    addTerm(weights.terrain, (1.0 - object_share) * parameters_.kappa);
  }
  if (!occupied_cells_.u.empty()) {
    int hits = 0;
    forEachMapCell(pose, occupied_cells_, [&](std::size_t, int cell) { hits += occupied_[static_cast<std::size_t>(cell)]; });
    weights.height = hits / static_cast<double>(occupied_cells_.u.size());
    addTerm(weights.height, (1.0 - object_share) * (1.0 - parameters_.kappa));
  }
  if (!object_cells_.u.empty()) {
    float sum = 0.0f;
    forEachMapCell(pose, object_cells_, [&](std::size_t j, int cell) {
      sum += object_table_[static_cast<std::size_t>(cell * object_classes_ + object_cells_.label[j])];
    });
    weights.objects = sum / static_cast<double>(object_cells_.u.size());
    addTerm(weights.objects, object_share);
  }
  weights.combined = share_sum > 0.0 ? weighted_sum / share_sum : 1.0;
  return weights;
}

} // namespace pcl_terrain
