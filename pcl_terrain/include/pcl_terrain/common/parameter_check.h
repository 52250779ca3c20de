// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/error.h>

#include <cmath>

namespace pcl_terrain {

/** \brief Validation shared by setters, Parameters structs and the config reader.
 * \details Each check throws InvalidParameter with a message
 * `[where] name = value; expected …`, so that every layer reports a bad value alike.
 * \ingroup common
 */
namespace check {

/** \brief Requires `value > bound` (and finite). */
template <typename T>
void
greater(const char* where, const char* name, T value, T bound)
{
  if (!(value > bound) || !std::isfinite(static_cast<double>(value)))
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] " << name << " = " << value << "; expected > " << bound);
}

/** \brief Requires `value >= bound` (and finite). */
template <typename T>
void
atLeast(const char* where, const char* name, T value, T bound)
{
  if (!(value >= bound) || !std::isfinite(static_cast<double>(value)))
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] " << name << " = " << value << "; expected >= " << bound);
}

/** \brief Requires `low <= value <= high`. */
template <typename T>
void
inRange(const char* where, const char* name, T value, T low, T high)
{
  if (!(value >= low && value <= high))
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] " << name << " = " << value << "; expected in [" << low
                          << ", " << high << "]");
}

} // namespace check
} // namespace pcl_terrain
