// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/error.h>

#include <string>

namespace pcl_terrain_test {

/** \brief Runs `call` and returns the message of the ExceptionT it throws (without the source
 * location), or a text saying that none was thrown, so that a test can check both the type and
 * the wording: `EXPECT_NE(errorMessage<InvalidParameter>(f).find("radius = -1"), npos)`.
 * Any other exception propagates and fails the test.
 */
template <typename ExceptionT, typename Call>
std::string
errorMessage(Call call)
{
  try {
    call();
  }
  catch (const ExceptionT& error) {
    return error.message();
  }
  return "no exception thrown";
}

} // namespace pcl_terrain_test
