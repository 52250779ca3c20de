// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// What a model's feature-set name ("lidar", "ltp k=9", "tsurf sigma=30 flat isolated") says about the
// features its data must have.

#include <pcl_terrain/features/image_cell_features.h>

#include <string>

namespace pcl_terrain::apps {

/** \brief The image feature parameters named by a model's feature set (imageFeatureSetName()).
 * \param[in] source the model file, for messages
 * \throws InvalidInput if the set is not an image feature set or has an unknown word */
ImageFeatureParameters
imageFeatureParameters(const std::string& feature_set, const std::string& source);

/** \brief The first word of a feature set: `lidar`, `lbp`, `ltp`, `tsurf` or `mean_rgb`. */
std::string
featureKind(const std::string& feature_set);

} // namespace pcl_terrain::apps
