// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/localization/particle_weighting.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::LocalizationObservation;
using pcl_terrain::MeasurementWeights;
using pcl_terrain::ParticleWeighting;
using pcl_terrain::ParticleWeightingParameters;
using pcl_terrain::Pose2d;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

const float float_nan = std::numeric_limits<float>::quiet_NaN();

/** 3 × 3 cells of 1 m from (0, 0), classes (asphalt, grass). p(asphalt) by row iy:
 *   iy = 2: 0.6 0.3 0.5       heights: 0.2 0.1 0
 *   iy = 1: 0.7  -  0.2                0    -  0.5
 *   iy = 0: 0.9 0.8 0.1                0    0  0
 * ("-": no data). Occupied (h > τ = 0.15): (0, 2) and (2, 1). */
TerrainMap
handMap(bool with_objects = false)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.resolution = 1.0;
  parameters.class_names = {"asphalt", "grass"};
  if (with_objects)
    parameters.object_class_names = {"bench", "car"};
  TerrainMap map(parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(3, 3));
  const float asphalt[9] = {0.9f, 0.8f, 0.1f, 0.7f, float_nan, 0.2f, 0.6f, 0.3f, 0.5f};
  const float heights[9] = {0.0f, 0.0f, 0.0f, 0.0f, float_nan, 0.5f, 0.2f, 0.1f, 0.0f};
  for (int cell = 0; cell < 9; ++cell) {
    map.classProbabilities()(0, cell) = asphalt[cell];
    map.classProbabilities()(1, cell) = 1.0f - asphalt[cell];
    map.heights()[cell] = heights[cell];
  }
  if (with_objects) {
    map.objectProbabilities()(0, 0) = 0.7f; // cell (0, 0): bench 0.7, car 0.3; the rest no data
    map.objectProbabilities()(1, 0) = 0.3f;
  }
  return map;
}

/** Terrain cells (0.5, 0.5) asphalt, (1.5, 0.5) grass, (0.5, 1.5) asphalt; occupied (2.5, 1.5)
 * and (1.5, 2.5); robot frame. */
LocalizationObservation
handObservation()
{
  LocalizationObservation observation;
  observation.terrain_cells.resize(2, 3);
  observation.terrain_cells << 0.5f, 1.5f, 0.5f, 0.5f, 0.5f, 1.5f;
  observation.terrain_labels = {0, 1, 0};
  observation.occupied_cells.resize(2, 2);
  observation.occupied_cells << 2.5f, 1.5f, 1.5f, 2.5f;
  return observation;
}

TEST(ParticleWeighting, Equations68To610ByHandAtTheOrigin)
{
  ParticleWeighting weighting(handMap());
  weighting.setObservation(handObservation());
  const MeasurementWeights w = weighting.weigh(Pose2d(0.0, 0.0, 0.0));
  // Eq. 6.8: cells (0,0), (1,0), (0,1) → (0.9 + (1 − 0.8) + 0.7) / 3 = 0.6.
  EXPECT_NEAR(w.terrain, 0.6, 1e-6);
  // Eq. 6.9–6.10: (2,1) has h = 0.5 > τ → 1, (1,2) has 0.1 → 0; w_h = 1/2.
  EXPECT_NEAR(w.height, 0.5, 1e-6);
  EXPECT_NEAR(w.combined, 0.5 * 0.6 + 0.5 * 0.5, 1e-6);
}

TEST(ParticleWeighting, RotatedParticleReadsOtherCells)
{
  ParticleWeighting weighting(handMap());
  weighting.setObservation(handObservation());
  // At (3, 0) facing +y, (u, v) lands on (3 − v, u): terrain cells (2,0), (2,1), (1,0) →
  // (0.1 + (1 − 0.2) + 0.8) / 3; occupied cells (1,2) h = 0.1 and (0,1) h = 0 → w_h = 0.
  const MeasurementWeights w = weighting.weigh(Pose2d(3.0, 0.0, M_PI / 2.0));
  EXPECT_NEAR(w.terrain, 1.7 / 3.0, 1e-6);
  EXPECT_NEAR(w.height, 0.0, 1e-12);
  EXPECT_NEAR(w.combined, 0.5 * 1.7 / 3.0, 1e-6);
}

