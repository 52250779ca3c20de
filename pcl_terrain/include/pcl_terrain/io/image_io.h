// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <opencv2/core/mat.hpp>

#include <string>

namespace pcl_terrain::io {

/** \brief Reads an image by content (PNG, JPEG, TIFF… whatever the extension says), 8 bits per
 * channel (16-bit scaled down), keeping an alpha channel.
 * \param[in] path the image file
 * \return the decoded image, CV_8UC1, CV_8UC3 (BGR) or CV_8UC4 (BGRA)
 * \throws IoError naming the path if it is not a file, cannot be decoded, has another pixel
 * depth, or is grey + alpha
 * \ingroup io
 */
cv::Mat
readImage(const std::string& path);

} // namespace pcl_terrain::io
