// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "model_features.h"

#include <pcl_terrain/common/error.h>

#include <sstream>

namespace pcl_terrain::apps {

std::string
featureKind(const std::string& feature_set)
{
  std::istringstream words(feature_set);
  std::string kind;
  words >> kind;
  return kind;
}

ImageFeatureParameters
imageFeatureParameters(const std::string& feature_set, const std::string& source)
{
  std::istringstream words(feature_set);
  std::string kind, word;
  words >> kind;
  ImageFeatureParameters parameters;
  try {
    parameters.type = imageFeatureType(kind);
  }
  catch (const InvalidParameter&) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": a model of " << feature_set << " features, not of camera features");
  }
  while (words >> word) {
    if (word.rfind("k=", 0) == 0)
      parameters.ltp_threshold = std::stoi(word.substr(2));
    else if (word.rfind("sigma=", 0) == 0)
      parameters.tsurf_scale = std::stof(word.substr(6));
    else if (word == "flat")
      parameters.tsurf_gaussian = false;
    else if (word == "isolated")
      parameters.tsurf_isolated = true;
    else
      PCL_TERRAIN_THROW(InvalidInput, source << ": unknown word '" << word << "' in the feature set '" << feature_set << "'");
  }
  return parameters;
}

} // namespace pcl_terrain::apps
