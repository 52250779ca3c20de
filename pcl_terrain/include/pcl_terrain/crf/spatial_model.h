// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/crf/parameter_search.h>
#include <pcl_terrain/features/lidar_cell_features.h>

#include <array>
#include <string>
#include <vector>

namespace pcl_terrain::crf {

/** \brief What a cell's appearance vector of Eq. 5.1 is made of. */
enum class Appearance {
  lidar,   ///< (I_mean, I_median, h_max) of Eq. 4.4, for grids without a camera
  mean_rgb ///< the mean colour of the cell's camera patch (§5.3.2); only cells the camera sees are variables
};

/** \brief Columns of (I_mean, I_median, h_max) among the LiDAR features (lidar_feature_names):
 * the appearance of Appearance::lidar. */
inline constexpr std::array<int, 3> lidar_appearance_columns{
    lidarFeatureColumn("i_mean"), lidarFeatureColumn("i_median"), lidarFeatureColumn("h_max")};
static_assert(lidar_appearance_columns[0] >= 0 && lidar_appearance_columns[1] >= 0 && lidar_appearance_columns[2] >= 0,
              "the LiDAR appearance names a feature that lidar_feature_names lacks");

/** \brief Appearance::mean_rgb takes the mean colour scaled to [0, 1] (from 0–255), so that the
 * squared distances of Eq. 5.1 are of order 0.01–1 and β ranges as for the LiDAR appearance. */
inline constexpr double mean_rgb_appearance_scale = 1.0 / 255.0;

/** \brief `lidar` or `mean_rgb`. */
const char*
appearanceName(Appearance appearance);

/** \brief Parses appearanceName(). \throws InvalidParameter for another name */
Appearance
appearanceFromName(const std::string& name);

/** \brief Everything the spatial classification of a trained model needs besides the forest:
 * the pairwise energy, λ and β, the adjacency statistics, the neighbourhood and the annealing
 * schedule (§5.3, §5.4). Model files store it beside the forest (docs/classification.md).
 * \code
 * const auto p = forest.probabilities(cells);                     // M × K, cell-wise
 * const auto result = classifySpatially(model, graph, p.cast<double>(), appearance);
 * // result.inference.labels: y*; result.probabilities: Eq. 6.7, for the map
 * \endcode
 * \ingroup crf
 */
struct SpatialModel {
  PairwiseEnergy energy{PairwiseEnergy::adjacency};   ///< Eq. 5.2 (default) or Eq. 5.1
  Appearance appearance{Appearance::lidar};           ///< appearance vectors of Eq. 5.1
  Neighbourhood neighbourhood{Neighbourhood::eight};  ///< 8 (§5.3.1) or 4
  double lambda{1.0};                                 ///< weight of the unary term, > 0
  double beta{1.0};                                   ///< weight of the pairwise term, >= 0
  AdjacencyModel adjacency;                           ///< p(y_j | y_i), p(y) of the training labels (Eq. 5.2, 6.7)
  AnnealingParameters annealing;                      ///< Alg. 2 schedule (§5.4 defaults)

