// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/io/input_limits.h>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>

namespace pcl_terrain::io {

/** \brief Reads an image by content (PNG, JPEG, TIFF… whatever the extension says), 8 bits per
 * channel (16-bit scaled down), keeping an alpha channel.
 * \param[in] path the image file
 * \param[in] max_pixels larger images are refused: PNG and JPEG by their header, before decoding
 * (a 1 MB PNG can declare 20000 x 20000 pixels), other formats once decoded
 * \return the decoded image, CV_8UC1, CV_8UC3 (BGR) or CV_8UC4 (BGRA)
 * \throws IoError naming the path if it is not a file, cannot be decoded, has another pixel
 * depth, or is grey + alpha; InvalidInput if it has more than max_pixels
 * \ingroup io
 */
cv::Mat
readImage(const std::string& path, std::uint64_t max_pixels = default_max_image_pixels);

/** \brief Reads a single-channel 16-bit image unscaled (a raster of millimetres, a depth image),
 * with readImage()'s pixel budget.
 * \return CV_16UC1
 * \throws IoError as readImage(), and naming the path for any other pixel type
 * \ingroup io
 */
cv::Mat
readImage16(const std::string& path, std::uint64_t max_pixels = default_max_image_pixels);

} // namespace pcl_terrain::io
