// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/simulation/robot.h>
#include <pcl_terrain/simulation/world.h>

#include <string>

namespace pcl_terrain::io {

/** \brief Overrides of a world file's settings when reading it.
 * \ingroup io
 */
struct WorldReadOptions {
  std::string ground_photos_root;   ///< non-empty: replaces `ground_photos.root` (`simulate --ground-photos`)
  std::string ground_photos_subset; ///< non-empty: replaces `ground_photos.subset` (all, even, odd)
};

/** \brief Reads a simulated world from a YAML file (format: docs/simulation.md, "World files").
 * \details Parsing is strict so that a typo does not silently change the world: an unknown key,
 * a missing required key, a value of the wrong YAML type, an unknown terrain class or obstacle
 * type, a polygon with fewer than 3 vertices or self-intersecting, a non-positive size or a
 * reflectance outside (0, 1) throws InvalidInput with the message `FILE:LINE: what; expected …`
 * (LINE 1-based, the line of the offending node). A `ground_photos` block is read here too: its
 * photographs are decoded once (by content, within io::default_max_image_pixels each, 512 MiB of
 * decoded photos in all) into World::ground_photos; a missing root or class folder, a folder
 * without a photo (of the subset), an undecodable file or a scale out of range is InvalidInput
 * naming the file, line, key and path.
 * \param[in] path the world file
 * \param[in] options overrides (default: none)
 * \code
 * const pcl_terrain::simulation::World world = pcl_terrain::io::readWorld("samples/worlds/campus_loop.yaml");
 * \endcode
 * \throws IoError if the file cannot be read
 * \throws InvalidInput for any error in the text (see above)
 * \ingroup io
 */
simulation::World
readWorld(const std::string& path, const WorldReadOptions& options = {});

/** \brief Parses a world from YAML text; messages name `source_name`, and a relative
 * `ground_photos.root` is relative to the folder of `source_name`.
 * \throws InvalidInput as readWorld()
 * \ingroup io
 */
simulation::World
parseWorld(const std::string& yaml_text, const std::string& source_name, const WorldReadOptions& options = {});

/** \brief The obstacle types a world file knows, with their default shapes and reflectances:
 * wall, bench, tree, bush, car, stone, roof, pole, board (a checkerboard calibration board).
 * \ingroup io
 */
std::vector<std::string>
worldObstacleTypes();

/** \brief Reads the waypoints of a trajectory file (CSV or whitespace: one `x,y` or `x y` per
 * line, `#` comments), e.g. `pcl_terrain simulate --trajectory`.
 * \param[in] closed as for simulation::Trajectory's constructor
 * \code
 * const auto path = pcl_terrain::io::readTrajectory("samples/drives/campus_transition_trajectory.csv", false);
 * \endcode
 * \throws IoError if missing, not a regular file or unreadable
 * \throws InvalidInput naming FILE:LINE for a malformed line; for fewer than 2 waypoints or two
 * consecutive equal ones
 * \ingroup io
 */
simulation::Trajectory
readTrajectory(const std::string& path, bool closed);

} // namespace pcl_terrain::io
