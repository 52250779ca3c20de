// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/crf/inference.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace pcl_terrain::crf {

void
AnnealingParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::crf::AnnealingParameters";
  check::greater(where, prefix + "initial_temperature", initial_temperature, 0.0);
  check::greater(where, prefix + "cooling", cooling, 0.0);
  if (!(cooling < 1.0))
    check::detail::fail(where, prefix + "cooling", cooling, "< 1");
  check::atLeast(where, prefix + "max_iterations", max_iterations, 1);
  check::atLeast(where, prefix + "threshold", threshold, 0.0);
}

std::vector<int>
initialLabels(const GridCrf& crf)
{
  std::vector<int> labels(static_cast<std::size_t>(crf.graph().size()), 0);
  for (int i = 0; i < crf.graph().size(); ++i)
    for (int k = 1; k < crf.classes(); ++k)
      if (crf.unary(i, k) < crf.unary(i, labels[static_cast<std::size_t>(i)]))
        labels[static_cast<std::size_t>(i)] = k;
  return labels;
}

namespace {
/** One greedy sweep (the zero-temperature limit of a Gibbs sweep); whether a label changed. */
bool
greedySweep(const GridCrf& crf, std::vector<int>& labels)
{
  bool changed = false;
  for (int i = 0; i < crf.graph().size(); ++i) {
    int& label = labels[static_cast<std::size_t>(i)];
    double best = crf.localEnergy(labels, i, label);
    for (int k = 0; k < crf.classes(); ++k) {
      const double e = crf.localEnergy(labels, i, k);
      if (e < best - 1e-12) {
        best = e;
        label = k;
        changed = true;
      }
    }
  }
  return changed;
}
} // namespace

InferenceResult
anneal(const GridCrf& crf, const AnnealingParameters& parameters)
{
  parameters.validate();
  const int m = crf.graph().size();
  const int k_count = crf.classes();
  InferenceResult result;
  result.labels = initialLabels(crf);
  result.initial_energy = result.energy = crf.totalEnergy(result.labels);

  std::vector<int> labels = result.labels;
  std::vector<int> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> energies(static_cast<std::size_t>(k_count));
  std::mt19937 rng(parameters.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  double temperature = parameters.initial_temperature;
  double previous = result.energy;
  for (int sweep = 0; sweep < parameters.max_iterations; ++sweep) {
    if (parameters.random_order)
      std::shuffle(order.begin(), order.end(), rng);
    for (const int i : order) {
      for (int k = 0; k < k_count; ++k)
        energies[static_cast<std::size_t>(k)] = crf.localEnergy(labels, i, k);
      // Sample from exp(−E_k / T), shifted by the minimum for numerical range.
      const double lowest = *std::min_element(energies.begin(), energies.end());
      double sum = 0.0;
      for (auto& e : energies) {
        e = std::exp(-(e - lowest) / temperature);
        sum += e;
      }
      double draw = uniform(rng) * sum;
      int chosen = k_count - 1;
      for (int k = 0; k < k_count; ++k) {
        draw -= energies[static_cast<std::size_t>(k)];
        if (draw <= 0.0) {
          chosen = k;
          break;
        }
      }
      labels[static_cast<std::size_t>(i)] = chosen;
    }
    const double energy = crf.totalEnergy(labels);
    result.energy_trace.push_back(energy);
    result.iterations = sweep + 1;
    if (energy < result.energy) {
      result.energy = energy;
      result.labels = labels;
    }
    if (std::abs(energy - previous) <= parameters.threshold)
      break;
    previous = energy;
    temperature *= parameters.cooling;
  }
  // Quench: finish the best configuration at zero temperature, so that it is at least a local
  // minimum however early the energy threshold stopped the schedule.
  while (greedySweep(crf, result.labels)) {
  }
  result.energy = crf.totalEnergy(result.labels);
  return result;
}

InferenceResult
icm(const GridCrf& crf, int max_sweeps)
{
  check::atLeast("pcl_terrain::crf::icm", "max_sweeps", max_sweeps, 1);
  InferenceResult result;
  result.labels = initialLabels(crf);
  result.initial_energy = crf.totalEnergy(result.labels);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    const bool changed = greedySweep(crf, result.labels);
    result.energy_trace.push_back(crf.totalEnergy(result.labels));
    result.iterations = sweep + 1;
    if (!changed)
      break;
  }
  result.energy = crf.totalEnergy(result.labels);
  return result;
}

InferenceResult
exactMinimum(const GridCrf& crf)
{
  const int m = crf.graph().size();
  const double configurations = std::pow(static_cast<double>(crf.classes()), m);
  check::inRange("pcl_terrain::crf::exactMinimum", "K^M", configurations, 1.0, 16777216.0);
  InferenceResult result;
  result.labels = initialLabels(crf);
  result.initial_energy = result.energy = crf.totalEnergy(result.labels);
  std::vector<int> labels(static_cast<std::size_t>(m), 0);
  for (long long n = 0; n < static_cast<long long>(configurations); ++n) {
    const double energy = crf.totalEnergy(labels);
    if (energy < result.energy) {
      result.energy = energy;
      result.labels = labels;
    }
    // Next configuration, as an odometer in base K.
    for (int i = 0; i < m && ++labels[static_cast<std::size_t>(i)] == crf.classes(); ++i)
      labels[static_cast<std::size_t>(i)] = 0;
  }
  return result;
}

Eigen::MatrixXd
recomputeProbabilities(const GridGraph& graph,
                       const Eigen::MatrixXd& probabilities,
                       const std::vector<int>& labels,
                       const AdjacencyModel& model)
{
  constexpr const char* where = "pcl_terrain::crf::recomputeProbabilities";
  const int classes = static_cast<int>(probabilities.cols());
  model.validate(classes);
  if (probabilities.rows() != graph.size() || labels.size() != static_cast<std::size_t>(graph.size()))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << probabilities.rows() << " probability rows and "
                                            << labels.size() << " labels for " << graph.size() << " variables");
  Eigen::MatrixXd result(graph.size(), classes);
  for (int i = 0; i < graph.size(); ++i) {
    // In logs: the product over up to eight neighbours of small probabilities underflows quickly.
    Eigen::ArrayXd log_p = probabilities.row(i).transpose().array().max(1e-12).log() - model.prior.array().log();
    for (int arc = graph.neighbourBegin(i); arc < graph.neighbourEnd(i); ++arc) {
      const int b = labels[static_cast<std::size_t>(graph.target(arc))];
      log_p += model.conditional.row(b).transpose().array().log();
    }
    const Eigen::ArrayXd p = (log_p - log_p.maxCoeff()).exp();
    result.row(i) = (p / p.sum()).transpose();
  }
  return result;
}

} // namespace pcl_terrain::crf
