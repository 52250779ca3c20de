// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/error.h>

#include <cmath>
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

} // namespace check
} // namespace pcl_terrain
