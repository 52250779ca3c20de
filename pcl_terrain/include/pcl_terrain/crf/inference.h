// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/crf/grid_crf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::crf {

/** \brief Parameters of Gibbs sampling in simulated annealing (Alg. 2); defaults from §5.4. */
struct AnnealingParameters {
  double initial_temperature{2.0}; ///< T0 (2)
  double cooling{0.98};            ///< c, in (0, 1) (0.98)
  int max_iterations{100};         ///< N sweeps at most (100)
  double threshold{0.05};          ///< t: stop when |E − E_old| <= t (0.05)
  bool random_order{false};        ///< visit the cells in a random order each sweep instead of a deterministic sweep
  std::uint32_t seed{1};           ///< of the sampler's random numbers

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief A label configuration found by an inference method, with its energy history. */
struct InferenceResult {
  std::vector<int> labels;          ///< y*, one label per variable
  double initial_energy{0.0};       ///< E of the initialization (Alg. 1)
  double energy{0.0};               ///< E(y*)
  std::vector<double> energy_trace; ///< E after each sweep
  int iterations{0};                ///< sweeps done
};

/** \brief Alg. 1: every variable takes the label of minimal unary energy. */
std::vector<int>
initialLabels(const GridCrf& crf);

/** \brief Alg. 2: Gibbs sampling in a simulated-annealing scheme, started from Alg. 1.
 * \details Each sweep samples every variable from exp(−E_k / T) over its K local energies,
 * then cools T by c; it stops after N sweeps or when the total energy changed by at most t.
 * The result is the lowest-energy configuration visited, finished by greedy sweeps (the
 * zero-temperature limit) until no label changes: it never ends above the initialization (the
 * sampler itself may climb at high temperature) and is always a local minimum, however early
 * the threshold t stopped the schedule.
 * \throws InvalidParameter for invalid parameters
 */
InferenceResult
anneal(const GridCrf& crf, const AnnealingParameters& parameters = {});

/** \brief Iterated conditional modes from Alg. 1: each variable greedily takes its best label
 * until a sweep changes nothing (or max_sweeps). The baseline annealing is compared with. */
InferenceResult
icm(const GridCrf& crf, int max_sweeps = 100);

/** \brief The exact minimum by enumerating all K^M configurations — for tests on tiny grids.
 * \throws InvalidParameter if K^M exceeds 2^24 */
InferenceResult
exactMinimum(const GridCrf& crf);

/** \brief The recomputed cell probabilities of Eq. 6.7,
 * p(y_i | x_i, {y_j}) ∝ p(y_i | x_i) / p(y_i) · Π_{j ∈ N_i} p(y_i | y_j), normalized per row.
 * \param[in] probabilities M × K cell-wise p(y|x)
 * \param[in] labels the labels y* found by inference
 * \return M × K, rows sum to 1 (a variable without neighbours gets p(y|x)/p(y), normalized)
 * \ingroup crf
 */
Eigen::MatrixXd
recomputeProbabilities(const GridGraph& graph,
                       const Eigen::MatrixXd& probabilities,
                       const std::vector<int>& labels,
                       const AdjacencyModel& model);

} // namespace pcl_terrain::crf
