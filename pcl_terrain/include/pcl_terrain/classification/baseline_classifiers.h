// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/evaluation.h>

#include <string>

namespace pcl_terrain {

/** \brief The classifiers compared with the forest in Tab. 4.3, as OpenCV offers them. */
enum class BaselineClassifier {
  mlp,      ///< cv::ml::ANN_MLP, one hidden layer of (D + K) / 2 sigmoid units (Weka's default), RPROP
  logistic, ///< cv::ml::LogisticRegression, one-vs-rest, L2 ridge, mini-batch gradient descent
  svm,      ///< cv::ml::SVM, C-SVC with a linear kernel, C = 1 (Weka's SMO default)
  tree      ///< cv::ml::DTrees, a single CART tree (OpenCV has no C4.5/J48)
};

/** \brief Parses `mlp`, `logistic`, `svm`, `tree`. \throws InvalidParameter for another name */
BaselineClassifier
baselineClassifier(const std::string& name);

/** \brief A TrainPredict for cross-validation with a baseline classifier; features are
 * standardized with the training fold's mean and deviation (as Weka normalizes).
 * \ingroup classification
 */
TrainPredict
baselineTrainPredict(BaselineClassifier kind);

} // namespace pcl_terrain