TEST(ParticleWeighting, UnknownAndOffMapCellsCountAsUniform)
{
  ParticleWeighting weighting(handMap());
  weighting.setObservation(handObservation());
  // At (1, 0): (1,0) asphalt 0.8, (2,0) grass 0.9, (1,1) no data → 1/K = 0.5; occupied cells
  // (3.5, 1.5) off the map and (2,2) h = 0 → w_h = 0.
  const MeasurementWeights shifted = weighting.weigh(Pose2d(1.0, 0.0, 0.0));
  EXPECT_NEAR(shifted.terrain, 2.2 / 3.0, 1e-6);
  EXPECT_NEAR(shifted.height, 0.0, 1e-12);
  // Far off the map every terrain cell reads 1/K.
  const MeasurementWeights away = weighting.weigh(Pose2d(10.0, -10.0, 1.0));
  EXPECT_NEAR(away.terrain, 0.5, 1e-6);
  EXPECT_NEAR(away.combined, 0.25, 1e-6);
}

TEST(ParticleWeighting, KappaWeighsTerrainAgainstHeight)
{
  ParticleWeightingParameters parameters;
  parameters.kappa = 0.8;
  ParticleWeighting weighting(handMap(), parameters);
  weighting.setObservation(handObservation());
  EXPECT_NEAR(weighting.weigh(Pose2d::Zero()).combined, 0.8 * 0.6 + 0.2 * 0.5, 1e-6);
}

TEST(ParticleWeighting, EmptyCellSetsAreLeftOut)
{
  ParticleWeighting weighting(handMap());
  LocalizationObservation terrain_only = handObservation();
  terrain_only.occupied_cells.resize(2, 0);
  weighting.setObservation(terrain_only);
  EXPECT_NEAR(weighting.weigh(Pose2d::Zero()).combined, 0.6, 1e-6); // κ w_t / κ
  weighting.setObservation(LocalizationObservation());
  EXPECT_EQ(weighting.weigh(Pose2d::Zero()).combined, 1.0);
}

TEST(ParticleWeighting, ObjectLayerUsesEquation68)
{
  ParticleWeighting weighting(handMap(true));
  LocalizationObservation observation = handObservation();
  observation.object_cells.resize(2, 2);
  observation.object_cells << 0.5f, 1.5f, 0.5f, 0.5f;
  observation.object_labels = {0, 1};
  weighting.setObservation(observation);
  const MeasurementWeights w = weighting.weigh(Pose2d::Zero());
  // (0,0): bench 0.7; (1,0) has no object data → 1/M = 0.5.
  EXPECT_NEAR(w.objects, 0.6, 1e-6);
  EXPECT_NEAR(w.combined, 0.75 * (0.5 * 0.6 + 0.5 * 0.5) + 0.25 * 0.6, 1e-6);
}

TEST(ParticleWeighting, ObjectCellsWithoutObjectLayerAreIgnored)
{
  ParticleWeighting weighting(handMap(false));
  LocalizationObservation observation = handObservation();
  observation.object_cells = Eigen::Matrix2Xf::Constant(2, 1, 0.5f);
  observation.object_labels = {3};
  weighting.setObservation(observation);
  EXPECT_NEAR(weighting.weigh(Pose2d::Zero()).combined, 0.55, 1e-6);
}

TEST(ParticleWeighting, BadObservationsAreRefused)
{
  ParticleWeighting weighting(handMap());
  LocalizationObservation observation = handObservation();
  observation.terrain_labels[1] = 2;
  EXPECT_EQ(errorMessage<InvalidInput>([&] { weighting.setObservation(observation); }),
            "[pcl_terrain::ParticleWeighting::setObservation] terrain label 1 = 2; expected a class of the map in [0, 1]");
  observation.terrain_labels = {0, 1};
  EXPECT_EQ(errorMessage<InvalidInput>([&] { weighting.setObservation(observation); }),
            "[pcl_terrain::ParticleWeighting::setObservation] 2 terrain labels for 3 cells; expected one per cell");
  observation = handObservation();
  observation.occupied_cells(0, 1) = float_nan;
  EXPECT_EQ(errorMessage<InvalidInput>([&] { weighting.setObservation(observation); }),
            "[pcl_terrain::ParticleWeighting::setObservation] occupied cell centres are not finite");
}

TEST(ParticleWeightingParameters, InvalidFieldsAreNamed)
{
  ParticleWeightingParameters parameters;
  parameters.kappa = 1.5;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { ParticleWeighting(handMap(), parameters); }),
            "[pcl_terrain::ParticleWeightingParameters] kappa = 1.5; expected in [0, 1]");
  parameters = ParticleWeightingParameters();
  parameters.object_share = -0.5;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { ParticleWeighting(handMap(), parameters); }),
            "[pcl_terrain::ParticleWeightingParameters] object_share = -0.5; expected in [0, 1]");
}

} // namespace
