// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/image_io.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

namespace pcl_terrain::io {

namespace {

/** The image as decoded, within the pixel budget. */
cv::Mat
decodeImage(const std::string& path, std::uint64_t max_pixels)
{
  if (!std::filesystem::is_regular_file(path))
    PCL_TERRAIN_THROW(IoError, path << ": no such image file");
  if (const auto declared = imageHeaderSize(path))
    requireImagePixels(declared->first, declared->second, max_pixels, path);
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED | cv::IMREAD_IGNORE_ORIENTATION);
  if (image.empty())
    PCL_TERRAIN_THROW(IoError, path << ": cannot decode the image (not PNG, JPEG, TIFF, … or corrupt)");
  // Formats without a header check are held to the budget once decoded.
  requireImagePixels(static_cast<std::uint64_t>(image.cols), static_cast<std::uint64_t>(image.rows), max_pixels, path);
  return image;
}

} // namespace

cv::Mat
readImage(const std::string& path, std::uint64_t max_pixels)
{
  cv::Mat image = decodeImage(path, max_pixels);
  if (image.depth() == CV_16U)
    image.convertTo(image, CV_8U, 1.0 / 256.0);
  else if (image.depth() != CV_8U)
    PCL_TERRAIN_THROW(IoError, path << ": unsupported pixel depth " << image.depth() << "; expected 8 or 16 bits");
  if (image.channels() == 2)
    PCL_TERRAIN_THROW(IoError, path << ": grey + alpha images are not supported");
  return image;
}

cv::Mat
readImage16(const std::string& path, std::uint64_t max_pixels)
{
  cv::Mat image = decodeImage(path, max_pixels);
  if (image.type() != CV_16UC1)
    PCL_TERRAIN_THROW(IoError, path << ": " << image.channels() << " channel(s) of depth " << image.depth()
                                    << "; expected one 16-bit channel");
  return image;
}

} // namespace pcl_terrain::io
