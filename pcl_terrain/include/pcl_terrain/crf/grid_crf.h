// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl_terrain::crf {

/** \brief Which neighbours of a cell are joined to it (§2.4.1, Fig. 2.4). */
enum class Neighbourhood { four = 4, eight = 8 };

/** \brief The variables of a terrain grid and who neighbours whom.
 * \details Only classified, non-obstacle cells are variables (§5.3); a neighbour that is not a
 * variable is simply absent, so border and obstacle cells have fewer neighbours.
 * \ingroup crf
 */
class GridGraph {
public:
  /** \brief Builds the graph.
   * \param[in] rows grid rows
   * \param[in] cols grid columns
   * \param[in] is_variable rows·cols flags, cell index = row · cols + col
   * \param[in] neighbourhood 4- or 8-neighbourhood (8, §5.3.1)
   * \throws InvalidParameter if is_variable does not have rows·cols entries
   */
  GridGraph(int rows, int cols, const std::vector<bool>& is_variable, Neighbourhood neighbourhood = Neighbourhood::eight);

  /** \brief Number of variables M. */
  int
  size() const
  {
    return static_cast<int>(cells_.size());
  }
  /** \brief The grid cell of variable i. */
  int
  cell(int i) const
  {
    return cells_[static_cast<std::size_t>(i)];
  }
  /** \brief The variable of a grid cell, or -1. */
  int
  variableOf(int cell) const
  {
    return variable_of_cell_[static_cast<std::size_t>(cell)];
  }
  /** \brief Neighbour variables of variable i: [begin, end) into neighbourArray(). */
  int
  neighbourBegin(int i) const
  {
    return offsets_[static_cast<std::size_t>(i)];
  }
  int
  neighbourEnd(int i) const
  {
    return offsets_[static_cast<std::size_t>(i) + 1];
  }
  /** \brief Number of neighbours |N_i|. */
  int
  degree(int i) const
  {
    return neighbourEnd(i) - neighbourBegin(i);
  }
  /** \brief Neighbour variable of arc a (arcs are directed: i → neighbour). */
  int
  target(int arc) const
  {
    return targets_[static_cast<std::size_t>(arc)];
  }
  /** \brief The arc in the opposite direction of arc a. */
  int
  reverse(int arc) const
  {
    return reverse_[static_cast<std::size_t>(arc)];
  }
  /** \brief Number of directed arcs (twice the number of edges). */
  int
  arcCount() const
  {
    return static_cast<int>(targets_.size());
  }

private:
  std::vector<int> cells_;
  std::vector<int> variable_of_cell_;
  std::vector<int> offsets_;
  std::vector<int> targets_;
  std::vector<int> reverse_;
};

/** \brief Label statistics of adjacent cells: p(y_j | y_i) and p(y), for the energy of Eq. 5.2
 * and the recomputed probabilities of Eq. 6.7.
 * \ingroup crf
 */
struct AdjacencyModel {
  /** \brief conditional(a, b) = p(y_j = b | y_i = a); rows sum to 1. */
  Eigen::MatrixXd conditional;
  /** \brief prior(k) = p(y = k); sums to 1. */
  Eigen::VectorXd prior;

  /** \brief Counts adjacent labels over labelled grids (§5.3.2: "simply counting how often
   * terrain patches with label y_j are adjacent to patches with label y_i").
   * \param[in] graphs one graph per grid
   * \param[in] labels the true label per variable of each graph (no_class entries are skipped)
   * \param[in] classes K
   * \param[in] smoothing pseudo-count added to every pair and class (Laplace), > 0 keeps every
   * probability positive, as an MRF needs (Definition 1)
   * \throws InvalidParameter on inconsistent sizes or labels out of range
   */
  static AdjacencyModel
  count(const std::vector<GridGraph>& graphs,
        const std::vector<std::vector<int>>& labels,
        int classes,
        double smoothing = 1.0);

  /** \brief Throws InvalidParameter unless both are K-sized, positive and normalized. */
  void
  validate(int classes) const;
};

