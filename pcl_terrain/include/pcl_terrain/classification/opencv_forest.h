// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>

#include <opencv2/ml.hpp>

namespace pcl_terrain {

/** \brief Trains OpenCV's `cv::ml::RTrees` as RandomForest::train() does, and returns it.
 * \details For comparing with OpenCV's own inference (tests, benchmarks) and for users who want
 * the OpenCV model; the inputs are validated as RandomForest::train() validates them. Class
 * indices are passed to OpenCV as CV_32S responses, so `RTrees::getVotes` columns are the class
 * indices in ascending order. Requires linking `opencv_ml`.
 * \throws InvalidParameter, InvalidInput as RandomForest::train()
 * \ingroup classification
 */
cv::Ptr<cv::ml::RTrees>
trainOpenCvForest(const FeatureMatrix& samples,
                  const std::vector<int>& labels,
                  const ModelSchema& schema,
                  const RandomForestParameters& parameters = RandomForestParameters());

/** \brief Flattens a trained classification `cv::ml::RTrees` into a RandomForest with the
 * same votes.
 * \throws InvalidInput if the model is untrained, a regression model, uses categorical splits, or
 * its classes or variables do not match the schema
 * \ingroup classification
 */
RandomForest
flattenOpenCvForest(const cv::ml::RTrees& trees, const ModelSchema& schema);

} // namespace pcl_terrain
