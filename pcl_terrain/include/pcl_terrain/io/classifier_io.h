// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/fusion.h>
#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>

#include <optional>
#include <string>

namespace pcl_terrain::io {

/** \brief The model files of a TerrainClassifier and how to combine them.
 * \ingroup io
 */
struct TerrainClassifierFiles {
  std::string model;                              ///< LiDAR model (`pcl_terrain train -f lidar`)
  std::string camera_model;                       ///< camera forest on the same classes; empty: none
  bool spatial{false};                            ///< refine with the model's CRF (§5.3)
  FusionMethod fusion{FusionMethod::weighted_sum}; ///< §4.5
  float fusion_k{0.5f};                           ///< camera weight of the weighted sum
};

/** \brief Reads the models and sets up the classifier the commands run per frame.
 * \throws IoError, InvalidInput as readModel() and readForest(); InvalidInput if `spatial` is asked
 * of a model without a spatial part; as TerrainClassifier::setCamera() for a camera model of
 * other classes
 * \ingroup io
 */
TerrainClassifier
readTerrainClassifier(const TerrainClassifierFiles& files);

/** \brief Reads an object model (`pcl_terrain train --objects`) and sets up its ObjectClassifier
 * with the detector's defaults (§6.6); an empty path gives none (the option was not given).
 * \throws IoError, InvalidInput as readForest(); InvalidInput naming the file for a model of other
 * features (objectHistogramBinsOf())
 * \ingroup io
 */
std::optional<ObjectClassifier>
readObjectClassifier(const std::string& model_file);

} // namespace pcl_terrain::io
