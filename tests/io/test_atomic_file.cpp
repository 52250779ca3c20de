// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>

#include "error_message.h"
#include "file_text.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain_test::fileText;

void
writeFile(const fs::path& file, const std::string& text)
{
  std::ofstream(file) << text;
}

class AtomicDirectory : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** Everything in dir_ but `name`: temporary directories left behind. */
  int
  leftovers(const std::string& name) const
  {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir_))
      count += entry.path().filename() != name;
    return count;
  }
};

TEST_F(AtomicDirectory, CreatesThenReplacesTheWholeDirectory)
{
  const fs::path map = dir_ / "map";
  pcl_terrain::io::writeDirectoryAtomically(map.string(), [](const std::string& dir) {
    writeFile(fs::path(dir) / "a.txt", "old a");
    writeFile(fs::path(dir) / "b.txt", "old b");
  });
  EXPECT_EQ(fileText(map / "a.txt"), "old a");
  pcl_terrain::io::writeDirectoryAtomically(map.string() + "/", [](const std::string& dir) {
    writeFile(fs::path(dir) / "a.txt", "new a");
  });
  EXPECT_EQ(fileText(map / "a.txt"), "new a");
  EXPECT_FALSE(fs::exists(map / "b.txt")); // the old content went with the old directory
  EXPECT_EQ(leftovers("map"), 0);
}

TEST_F(AtomicDirectory, AFailingWriteLeavesTheOldDirectoryUntouched)
{
  const fs::path map = dir_ / "map";
  fs::create_directories(map);
  writeFile(map / "a.txt", "old a");
  EXPECT_THROW(pcl_terrain::io::writeDirectoryAtomically(map.string(),
                                                         [](const std::string& dir) {
                                                           writeFile(fs::path(dir) / "a.txt", "half");
                                                           PCL_TERRAIN_THROW(pcl_terrain::IoError, dir << ": disk full");
                                                         }),
               pcl_terrain::IoError);
  EXPECT_EQ(fileText(map / "a.txt"), "old a");
  EXPECT_EQ(leftovers("map"), 0);
}

TEST_F(AtomicDirectory, AMissingParentIsAnIoErrorNamingTheDirectory)
{
  const std::string map = (dir_ / "missing" / "map").string();
  try {
    pcl_terrain::io::writeDirectoryAtomically(map, [](const std::string&) {});
    FAIL() << "expected IoError";
  }
  catch (const pcl_terrain::IoError& error) {
    EXPECT_EQ(error.message().rfind(map + ": cannot write (temporary directory ", 0), 0u) << error.message();
  }
}

using AtomicFile = pcl_terrain_test::ScratchDirectoryTest;

TEST_F(AtomicFile, FailureMidWriteLeavesTheOldFileAndNoTemporary)
{
  const fs::path file = dir_ / "report.json";
  pcl_terrain::io::writeTextAtomically(file.string(), "old\n");
  EXPECT_THROW(pcl_terrain::io::writeAtomically(file.string(),
                                                [](const std::string& temporary) {
                                                  std::ofstream(temporary) << "half of the new";
                                                  throw std::runtime_error("disk full");
                                                }),
               std::runtime_error);
  EXPECT_EQ(fileText(file), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  pcl_terrain::io::writeTextAtomically(file.string(), "new\n");
  EXPECT_EQ(fileText(file), "new\n");
}

TEST_F(AtomicFile, UnwritableDirectoryIsAnIoErrorNamingThePath)
{
  const std::string path = "/nonexistent_pcl_terrain_dir/report.json";
  const std::string message = pcl_terrain_test::errorMessage<pcl_terrain::IoError>(
      [&] { pcl_terrain::io::writeTextAtomically(path, "text"); });
  EXPECT_NE(message.find("/nonexistent_pcl_terrain_dir/"), std::string::npos) << message;
}

} // namespace
