// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/mapping/temporal_fusion.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using pcl_terrain::bayesUpdate;
using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::MapObservation;
using pcl_terrain::TemporalFusion;
using pcl_terrain::TemporalFusionParameters;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

Eigen::VectorXf
vec(std::initializer_list<float> values)
{
  Eigen::VectorXf v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const float value : values)
    v[i++] = value;
  return v;
}

const float nan = std::numeric_limits<float>::quiet_NaN();

TEST(BayesUpdate, TwoClassesByHand)
{
  // Uniform prior: p ∝ p_t · p_t−1, so (0.8 · 0.7, 0.2 · 0.3) / 0.62.
  Eigen::VectorXf cell = vec({0.7f, 0.3f});
  bayesUpdate(cell, vec({0.8f, 0.2f}), vec({0.5f, 0.5f}), 0.0f);
  EXPECT_NEAR(cell[0], 0.56f / 0.62f, 1e-6f);
  EXPECT_NEAR(cell[1], 0.06f / 0.62f, 1e-6f);
  // Prior (0.8, 0.2), an uninformative measurement: (1 + 1 · 1 · 4)⁻¹ = 0.2 and (1 + 1/4)⁻¹ = 0.8.
  cell = vec({0.5f, 0.5f});
  bayesUpdate(cell, vec({0.5f, 0.5f}), vec({0.8f, 0.2f}), 0.0f);
  EXPECT_NEAR(cell[0], 0.2f, 1e-6f);
  EXPECT_NEAR(cell[1], 0.8f, 1e-6f);
}

TEST(BayesUpdate, FiveClassesByHand)
{
  // Eq. 6.4 with p(y) = 0.2 (odds 1/4): (1 + o_t · o_t−1 / 4)⁻¹ = 1/1.375, 1/6.25, 1/10,
  // 1/21.25, 1/21.25; their sum 1.0813904 normalizes them (Eq. 6.5–6.6).
  Eigen::VectorXf cell = vec({0.4f, 0.3f, 0.1f, 0.1f, 0.1f});
  bayesUpdate(cell, vec({0.5f, 0.1f, 0.2f, 0.1f, 0.1f}), Eigen::VectorXf::Constant(5, 0.2f), 0.0f);
  const double sum = 1 / 1.375 + 1 / 6.25 + 1 / 10.0 + 2 / 21.25;
  const double expected[5] = {1 / 1.375 / sum, 1 / 6.25 / sum, 1 / 10.0 / sum, 1 / 21.25 / sum, 1 / 21.25 / sum};
  for (int y = 0; y < 5; ++y)
    EXPECT_NEAR(cell[y], expected[y], 1e-6) << y;
  EXPECT_NEAR(cell[0], 0.6725349f, 1e-6f);
}

TEST(BayesUpdate, NoDataStoresTheMeasurement)
{
  Eigen::VectorXf cell = vec({nan, nan, nan});
  bayesUpdate(cell, vec({0.6f, 0.3f, 0.1f}), vec({0.2f, 0.5f, 0.3f}), 0.0f);
  EXPECT_NEAR(cell[0], 0.6f, 1e-6f);
  EXPECT_NEAR(cell[1], 0.3f, 1e-6f);
  EXPECT_NEAR(cell[2], 0.1f, 1e-6f);
}

TEST(BayesUpdate, CertainMeasurementAgainstCertainCellStaysFinite)
{
  Eigen::VectorXf cell = vec({0.0f, 1.0f});
  bayesUpdate(cell, vec({1.0f, 0.0f}), vec({0.5f, 0.5f}), 0.0f);
  EXPECT_TRUE(cell.allFinite());
  EXPECT_NEAR(cell.sum(), 1.0f, 1e-6f);
}

