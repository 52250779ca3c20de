// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace pcl_terrain_test {

/** 3 × 3 image, centre 5: neighbours right 6, below right 4, below 5, below left 0, left 9,
 * above left 1, above 5, above right 2 (hand-computed LBP 85, LTP k = 2: 16 and 168). */
inline cv::Mat
threeByThree()
{
  return (cv::Mat_<std::uint8_t>(3, 3) << 1, 5, 2, 9, 5, 6, 0, 5, 4);
}

} // namespace pcl_terrain_test
