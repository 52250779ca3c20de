// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/visualization/confusion_image.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace pcl_terrain {

cv::Mat
confusionImage(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names, const std::string& title)
{
  const Eigen::MatrixXd& counts = confusion.counts();
  const int k = static_cast<int>(counts.rows());
  constexpr int cell = 76, font = cv::FONT_HERSHEY_SIMPLEX;
  int label_width = 60;
  for (const auto& name : class_names)
    label_width = std::max(label_width, cv::getTextSize(name, font, 0.45, 1, nullptr).width + 12);
  const int top = 60 + label_width, left = label_width;
  cv::Mat image(top + k * cell + 10, std::max(left + k * cell + 10, 520), CV_8UC3, cv::Scalar::all(255));
  char text[160];
  std::snprintf(text, sizeof(text), "%s  (classification rate %.1f %%)", title.c_str(), 100.0 * confusion.classificationRate());
  cv::putText(image, text, {8, 22}, font, 0.5, cv::Scalar::all(0), 1, cv::LINE_AA);
  cv::putText(image, "rows: true class, columns: predicted", {8, 44}, font, 0.4, cv::Scalar::all(80), 1, cv::LINE_AA);
  for (int i = 0; i < k; ++i) {
    const std::string& name = i < static_cast<int>(class_names.size()) ? class_names[static_cast<std::size_t>(i)] : "?";
    cv::putText(image, name, {6, top + i * cell + cell / 2 + 5}, font, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    // Column labels written vertically: draw horizontally on a patch and rotate it.
    cv::Mat label(cell, label_width, CV_8UC3, cv::Scalar::all(255));
    cv::putText(label, name, {4, cell / 2 + 5}, font, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(image(cv::Rect(left + i * cell, 56, cell, label_width)));
  }
  for (int r = 0; r < k; ++r) {
    const double total = counts.row(r).sum();
    for (int c = 0; c < k; ++c) {
      const double share = total > 0.0 ? counts(r, c) / total : 0.0;
      const cv::Scalar colour(255 - 120 * share, 255 - 200 * share, 255 - 230 * share);
      const cv::Rect box(left + c * cell, top + r * cell, cell, cell);
      cv::rectangle(image, box, colour, cv::FILLED);
      cv::rectangle(image, box, cv::Scalar::all(160), 1);
      const cv::Scalar ink = share > 0.5 ? cv::Scalar::all(255) : cv::Scalar::all(0);
      std::snprintf(text, sizeof(text), "%.0f", counts(r, c));
      cv::putText(image, text, {box.x + 6, box.y + 30}, font, 0.45, ink, 1, cv::LINE_AA);
      std::snprintf(text, sizeof(text), "%.1f%%", 100.0 * share);
      cv::putText(image, text, {box.x + 6, box.y + 54}, font, 0.4, ink, 1, cv::LINE_AA);
    }
  }
  return image;
}

} // namespace pcl_terrain
