// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/simulation/world.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief The object classes the simulator draws: the six of the dissertation's experiments
 * (§6.7, Fig. 6.8) — bench, birch, boxwood, car, roses, stone.
 * \ingroup simulation
 */
const std::vector<std::string>&
randomObjectClasses();

/** \brief How far any part of a drawObject() object reaches from its centre, metres: a car's
 * half diagonal (2.59 m) and a birch's widest crown (2.5 m) stay within it. A world's extent grows
 * by it around a random_objects area (io::readWorld() checks the raster budget on that).
 * \ingroup simulation
 */
constexpr float max_random_object_reach_m = 2.6f;

/** \brief Most parts an object of drawObject() has (a bench: seat, two legs, backrest).
 * \ingroup simulation
 */
constexpr int max_random_object_parts = 4;

/** \brief One object of a class with class-typical shape, size and NIR reflectance, drawn at
 * random, standing at `centre` turned by `yaw_rad` on flat ground.
 * \details Parts after the first have Obstacle::part_of relative to the first (0), so that the
 * caller offsets it by the first part's index. The classes (sizes in metres, reflectance ρ at the
 * FX6's 905 nm):
 * - bench: a seat board (1.4–2.0 × 0.40–0.55, 0.38–0.48 high) on two leg slabs, and a backrest
 *   above its back edge; weathered wood, ρ 0.25–0.40.
 * - birch: a trunk (radius 0.08–0.20, 6–12 high) with a crown (radius 1.5–2.5) from 2.5–4 m up;
 *   white bark, ρ 0.55–0.70, leaves ρ ≈ 0.5.
 * - boxwood: a clipped hedge block (0.5–1.8 × 0.4–0.8) or ball (radius 0.3–0.6), 0.4–1.0 high;
 *   dense leaves, ρ 0.45–0.55.
 * - car: a body (3.8–4.8 × 1.65–1.90) from 0.15–0.20 to 0.8–0.9 m and a cabin up to 1.4–1.6 m;
 *   lacquer, ρ 0.15–0.45 (and mirror-like near normal incidence, see LidarSimulator).
 * - roses: a bush of radius 0.25–0.7, 0.5–1.3 high; flowers, leaves and gaps, ρ 0.30–0.42 with a
 *   wide spread between points.
 * - stone: a boulder, block or round, 0.2–0.6 across, 0.15–0.7 high; ρ 0.20–0.35.
 * \throws InvalidParameter for another class (the message lists the six)
 * \ingroup simulation
 */
std::vector<Obstacle>
drawObject(const std::string& object_class, const Eigen::Vector2f& centre, float yaw_rad, std::mt19937& rng);

/** \brief Realizes the world's random_objects requests with one seed: each object gets a random
 * centre in its area, yaw, size and shape (drawObject()), at least clearance_m from every other
 * obstacle and route_clearance_m from the world's trajectory (its waypoints), standing on the
 * ground at its centre. Two seeds give two different sets of objects; one seed, the same set.
 * The world is finalized again.
 * \param[in,out] world the world; its random_objects are consumed (cleared)
 * \param[in] seed the simulation seed
 * \throws InvalidParameter for an unknown class, a count < 0, an empty area, or when an object
 * finds no free place in 2000 draws (the message names the class and the area)
 * \ingroup simulation
 */
void
placeRandomObjects(World& world, std::uint32_t seed);

} // namespace pcl_terrain::simulation