TEST(BayesUpdate, ClampingKeepsEveryClassAboveTheBound)
{
  // K = 2, bound 0.03: 0.99 becomes 0.97 as OctoMap's upper bound.
  Eigen::VectorXf cell = vec({nan, nan});
  bayesUpdate(cell, vec({0.99f, 0.01f}), vec({0.5f, 0.5f}), 0.03f);
  EXPECT_NEAR(cell[0], 0.97f, 1e-6f);
  EXPECT_NEAR(cell[1], 0.03f, 1e-6f);
  // K = 5, bound 0.02: four classes at 0.01 are raised to 0.02, the first keeps 1 − 4 · 0.02.
  Eigen::VectorXf five = Eigen::VectorXf::Constant(5, nan);
  bayesUpdate(five, vec({0.96f, 0.01f, 0.01f, 0.01f, 0.01f}), Eigen::VectorXf::Constant(5, 0.2f), 0.02f);
  EXPECT_NEAR(five[0], 0.92f, 1e-6f);
  EXPECT_NEAR(five[4], 0.02f, 1e-6f);
  // Raising one class can push another below the bound: (0.5, 0.48, 0.02) → 0.03 each raised
  // once, then the rest rescaled to 0.97 · (0.5, 0.48) / 0.98.
  Eigen::VectorXf three = Eigen::VectorXf::Constant(3, nan);
  bayesUpdate(three, vec({0.5f, 0.48f, 0.02f}), Eigen::VectorXf::Constant(3, 1.0f / 3.0f), 0.03f);
  EXPECT_NEAR(three[2], 0.03f, 1e-6f);
  EXPECT_NEAR(three[0], 0.97f * 0.5f / 0.98f, 1e-6f);
}

TEST(BayesUpdate, ClampedMapChangesItsMindSooner)
{
  // Three measurements (0.2, 0.8) after 0.99: odds 99 → 24.75 → 6.19 → 1.55 unclamped (still
  // class 0, p = 0.607), but 97/3 → 8.08 → 2.02 → 0.505 clamped (class 1, p0 = 0.336).
  Eigen::VectorXf free = vec({0.99f, 0.01f}), clamped = vec({0.97f, 0.03f});
  for (int t = 0; t < 3; ++t) {
    bayesUpdate(free, vec({0.2f, 0.8f}), vec({0.5f, 0.5f}), 0.0f);
    bayesUpdate(clamped, vec({0.2f, 0.8f}), vec({0.5f, 0.5f}), 0.03f);
  }
  EXPECT_NEAR(free[0], 1.546875f / 2.546875f, 1e-5f);
  EXPECT_NEAR(clamped[0], (97.0f / 3.0f / 64.0f) / (1.0f + 97.0f / 3.0f / 64.0f), 1e-5f);
  EXPECT_GT(free[0], 0.5f);
  EXPECT_LT(clamped[0], 0.5f);
}

TerrainMap
smallMap(bool objects)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  if (objects)
    parameters.object_class_names = {"tree", "car", "wall"};
  parameters.min_cells_x = parameters.min_cells_y = 10;
  return TerrainMap(parameters, TerrainMap::Position(1.0, 1.0)); // cells of [0, 2)²
}

TEST(TemporalFusion, UpdateCountsAndStampsObservedCells)
{
  TerrainMap map = smallMap(false);
  const TemporalFusion fusion({}, 2);
  MapObservation seen;
  seen.cells = {3, 17};
  seen.probabilities.resize(2, 2);
  seen.probabilities << 0.7f, 0.4f, 0.3f, 0.6f;
  fusion.update(map, seen, 1.5);
  seen.probabilities.col(0) << 0.8f, 0.2f;
  fusion.update(map, seen, 2.0);
  EXPECT_NEAR(map.classProbabilities()(0, 3), 0.56f / 0.62f, 1e-6f);
  EXPECT_EQ(map.observations()[3], 2u);
  EXPECT_EQ(map.stamps()[17], 2.0);
  EXPECT_EQ(map.mostProbableClass(17), 1);
  EXPECT_EQ(map.observations()[4], 0u);
  EXPECT_TRUE(std::isnan(map.classProbabilities()(0, 4)));
}

