// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/grid_crf.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::crf {

namespace {

constexpr double min_probability = 1e-6;

void
requireRows(const char* where, const char* what, Eigen::Index rows, int variables)
{
  if (rows != variables)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << what << " has " << rows << " rows for "
                                            << variables << " variables");
}

} // namespace

GridGraph::GridGraph(int rows, int cols, const std::vector<bool>& is_variable, Neighbourhood neighbourhood)
: variable_of_cell_(is_variable.size(), -1)
{
  if (rows < 0 || cols < 0 || is_variable.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::crf::GridGraph] " << is_variable.size() << " flags for a "
                                                                        << rows << " x " << cols << " grid");
  for (int c = 0; c < rows * cols; ++c)
    if (is_variable[static_cast<std::size_t>(c)]) {
      variable_of_cell_[static_cast<std::size_t>(c)] = static_cast<int>(cells_.size());
      cells_.push_back(c);
    }
  offsets_.push_back(0);
  for (const int c : cells_) {
    const int row = c / cols, col = c % cols;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const bool diagonal = dr != 0 && dc != 0;
        if ((dr == 0 && dc == 0) || (diagonal && neighbourhood == Neighbourhood::four))
          continue;
        const int r = row + dr, k = col + dc;
        if (r < 0 || r >= rows || k < 0 || k >= cols)
          continue;
        const int j = variable_of_cell_[static_cast<std::size_t>(r * cols + k)];
        if (j >= 0)
          targets_.push_back(j);
      }
    offsets_.push_back(static_cast<int>(targets_.size()));
  }
  // The reverse of arc i → j is j's arc back to i.
  reverse_.resize(targets_.size());
  for (int i = 0; i < size(); ++i)
    for (int a = neighbourBegin(i); a < neighbourEnd(i); ++a) {
      const int j = targets_[static_cast<std::size_t>(a)];
      for (int b = neighbourBegin(j); b < neighbourEnd(j); ++b)
        if (targets_[static_cast<std::size_t>(b)] == i)
          reverse_[static_cast<std::size_t>(a)] = b;
    }
}

AdjacencyModel
AdjacencyModel::count(const std::vector<GridGraph>& graphs,
                      const std::vector<std::vector<int>>& labels,
                      int classes,
                      double smoothing)
{
  constexpr const char* where = "pcl_terrain::crf::AdjacencyModel::count";
  check::atLeast(where, "classes", classes, 1);
  check::greater(where, "smoothing", smoothing, 0.0);
  if (graphs.size() != labels.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << graphs.size() << " graphs but " << labels.size()
                                            << " label sets");
  Eigen::MatrixXd pairs = Eigen::MatrixXd::Constant(classes, classes, smoothing);
  Eigen::VectorXd singles = Eigen::VectorXd::Constant(classes, smoothing);
  for (std::size_t g = 0; g < graphs.size(); ++g) {
    const GridGraph& graph = graphs[g];
    const std::vector<int>& y = labels[g];
    if (y.size() != static_cast<std::size_t>(graph.size()))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] grid " << g << " has " << y.size() << " labels for "
                                              << graph.size() << " variables");
    for (int i = 0; i < graph.size(); ++i) {
      const int a = y[static_cast<std::size_t>(i)];
      if (a == no_class)
        continue;
      if (a < 0 || a >= classes)
        PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] grid " << g << " variable " << i << " has label " << a
                                                << "; expected in [0, " << classes << ")");
      singles(a) += 1.0;
      for (int arc = graph.neighbourBegin(i); arc < graph.neighbourEnd(i); ++arc) {
        const int b = y[static_cast<std::size_t>(graph.target(arc))];
        if (b >= 0 && b < classes)
          pairs(a, b) += 1.0;
      }
    }
  }
  AdjacencyModel model;
  model.conditional = pairs.array().colwise() / pairs.rowwise().sum().array();
  model.prior = singles / singles.sum();
  return model;
}

void
AdjacencyModel::validate(int classes) const
{
  constexpr const char* where = "pcl_terrain::crf::AdjacencyModel";
  if (conditional.rows() != classes || conditional.cols() != classes || prior.size() != classes)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] tables are " << conditional.rows() << " x "
                                            << conditional.cols() << " and " << prior.size() << " for " << classes
                                            << " classes");
  if (!(conditional.minCoeff() > 0.0) || !(prior.minCoeff() > 0.0))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] probabilities must be > 0 (use smoothing)");
  if ((conditional.rowwise().sum().array() - 1.0).abs().maxCoeff() > 1e-6 || std::abs(prior.sum() - 1.0) > 1e-6)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] rows of p(y_j | y_i) and p(y) must sum to 1");
}

GaussianClassModel
GaussianClassModel::fit(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes, double min_deviation)
{
  constexpr const char* where = "pcl_terrain::crf::GaussianClassModel::fit";
  check::atLeast(where, "classes", classes, 1);
  if (labels.size() != static_cast<std::size_t>(features.rows()))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << labels.size() << " labels for " << features.rows()
                                            << " feature rows");
  GaussianClassModel model;
  const Eigen::Index d = features.cols();
  model.means = Eigen::MatrixXd::Zero(classes, d);
  model.deviations = Eigen::MatrixXd::Zero(classes, d);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(classes);
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    const int k = labels[static_cast<std::size_t>(r)];
    if (k < 0 || k >= classes)
      continue;
    counts(k) += 1.0;
    model.means.row(k) += features.row(r);
    model.deviations.row(k) += features.row(r).cwiseAbs2();
  }
  for (int k = 0; k < classes; ++k) {
    if (counts(k) == 0.0)
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] class " << k << " has no training sample");
    model.means.row(k) /= counts(k);
    const Eigen::RowVectorXd variance = model.deviations.row(k) / counts(k) - model.means.row(k).cwiseAbs2();
    model.deviations.row(k) = variance.cwiseMax(0.0).cwiseSqrt().cwiseMax(min_deviation);
  }
  return model;
}