/** \brief Per-class Gaussians of the features, the unary model of the MRF baseline (Eq. 2.44). */
struct GaussianClassModel {
  Eigen::MatrixXd means;      ///< K × D
  Eigen::MatrixXd deviations; ///< K × D, each > 0

  /** \brief Fits mean and deviation per class and feature (deviations floored at min_deviation).
   * \throws InvalidParameter if a class has no sample or sizes disagree */
  static GaussianClassModel
  fit(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes, double min_deviation = 1e-6);

  /** \brief E1^MRF(k, x) of Eq. 2.44. */
  double
  energy(int k, const Eigen::Ref<const Eigen::RowVectorXd>& x) const;
};

/** \brief The energy of a label configuration on a grid graph: a unary table plus a K × K table
 * per directed arc, E(y) = Σ_i U(i, y_i) + Σ_{arcs i→j} P_ij(y_i, y_j).
 * \details Every energy of the dissertation takes this form, so that one inference code serves
 * all of them and a cell's energy change is computed from its neighbourhood only:
 * - CRF with Eq. 5.1: U = −λ log p(y|x) (Eq. 2.45), P_ij(a, b) = ½ 1{a≠b} exp(−β ‖x_i − x_j‖²)
 *   (each edge is two arcs, so the total counts it once);
 * - CRF with Eq. 5.2: U as above, P_ij(a, b) = −β/|N_i| log(p(b|x_j) p(b|a) / p(b));
 * - MRF baseline: U = Eq. 2.44, P_ij(a, b) = ½ β ψ(a, b) with ψ = −1 for a = b, +1 otherwise
 *   (Eq. 2.49).
 * localEnergy() is every term that depends on y_i — the Gibbs sampler's conditional (Eq. 2.47).
 * For the symmetric energies it equals Eq. 2.51/2.52; for Eq. 5.2 it also holds the neighbours'
 * terms about y_i, so that the sampler minimizes the same total energy it reports.
 * \ingroup crf
 */
class GridCrf {
public:
  /** \brief Eq. 2.45 + Eq. 5.1.
   * \param[in] probabilities M × K cell-wise p(y|x) (rows sum to 1), clamped below at 1e-6
   * \param[in] appearance M × D appearance vectors (mean RGB by default, §5.3.2)
   * \throws InvalidParameter for λ <= 0, β < 0 or mismatched sizes */
  static GridCrf
  contrast(const GridGraph& graph, const Eigen::MatrixXd& probabilities, const Eigen::MatrixXd& appearance,
           double lambda, double beta);

  /** \brief Eq. 2.45 + Eq. 5.2/5.3 with the adjacency statistics. */
  static GridCrf
  adjacency(const GridGraph& graph, const Eigen::MatrixXd& probabilities, const AdjacencyModel& model,
            double lambda, double beta);

  /** \brief The MRF baseline: Eq. 2.44 + Eq. 2.49. \param[in] features M × D */
  static GridCrf
  potts(const GridGraph& graph, const Eigen::MatrixXd& features, const GaussianClassModel& model, double beta);

  /** \brief The graph. */
  const GridGraph&
  graph() const
  {
    return graph_;
  }
  /** \brief Number of classes K. */
  int
  classes() const
  {
    return classes_;
  }
  /** \brief U(i, k). */
  double
  unary(int i, int k) const
  {
    return unary_(i, k);
  }
  /** \brief E(y). */
  double
  totalEnergy(const std::vector<int>& labels) const;
  /** \brief All terms of E that depend on y_i, with y_i = k and the other labels as given. */
  double
  localEnergy(const std::vector<int>& labels, int i, int k) const;

private:
  GridCrf(const GridGraph& graph, int classes);
  double&
  arcTable(int arc, int a, int b)
  {
    return arcs_[(static_cast<std::size_t>(arc) * classes_ + a) * classes_ + b];
  }
  double
  arcTable(int arc, int a, int b) const
  {
    return arcs_[(static_cast<std::size_t>(arc) * classes_ + a) * classes_ + b];
  }

  GridGraph graph_;
  int classes_;
  Eigen::MatrixXd unary_;   // M × K
  std::vector<double> arcs_; // arcCount × K × K
};

} // namespace pcl_terrain::crf
