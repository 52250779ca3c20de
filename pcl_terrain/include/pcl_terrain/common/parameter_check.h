// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/error.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace pcl_terrain {

/** \brief Validation shared by setters, Parameters structs and the config reader.
 * \details Each check throws InvalidParameter with the message
 * `[where] name = value; expected …` and InvalidParameter::parameter() = name, so that every
 * layer reports a bad value alike and a config reader can name the line that set it.
 * \ingroup common
 */
namespace check {

namespace detail {
template <typename T>
[[noreturn]] void
fail(const char* where, const std::string& name, T value, const std::string& expected)
{
  std::ostringstream message;
  message << "[" << where << "] " << name << " = " << value << "; expected " << expected;
  throw InvalidParameter(message.str(), name, __FILE__, where, __LINE__);
}

template <typename T>
std::string
text(T value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}
} // namespace detail

/** \brief Requires `value > bound` (and finite). */
template <typename T>
void
greater(const char* where, const std::string& name, T value, T bound)
{
  if (!(value > bound) || !std::isfinite(static_cast<double>(value)))
    detail::fail(where, name, value, "> " + detail::text(bound));
}

/** \brief Requires `value >= bound` (and finite). */
template <typename T>
void
atLeast(const char* where, const std::string& name, T value, T bound)
{
  if (!(value >= bound) || !std::isfinite(static_cast<double>(value)))
    detail::fail(where, name, value, ">= " + detail::text(bound));
}

/** \brief Requires `low <= value <= high`. */
template <typename T>
void
inRange(const char* where, const std::string& name, T value, T low, T high)
{
  if (!(value >= low && value <= high))
    detail::fail(where, name, value, "in [" + detail::text(low) + ", " + detail::text(high) + "]");
}

/** \brief Requires a cross-validation of `folds` folds over `items` data (tiles, grids) to be
 * possible: at least 2 data, then 2 <= folds <= items.
 * \throws InvalidInput for fewer than 2 data (a data problem, not a parameter: `folds = 2;
 * expected in [2, 0]` said neither); InvalidParameter for folds out of range */
inline void
folds(const char* where, int folds, std::size_t items, const char* what)
{
  if (items < 2)
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] " << items << " " << what << "; expected at least 2 to "
                                        << "cross-validate in " << folds << " folds (more frames or smaller tiles)");
  inRange(where, "folds", folds, 2, static_cast<int>(std::min<std::size_t>(items, 1u << 30)));
}

} // namespace check
} // namespace pcl_terrain