double
GaussianClassModel::energy(int k, const Eigen::Ref<const Eigen::RowVectorXd>& x) const
{
  const Eigen::ArrayXd difference = (x - means.row(k)).transpose().array();
  const Eigen::ArrayXd sigma = deviations.row(k).transpose().array();
  return (difference.square() / (2.0 * sigma.square()) + (std::sqrt(2.0 * M_PI) * sigma).log()).sum();
}

GridCrf::GridCrf(const GridGraph& graph, int classes)
: graph_(graph), classes_(classes), unary_(graph.size(), classes),
  arcs_(static_cast<std::size_t>(graph.arcCount()) * classes * classes, 0.0)
{}

namespace {
Eigen::MatrixXd
unaryFromProbabilities(const char* where, const GridGraph& graph, const Eigen::MatrixXd& probabilities, double lambda)
{
  check::greater(where, "lambda", lambda, 0.0);
  requireRows(where, "probabilities", probabilities.rows(), graph.size());
  check::atLeast(where, "classes", static_cast<int>(probabilities.cols()), 1);
  return -lambda * probabilities.array().max(min_probability).log().matrix();
}
} // namespace

GridCrf
GridCrf::contrast(const GridGraph& graph, const Eigen::MatrixXd& probabilities, const Eigen::MatrixXd& appearance,
                  double lambda, double beta)
{
  constexpr const char* where = "pcl_terrain::crf::GridCrf::contrast";
  GridCrf crf(graph, static_cast<int>(probabilities.cols()));
  crf.unary_ = unaryFromProbabilities(where, graph, probabilities, lambda);
  check::atLeast(where, "beta", beta, 0.0);
  requireRows(where, "appearance", appearance.rows(), graph.size());
  for (int i = 0; i < graph.size(); ++i)
    for (int arc = graph.neighbourBegin(i); arc < graph.neighbourEnd(i); ++arc) {
      const double weight = 0.5 * std::exp(-beta * (appearance.row(i) - appearance.row(graph.target(arc))).squaredNorm());
      for (int a = 0; a < crf.classes_; ++a)
        for (int b = 0; b < crf.classes_; ++b)
          crf.arcTable(arc, a, b) = a != b ? weight : 0.0;
    }
  return crf;
}

GridCrf
GridCrf::adjacency(const GridGraph& graph, const Eigen::MatrixXd& probabilities, const AdjacencyModel& model,
                   double lambda, double beta)
{
  constexpr const char* where = "pcl_terrain::crf::GridCrf::adjacency";
  GridCrf crf(graph, static_cast<int>(probabilities.cols()));
  crf.unary_ = unaryFromProbabilities(where, graph, probabilities, lambda);
  check::atLeast(where, "beta", beta, 0.0);
  model.validate(crf.classes_);
  for (int i = 0; i < graph.size(); ++i) {
    const double weight = beta / std::max(graph.degree(i), 1);
    for (int arc = graph.neighbourBegin(i); arc < graph.neighbourEnd(i); ++arc) {
      const int j = graph.target(arc);
      for (int a = 0; a < crf.classes_; ++a)
        for (int b = 0; b < crf.classes_; ++b) {
          // Eq. 5.3: p(y_j | x_j, y_i) = p(y_j | x_j) p(y_j | y_i) / p(y_j).
          const double p = std::max(probabilities(j, b), min_probability) * model.conditional(a, b) / model.prior(b);
          crf.arcTable(arc, a, b) = -weight * std::log(std::max(p, min_probability));
        }
    }
  }
  return crf;
}

GridCrf
GridCrf::potts(const GridGraph& graph, const Eigen::MatrixXd& features, const GaussianClassModel& model, double beta)
{
  constexpr const char* where = "pcl_terrain::crf::GridCrf::potts";
  check::atLeast(where, "beta", beta, 0.0);
  requireRows(where, "features", features.rows(), graph.size());
  if (model.means.cols() != features.cols())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the Gaussian model has " << model.means.cols()
                                            << " features, the cells " << features.cols());
  GridCrf crf(graph, static_cast<int>(model.means.rows()));
  for (int i = 0; i < graph.size(); ++i)
    for (int k = 0; k < crf.classes_; ++k)
      crf.unary_(i, k) = model.energy(k, features.row(i));
  for (int arc = 0; arc < graph.arcCount(); ++arc)
    for (int a = 0; a < crf.classes_; ++a)
      for (int b = 0; b < crf.classes_; ++b)
        crf.arcTable(arc, a, b) = 0.5 * beta * (a == b ? -1.0 : 1.0);
  return crf;
}

double
GridCrf::totalEnergy(const std::vector<int>& labels) const
{
  double energy = 0.0;
  for (int i = 0; i < graph_.size(); ++i) {
    const int a = labels[static_cast<std::size_t>(i)];
    energy += unary_(i, a);
    for (int arc = graph_.neighbourBegin(i); arc < graph_.neighbourEnd(i); ++arc)
      energy += arcTable(arc, a, labels[static_cast<std::size_t>(graph_.target(arc))]);
  }
  return energy;
}

double
GridCrf::localEnergy(const std::vector<int>& labels, int i, int k) const
{
  double energy = unary_(i, k);
  for (int arc = graph_.neighbourBegin(i); arc < graph_.neighbourEnd(i); ++arc) {
    const int b = labels[static_cast<std::size_t>(graph_.target(arc))];
    energy += arcTable(arc, k, b) + arcTable(graph_.reverse(arc), b, k);
  }
  return energy;
}

} // namespace pcl_terrain::crf
