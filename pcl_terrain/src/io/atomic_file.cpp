// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace pcl_terrain::io {

namespace fs = std::filesystem;

namespace {
std::string
temporaryPathFor(const fs::path& path)
{
  static std::atomic<unsigned> counter{0};
  fs::path temporary = path;
  temporary.replace_filename("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                             "-" + std::to_string(counter++) + path.extension().string());
  return temporary.string();
}
} // namespace

void
writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
  const std::string temporary = temporaryPathFor(path);
  try {
    write(temporary);
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error)
      PCL_TERRAIN_THROW(IoError, path << ": cannot write (rename from temporary file failed: "
                                      << error.message() << ")");
  }
  catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void
writeTextAtomically(const std::string& path, const std::string& text)
{
  writeAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      PCL_TERRAIN_THROW(IoError, path << ": cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out)
      PCL_TERRAIN_THROW(IoError, path << ": write failed");
  });
}

void
writeImageAtomically(const std::string& path, const cv::Mat& image, const std::vector<int>& parameters)
{
  writeAtomically(path, [&](const std::string& temporary) {
    bool written = false;
    try {
      written = cv::imwrite(temporary, image, parameters);
    }
    catch (const cv::Exception& e) {
      PCL_TERRAIN_THROW(IoError, path << ": cannot write the image: " << e.what());
    }
    if (!written)
      PCL_TERRAIN_THROW(IoError, path << ": cannot write the image");
  });
}

void
writePcdAtomically(const std::string& path, const pcl::PCLPointCloud2& cloud)
{
  writeAtomically(path, [&](const std::string& temporary) {
    pcl::PCDWriter writer;
    if (writer.writeBinary(temporary, cloud) != 0)
      PCL_TERRAIN_THROW(IoError, path << ": cannot write the PCD file");
  });
}

void
writeDirectoryAtomically(const std::string& directory, const std::function<void(const std::string&)>& write)
{
  const fs::path target = fs::path(directory).lexically_normal();
  const fs::path path = target.has_filename() ? target : target.parent_path();
  const std::string temporary = temporaryPathFor(path);
  std::error_code error;
  if (!fs::create_directory(temporary, error) || error)
    PCL_TERRAIN_THROW(IoError, directory << ": cannot write (temporary directory " << temporary
                                         << " not created: " << (error ? error.message() : "it exists") << ")");
  try {
    write(temporary);
    const bool replace = fs::exists(path);
    // The exchange swaps both names in one step: a reader sees the old or the new directory.
    const int result = replace ? ::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE)
                               : ::rename(temporary.c_str(), path.c_str());
    if (result != 0)
      PCL_TERRAIN_THROW(IoError, directory << ": cannot write (" << (replace ? "exchange" : "rename") << " with "
                                           << temporary << " failed: " << std::strerror(errno) << ")");
  }
  catch (...) {
    fs::remove_all(temporary, error);
    throw;
  }
  // After an exchange the temporary name holds the old content.
  fs::remove_all(temporary, error);
}

} // namespace pcl_terrain::io
