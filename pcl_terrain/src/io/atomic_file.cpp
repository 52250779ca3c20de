// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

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

} // namespace pcl_terrain::io
