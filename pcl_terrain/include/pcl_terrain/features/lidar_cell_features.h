// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>

#include <pcl/pcl_base.h>

#include <Eigen/Core>

#include <array>
#include <string_view>
#include <vector>

namespace pcl_terrain {

/** \brief Number of LiDAR features per cell, x_scan of Eq. 4.4. */
inline constexpr int lidar_feature_count = 11;

/** \brief Column names of the LiDAR features, in the order of Eq. 4.4. */
inline constexpr std::array<const char*, lidar_feature_count> lidar_feature_names{
    "h_max", "h_sigma", "i_min", "i_max", "i_range", "i_mean",
    "i_median", "i_sigma", "distance", "incidence_angle", "n_points"};

/** \brief Feature-set name of the 11 LiDAR cell features (ModelSchema::feature_set of a LiDAR model). */
inline constexpr const char* lidar_feature_set = "lidar";

/** \brief Column of the LiDAR feature called `name` (lidar_feature_names), -1 if there is none.
 * \details constexpr, so that column constants follow the names instead of repeating indices. */
constexpr int
lidarFeatureColumn(std::string_view name)
{
  for (int column = 0; column < lidar_feature_count; ++column)
    if (name == lidar_feature_names[static_cast<std::size_t>(column)])
      return column;
  return -1;
}

/** \brief Incidence cosines below this count as this in normalizedIntensity(): a return at
 * grazing incidence (cos θ → 0) would otherwise be multiplied without bound. */
inline constexpr float min_normalized_incidence_cosine = 0.1f;

/** \brief An intensity with the falloff of the LiDAR equation for an extended Lambertian surface,
 * I ∝ ρ cos θ / r², divided out: I · r² / max(cos θ, min_normalized_incidence_cosine).
 * \details Beyond the dissertation, which takes the raw intensity and lets the forest combine it
 * with d and α (Eq. 4.4): the FX6's and the HDL-64's returns fall with both range and incidence, so
 * the same asphalt looks darker far away. The result is in intensity units · m² (reference range
 * 1 m); only ratios between cells matter to the forest.
 * \param[in] intensity the return's intensity
 * \param[in] range_m distance from the sensor origin, metres
 * \param[in] cos_incidence cosine of the angle between the beam and the ground normal, in [0, 1]
 * \ingroup features
 */
constexpr float
normalizedIntensity(float intensity, float range_m, float cos_incidence)
{
  return intensity * range_m * range_m /
         (cos_incidence > min_normalized_incidence_cosine ? cos_incidence : min_normalized_incidence_cosine);
}

/** \brief The LiDAR features of the non-empty cells of one grid. */
struct LidarCellFeatures {
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, lidar_feature_count, Eigen::RowMajor>;
  /** \brief Linear indices of the non-empty cells, ascending. */
  std::vector<int> cells;
  /** \brief One row per entry of cells, columns as lidar_feature_names. */
  Matrix values;
  /** \brief Whether the intensity columns are of normalizedIntensity() (feature sets `*_normalized`)
   * rather than of the raw intensities. */
  bool normalized_intensity{false};
};

/** \brief Computes the 11 LiDAR features of Eq. 4.4 for every non-empty cell of a terrain grid
 * (§4.3.3).
 * \details Height features: h_max (maximum height above ground), h_σ. Intensity features: I_min,
 * I_max, I_r = I_max − I_min, I_μ, I_m (median; the mean of the two middle values for an even
 * count), I_σ. Cell features: d, the distance of the cell centre (on the ground) to the laser
 * origin in metres; α, the angle of incidence between the ground plane and the vector from the
 * cell centre to the laser origin, in radians; N, the number of points. Standard deviations are
 * population deviations (divided by N), so a one-point cell has h_σ = I_σ = 0.
 *
 * Classification uses only TerrainGrid::isClassifiable() cells; the others are computed too so
 * that batch tools can write and inspect them.
 * \code
 * pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI> extractor;
 * extractor.setInputCloud(filtered);   // the cloud the grid was built from
 * extractor.setTerrainGrid(grid);
 * pcl_terrain::LidarCellFeatures features;
 * extractor.compute(features);
 * \endcode
 * \note The grid is held by reference: it must outlive compute().
 * \ingroup features
 */
template <typename PointT>
class LidarFeatureExtractor : public pcl::PCLBase<PointT> {
public:
  using Ptr = pcl::shared_ptr<LidarFeatureExtractor<PointT>>;
  using ConstPtr = pcl::shared_ptr<const LidarFeatureExtractor<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief Sets the grid whose cells are described (built from the input cloud). */
  void
  setTerrainGrid(const TerrainGrid& grid)
  {
    grid_ = &grid;
  }

  /** \brief Whether the intensity features are computed on normalizedIntensity() of each point
   * (range from the sensor origin, incidence against the grid's ground normal) instead of the raw
   * intensity; default false, the dissertation's features (feature set `lidar_normalized`). */
  void
  setIntensityNormalization(bool normalize)
  {
    normalize_intensity_ = normalize;
  }
  /** \brief See setIntensityNormalization(). */
  bool
  getIntensityNormalization() const
  {
    return normalize_intensity_;
  }

  /** \brief Computes the features. \param[out] features fully overwritten
   * \throws InvalidParameter without input cloud or grid
   * \throws InvalidInput if the grid was built from a cloud of another size than the input
   * cloud, or refers to points the input cloud does not have
   */
  void
  compute(LidarCellFeatures& features);

private:
  const TerrainGrid* grid_{nullptr};
  bool normalize_intensity_{false};
  std::vector<float> intensities_; // scratch for the median
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/features/impl/lidar_cell_features.hpp>
#endif
