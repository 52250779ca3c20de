// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Where the bundled simulator worlds are (samples/worlds/), for the tests that read them.

#include <string>

namespace pcl_terrain_test {

/** \brief samples/worlds/ of the source tree, with its trailing slash. */
inline const std::string worlds_dir = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/";

} // namespace pcl_terrain_test
