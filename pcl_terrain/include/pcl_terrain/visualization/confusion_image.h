// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>

#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Draws a confusion matrix: rows = true class, columns = predicted class, each cell shaded
 * by its share of the row (white 0 … dark blue 1) and labelled with count and percentage; the title
 * line carries the classification rate (§4.6).
 * \return a BGR image
 * \ingroup visualization
 */
cv::Mat
confusionImage(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names, const std::string& title);

} // namespace pcl_terrain
