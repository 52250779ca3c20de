// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace pcl_terrain {

/** \brief Class index meaning "no class" (no label, no data). */
inline constexpr int no_class = -1;

/** \brief Name of the class that stands for everything above the ground. */
inline constexpr const char* obstacle_class_name = "obstacle";

/** \brief An 8-bit RGB colour. */
using Rgb = std::array<std::uint8_t, 3>;

/** \brief The display colour of a terrain class (DESIGN.md): asphalt grey, cobblestones blue,
 * grass green, gravel yellow, tiles orange, obstacles red, and fixed colours for the classes of the
 * real data sets; any other name gets a colour from a palette by its index.
 * \ingroup common
 */
Rgb
classColour(const std::string& name, int index);

} // namespace pcl_terrain