  /** \brief \throws InvalidParameter for λ <= 0, β < 0, invalid annealing or adjacency
   * statistics that are not K × K and normalized */
  void
  validate(int classes) const;
};

/** \brief One grid's spatial classification. */
struct SpatialClassification {
  std::vector<int> cellwise;         ///< Alg. 1: the most probable class per variable
  InferenceResult inference;         ///< Alg. 2: labels y*, energies and trace
  Eigen::MatrixXd probabilities;     ///< p(y_i | x_i, {y_j}) of Eq. 6.7, M × K, rows sum to 1
};

/** \brief Builds the model's CRF on a grid graph and anneals it.
 * \param[in] probabilities M × K cell-wise p(y|x) of the graph's variables
 * \param[in] appearance M × D appearance vectors (unused by Eq. 5.2; may then be empty)
 * \throws InvalidParameter as SpatialModel::validate() and for mismatched sizes */
SpatialClassification
classifySpatially(const SpatialModel& model,
                  const GridGraph& graph,
                  const Eigen::MatrixXd& probabilities,
                  const Eigen::MatrixXd& appearance);

/** \brief The cells of one terrain grid (or of a tile of it) that take part in learning or
 * evaluation. */
struct CellTile {
  GridGraph graph{0, 0, {}};
  FeatureMatrix features;     ///< M × D classifier features (e.g. the 11 of Eq. 4.4)
  Eigen::MatrixXd appearance; ///< M × A appearance vectors of Eq. 5.1
  std::vector<int> truth;     ///< true class per variable
  std::string group;          ///< the grid it was cut from
};

/** \brief Cuts the grids of a sample set into square tiles of variables.
 * \details Every group of `samples` must be one grid (training::loadTrainingData() without tiles) whose
 * rows are its cells (SampleSet::cells); each grid is cut into tiles of tile_cells × tile_cells
 * cells (0: the whole grid), and a tile with fewer than two variables is dropped.
 * \param[in] grid_rows, grid_cols the grids' shape, as the pipeline config gives it
 * \param[in] appearance Appearance::lidar takes (I_mean, I_median, h_max) from the LiDAR
 * features; Appearance::mean_rgb takes the rows of `rgb` (a mean_rgb sample set of the same inputs)
 * with the same group name and cell, times mean_rgb_appearance_scale, and drops cells without one
 * \throws InvalidParameter for samples without cells, a cell outside the grid, or mean_rgb
 * without `rgb`
 * \ingroup crf
 */
std::vector<CellTile>
tilesFromSamples(const SampleSet& samples,
                 int grid_rows,
                 int grid_cols,
                 int tile_cells,
                 Appearance appearance = Appearance::lidar,
                 const SampleSet* rgb = nullptr,
                 Neighbourhood neighbourhood = Neighbourhood::eight);

/** \brief The cells of the tiles outside `fold` (tile t is in fold t mod folds), stacked: the
 * training set of that fold. */
void
foldTrainingCells(const std::vector<CellTile>& tiles, int folds, int fold, FeatureMatrix& features, std::vector<int>& labels);

/** \brief For k-fold cross-validation over tiles (tile t in fold t mod k): each tile with the
 * cell probabilities of a forest trained on the other folds' cells.
 * \throws as RandomForest::train() (e.g. a class without training cells in a fold) */
std::vector<LabelledGrid>
heldOutProbabilities(const std::vector<CellTile>& tiles,
                     const ModelSchema& schema,
                     int folds,
                     const RandomForestParameters& forest);

/** \brief The β candidates searched by default: Eq. 5.1 weighs a 0/1 edge indicator, Eq. 5.2 a
 * log-ratio per neighbour, so their scales differ. */
std::vector<double>
defaultBetas(PairwiseEnergy energy);

/** \brief How learnSpatialModel() chooses λ and β. */
struct SpatialLearningOptions {
  int folds{5};                                        ///< cross-validation folds over tiles
  RandomForestParameters forest;                       ///< forests of the held-out probabilities
  std::vector<double> lambdas{0.25, 0.5, 1.0, 2.0};    ///< λ candidates
  std::vector<double> betas;                           ///< β candidates (empty: defaultBetas())
};

/** \brief Learns a model's spatial part (§5.4): held-out forest probabilities by cross-validation
 * over the tiles, λ and β by grid search on them (searchParameters()), and the adjacency
 * statistics counted on all training labels.
 * \param[in] model the energy, appearance, neighbourhood and annealing to use; λ, β and the
 * adjacency statistics are filled in
 * \throws InvalidParameter for fewer tiles than folds; as heldOutProbabilities() */
SpatialModel
learnSpatialModel(const std::vector<CellTile>& tiles,
                  const ModelSchema& schema,
                  SpatialModel model,
                  const SpatialLearningOptions& options = {});

} // namespace pcl_terrain::crf
