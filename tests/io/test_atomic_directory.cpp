// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string
contentOf(const fs::path& file)
{
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void
writeFile(const fs::path& file, const std::string& text)
{
  std::ofstream(file) << text;
}

class AtomicDirectory : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    root_ = fs::temp_directory_path() / ("pcl_terrain_atomic_directory_" + std::to_string(::getpid()));
    fs::create_directories(root_);
  }
  void
  TearDown() override
  {
    fs::remove_all(root_);
  }
  /** Everything in root_ but `name`: temporary directories left behind. */
  int
  leftovers(const std::string& name) const
  {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(root_))
      count += entry.path().filename() != name;
    return count;
  }
  fs::path root_;
};

TEST_F(AtomicDirectory, CreatesThenReplacesTheWholeDirectory)
{
  const fs::path map = root_ / "map";
  pcl_terrain::io::writeDirectoryAtomically(map.string(), [](const std::string& dir) {
    writeFile(fs::path(dir) / "a.txt", "old a");
    writeFile(fs::path(dir) / "b.txt", "old b");
  });
  EXPECT_EQ(contentOf(map / "a.txt"), "old a");
  pcl_terrain::io::writeDirectoryAtomically(map.string() + "/", [](const std::string& dir) {
    writeFile(fs::path(dir) / "a.txt", "new a");
  });
  EXPECT_EQ(contentOf(map / "a.txt"), "new a");
  EXPECT_FALSE(fs::exists(map / "b.txt")); // the old content went with the old directory
  EXPECT_EQ(leftovers("map"), 0);
}

TEST_F(AtomicDirectory, AFailingWriteLeavesTheOldDirectoryUntouched)
{
  const fs::path map = root_ / "map";
  fs::create_directories(map);
  writeFile(map / "a.txt", "old a");
  EXPECT_THROW(pcl_terrain::io::writeDirectoryAtomically(map.string(),
                                                         [](const std::string& dir) {
                                                           writeFile(fs::path(dir) / "a.txt", "half");
                                                           PCL_TERRAIN_THROW(pcl_terrain::IoError, dir << ": disk full");
                                                         }),
               pcl_terrain::IoError);
  EXPECT_EQ(contentOf(map / "a.txt"), "old a");
  EXPECT_EQ(leftovers("map"), 0);
}

TEST_F(AtomicDirectory, AMissingParentIsAnIoErrorNamingTheDirectory)
{
  const std::string map = (root_ / "missing" / "map").string();
  try {
    pcl_terrain::io::writeDirectoryAtomically(map, [](const std::string&) {});
    FAIL() << "expected IoError";
  }
  catch (const pcl_terrain::IoError& error) {
    EXPECT_EQ(error.message().rfind(map + ": cannot write (temporary directory ", 0), 0u) << error.message();
  }
}

} // namespace
