// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/visualization/headless_display.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using pcl_terrain::DeviceError;
using pcl_terrain::HeadlessDisplay;
using pcl_terrain_test::errorMessage;

TEST(HeadlessDisplay, FailsNamingXvfbRunWithoutDisplayOrXvfb)
{
  ::unsetenv("DISPLAY");
  const std::string message =
      errorMessage<DeviceError>([] { HeadlessDisplay::acquire("/nonexistent/bin/Xvfb"); });
  EXPECT_NE(message.find("no X display (DISPLAY is not set)"), std::string::npos) << message;
  EXPECT_NE(message.find("'/nonexistent/bin/Xvfb' was not found"), std::string::npos) << message;
  EXPECT_NE(message.find("`xvfb-run -a`"), std::string::npos) << message;
}

TEST(HeadlessDisplay, FailsNamingXvfbRunWhenTheServerExitsAtOnce)
{
  ::unsetenv("DISPLAY");
  // `false` is an executable that exits without ever reporting a display.
  const std::string message = errorMessage<DeviceError>([] { HeadlessDisplay::acquire("false"); });
  EXPECT_NE(message.find("did not start within 10 s"), std::string::npos) << message;
  EXPECT_NE(message.find("`xvfb-run -a`"), std::string::npos) << message;
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
}

TEST(HeadlessDisplay, StartsAPrivateXvfbWithoutDisplayAndStopsItWithTheLastHolder)
{
  ::unsetenv("DISPLAY");
  HeadlessDisplay::Ptr display = HeadlessDisplay::acquire();
  ASSERT_TRUE(display->isPrivate());
  ASSERT_EQ(display->name().rfind(':', 0), 0u) << display->name();
  ASSERT_NE(std::getenv("DISPLAY"), nullptr);
  EXPECT_EQ(std::string(std::getenv("DISPLAY")), display->name());
  const std::filesystem::path socket = "/tmp/.X11-unix/X" + display->name().substr(1);
  EXPECT_TRUE(std::filesystem::exists(socket)) << socket;

  // A second holder shares the same server.
  HeadlessDisplay::Ptr second = HeadlessDisplay::acquire();
  EXPECT_EQ(second.get(), display.get());
  display.reset();
  EXPECT_TRUE(std::filesystem::exists(socket));
  second.reset();
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  EXPECT_FALSE(std::filesystem::exists(socket)) << "Xvfb still running on " << socket;
}

TEST(HeadlessDisplay, UsesTheDisplayInTheEnvironment)
{
  ::setenv("DISPLAY", ":12345", 1);
  const HeadlessDisplay::Ptr display = HeadlessDisplay::acquire("/nonexistent/bin/Xvfb");
  EXPECT_FALSE(display->isPrivate());
  EXPECT_EQ(display->name(), ":12345");
  ::unsetenv("DISPLAY");
}

} // namespace
