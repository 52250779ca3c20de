// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "confusion_report.h"

#include <cmath>

namespace pcl_terrain::apps {

namespace {
nlohmann::json
rate(double value)
{
  return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
}
} // namespace

nlohmann::json
confusionReport(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names)
{
  nlohmann::json per_class = nlohmann::json::object(), matrix = nlohmann::json::array();
  for (Eigen::Index t = 0; t < confusion.counts().rows(); ++t) {
    per_class[class_names.at(static_cast<std::size_t>(t))] = rate(confusion.truePositiveRate(static_cast<int>(t)));
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index p = 0; p < confusion.counts().cols(); ++p)
      row.push_back(static_cast<long>(confusion.counts()(t, p)));
    matrix.push_back(row);
  }
  return {{"classification_rate", rate(confusion.classificationRate())},
          {"accuracy", rate(confusion.accuracy())},
          {"per_class_rates", per_class},
          {"confusion_matrix", matrix}};
}

} // namespace pcl_terrain::apps
