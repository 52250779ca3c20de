// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/** \brief The JSON of a confusion matrix, as every report of the tools writes it:
 * `classification_rate`, `accuracy`, `per_class_rates` (by class name) and `confusion_matrix`
 * (rows: true class, columns: predicted); a rate without samples is null. */
nlohmann::json
confusionReport(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names);

} // namespace pcl_terrain::apps
