// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/model_io.h>

#include <utility>

namespace pcl_terrain::io {

TerrainClassifier
readTerrainClassifier(const TerrainClassifierFiles& files)
{
  const TerrainModel model = readModel(files.model);
  TerrainClassifier classifier(model.forest);
  if (files.spatial) {
    if (!model.spatial)
      PCL_TERRAIN_THROW(InvalidInput,
                        files.model << ": the model has no spatial part; train it with `pcl_terrain train --spatial`");
    classifier.setSpatialModel(*model.spatial);
  }
  if (!files.camera_model.empty()) {
    RandomForest camera = readForest(files.camera_model);
    const ImageFeatureParameters features = imageFeatureSetParameters(camera.schema().feature_set, files.camera_model);
    classifier.setCamera({std::move(camera), features, files.fusion, files.fusion_k});
  }
  return classifier;
}

std::optional<ObjectClassifier>
readObjectClassifier(const std::string& model_file)
{
  if (model_file.empty())
    return std::nullopt;
  return ObjectClassifier(readForest(model_file), ObjectDetectorParameters(), model_file);
}

} // namespace pcl_terrain::io