TEST(TemporalFusion, ObjectFootprintUpdatesCellsWhoseCentreIsInside)
{
  TerrainMap map = smallMap(true);
  const TemporalFusion fusion({}, 2, 3);
  // A square of [0.3, 0.7]² holds the centres 0.5 ± 0.1 (0.4, 0.6) of 2 × 2 cells.
  const pcl_terrain::Polygon2f footprint{{0.3f, 0.3f}, {0.7f, 0.3f}, {0.7f, 0.7f}, {0.3f, 0.7f}};
  fusion.updateObjects(map, footprint, vec({0.2f, 0.5f, 0.3f}), 4.0);
  fusion.updateObjects(map, footprint, vec({0.2f, 0.5f, 0.3f}), 5.0);
  int updated = 0;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (!std::isnan(map.objectProbabilities()(0, it.linearIndex()))) {
      ++updated;
      const TerrainMap::Position centre = map.position(*it);
      EXPECT_GT(centre.minCoeff(), 0.3);
      EXPECT_LT(centre.maxCoeff(), 0.7);
      // Twice (0.2, 0.5, 0.3) with a uniform prior: odds of y are (1 − p)²/p² · 1/2.
      const float expected[3] = {1.0f / (1.0f + 16.0f / 2.0f), 1.0f / (1.0f + 1.0f / 2.0f), 1.0f / (1.0f + (49.0f / 9.0f) / 2.0f)};
      const float sum = expected[0] + expected[1] + expected[2];
      EXPECT_NEAR(map.objectProbabilities()(1, it.linearIndex()), expected[1] / sum, 1e-6f);
      EXPECT_EQ(map.stamps()[it.linearIndex()], 5.0);
      EXPECT_EQ(map.observations()[it.linearIndex()], 0u);
    }
  EXPECT_EQ(updated, 4);
}

TEST(TemporalFusion, BadInputsThrowNamingWhatIsWrong)
{
  TerrainMap map = smallMap(false);
  const TemporalFusion fusion({}, 2, 3);
  const pcl_terrain::Polygon2f square{{0.3f, 0.3f}, {0.7f, 0.3f}, {0.7f, 0.7f}, {0.3f, 0.7f}};
  EXPECT_NE(errorMessage<InvalidInput>([&] { fusion.updateObjects(map, square, vec({0.2f, 0.5f, 0.3f}), 0.0); })
                .find("the map has 0 object classes; expected 3"),
            std::string::npos);
  TerrainMap with_objects = smallMap(true);
  EXPECT_NE(errorMessage<InvalidInput>([&] { fusion.updateObjects(with_objects, {{0, 0}, {1, 1}}, vec({0.2f, 0.5f, 0.3f}), 0.0); })
                .find("footprint has 2 vertices"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { fusion.updateObjects(with_objects, square, vec({0.2f, 0.5f}), 0.0); })
                .find("expected 3 values >= 0 summing to 1"),
            std::string::npos);
  MapObservation outside;
  outside.cells = {100};
  outside.probabilities = Eigen::MatrixXf::Constant(2, 1, 0.5f);
  EXPECT_NE(errorMessage<InvalidInput>([&] { fusion.update(map, outside, 0.0); }).find("observation cell 100 lies outside the map of 100 cells"),
            std::string::npos);
  const TemporalFusion three({}, 3);
  EXPECT_NE(errorMessage<InvalidInput>([&] { three.update(map, MapObservation{}, 0.0); }).find("the map has 2 classes; expected 3"),
            std::string::npos);
}

TEST(TemporalFusion, InvalidParametersThrow)
{
  TemporalFusionParameters parameters;
  parameters.class_priors = {0.5f, 0.3f, 0.2f};
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TemporalFusion(parameters, 2); }).find("class_priors size = 3; expected in [2, 2]"),
            std::string::npos);
  parameters.class_priors = {0.6f, 0.6f};
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TemporalFusion(parameters, 2); }).find("class_priors sum = 1.2; expected in"),
            std::string::npos);
  parameters.class_priors = {1.0f, 0.0f};
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TemporalFusion(parameters, 2); }).find("class_priors[0] = 1; expected in"),
            std::string::npos);
  parameters.class_priors.clear();
  parameters.min_probability = 0.5f;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TemporalFusion(parameters, 2); }).find("min_probability = 0.5; expected in [0, 1/K = 0.5)"),
            std::string::npos);
  EXPECT_EQ(TemporalFusion({}, 4).classPriors(), Eigen::VectorXf::Constant(4, 0.25f));
}

} // namespace
