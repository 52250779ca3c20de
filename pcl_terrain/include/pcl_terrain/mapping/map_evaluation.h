// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

namespace pcl_terrain {

/** \brief Ground truth of map cells from labelled points registered by their poses: each cell's
 * truth is the majority class of the labelled points that fell into it (§6.7 scores maps against
 * labelled ground truth; this is the truth of a SemanticKITTI-style sequence).
 * \details The cells are those of a TerrainMap whose origin was `anchor` at some time: growth moves
 * a map's origin by whole cells only, so the votes stay aligned with the map however it grew.
 * Points labelled no_class are not counted; ties go to the lower class index.
 * \code
 * pcl_terrain::PointLabelTruth truth(map.classCount(), map.resolution(), map.origin());
 * truth.add(points_xy_in_map, point_labels);   // every labelled frame
 * const ConfusionMatrix confusion = scoreTerrainMap(map, [&](const auto& centre) { return truth.classAt(centre); });
 * \endcode
 * \note Not thread-safe for add().
 * \ingroup mapping
 */
class PointLabelTruth {
public:
  /** \brief \throws InvalidParameter for classes < 1, a resolution ≤ 0 or a non-finite anchor */
  PointLabelTruth(int classes, double resolution, const TerrainMap::Position& anchor);

  /** \brief Counts labelled points.
   * \param[in] positions 2 × N map-frame x, y, metres; non-finite columns are skipped
   * \param[in] labels N class indices in [0, classes) or no_class
   * \throws InvalidInput for a label count other than N or a label out of range */
  void
  add(const Eigen::Ref<const Eigen::Matrix2Xd>& positions, const std::vector<int>& labels);

  /** \brief The majority class of the cell containing `position`, or no_class without votes. */
  int
  classAt(const TerrainMap::Position& position) const;

  /** \brief Number of cells with at least one vote. */
  std::size_t
  cellCount() const noexcept
  {
    return votes_.size();
  }

private:
  std::int64_t
  keyOf(const TerrainMap::Position& position) const;

  int classes_;
  double resolution_;
  TerrainMap::Position anchor_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> votes_;
};

/** \brief The confusion of a map's most probable classes against a truth, over the map cells
 * with a class whose truth is known (the rate of §4.6 is its classificationRate()).
 * \param[in] map the map
 * \param[in] true_class the true class (the map's class index) at a cell centre, no_class: unknown
 * \ingroup mapping
 */
ConfusionMatrix
scoreTerrainMap(const TerrainMap& map, const std::function<int(const TerrainMap::Position&)>& true_class);

/** \brief How well a map's elevation layer (§6.4) matches the true elevation.
 * \ingroup mapping
 */
struct ElevationScore {
  /** \brief Root mean square of h − h_true over the cells with both, metres; NaN for none. */
  double rmse_m{std::numeric_limits<double>::quiet_NaN()};
  int height_cells{0};      ///< cells with a mapped and a true height
  int true_obstacles{0};    ///< of them, h_true > τ
  int mapped_obstacles{0};  ///< of them, h > τ
  int correct_obstacles{0}; ///< both
  /** \brief correct / mapped obstacles; NaN when none is mapped. */
  double obstacle_precision{std::numeric_limits<double>::quiet_NaN()};
  /** \brief correct / true obstacles; NaN when there is none. */
  double obstacle_recall{std::numeric_limits<double>::quiet_NaN()};
};

/** \brief Scores a map's heights against the true elevation: RMSE over the cells with a height
 * and a known truth, and precision / recall of the obstacle cells (h > τ, Eq. 6.9) against the
 * true obstacles (h_true > τ) on the same cells.
 * \param[in] map the map
 * \param[in] true_height the true height at a cell centre above the ground, metres; NaN: unknown
 * \param[in] obstacle_height τ, metres
 * \throws InvalidParameter for a τ that is negative or not finite
 * \ingroup mapping
 */
ElevationScore
scoreElevation(const TerrainMap& map,
               const std::function<float(const TerrainMap::Position&)>& true_height,
               float obstacle_height);

} // namespace pcl_terrain
