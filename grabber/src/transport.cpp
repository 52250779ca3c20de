// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/grabber/transport.h>

namespace pcl_terrain::fx6 {

std::uint64_t
hostNowUs() noexcept
{
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

} // namespace pcl_terrain::fx6
