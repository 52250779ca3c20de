// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

namespace pcl_terrain {

/** \brief Row-major sample matrix: one feature vector per row.
 * \details The common currency of the feature extractors, the classifiers and the CRF, so it
 * lives below all of them.
 * \ingroup common
 */
using FeatureMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

} // namespace pcl_terrain
