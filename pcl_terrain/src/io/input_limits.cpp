// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/input_limits.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_terrain::io {

namespace fs = std::filesystem;

namespace {

const char*
fileKind(fs::file_type type)
{
  switch (type) {
  case fs::file_type::directory:
    return "a directory";
  case fs::file_type::fifo:
    return "a FIFO";
  case fs::file_type::socket:
    return "a socket";
  case fs::file_type::character:
    return "a character device";
  case fs::file_type::block:
    return "a block device";
  default:
    return "not a regular file";
  }
}

std::uint32_t
bigEndian32(const unsigned char* bytes)
{
  return static_cast<std::uint32_t>(bytes[0]) << 24 | static_cast<std::uint32_t>(bytes[1]) << 16 |
         static_cast<std::uint32_t>(bytes[2]) << 8 | static_cast<std::uint32_t>(bytes[3]);
}

std::uint32_t
bigEndian16(const unsigned char* bytes)
{
  return static_cast<std::uint32_t>(bytes[0]) << 8 | static_cast<std::uint32_t>(bytes[1]);
}

/** The frame size of a JPEG from its first SOF segment (SOF0…SOF15 but DHT, JPG and DAC). */
std::optional<std::pair<std::uint32_t, std::uint32_t>>
jpegSize(std::ifstream& in)
{
  std::array<unsigned char, 9> segment{};
  // Segments until the first start of frame; bounded, as a JPEG header is small.
  for (int k = 0; k < 1000 && in.read(reinterpret_cast<char*>(segment.data()), 4); ++k) {
    if (segment[0] != 0xFF)
      return std::nullopt;
    const unsigned marker = segment[1];
    const std::uint32_t length = bigEndian16(segment.data() + 2);
    if (length < 2)
      return std::nullopt;
    const bool start_of_frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      if (!in.read(reinterpret_cast<char*>(segment.data()), 5))
        return std::nullopt;
      return std::make_pair(bigEndian16(segment.data() + 3), bigEndian16(segment.data() + 1));
    }
    in.seekg(static_cast<std::streamoff>(length) - 2, std::ios::cur);
  }
  return std::nullopt;
}

} // namespace

std::uint64_t
requireRegularFile(const std::string& path, const std::string& what)
{
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open " << what << " (No such file or directory)");
  if (error)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open " << what << " (" << error.message() << ")");
  if (status.type() != fs::file_type::regular)
    PCL_TERRAIN_THROW(IoError, path << ": cannot read " << what << ": is " << fileKind(status.type())
                                    << "; expected a regular file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error)
    PCL_TERRAIN_THROW(IoError, path << ": cannot read " << what << " (" << error.message() << ")");
  return size;
}

std::string
readTextFile(const std::string& path, const std::string& what)
{
  requireRegularFile(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open " << what << " (" << std::strerror(errno) << ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    PCL_TERRAIN_THROW(IoError, path << ": cannot read " << what << " (" << std::strerror(errno) << ")");
  return text.str();
}

void
requireCountFits(std::uint64_t count, std::uint64_t item_bytes, std::uint64_t bytes_left, const std::string& what)
{
  // Division, not multiplication: a corrupt count must not overflow the check itself.
  if (item_bytes > 0 && count > bytes_left / item_bytes)
    PCL_TERRAIN_THROW(InvalidInput, what << ": count " << count << " needs at least "
                                         << static_cast<double>(count) * static_cast<double>(item_bytes)
                                         << " bytes but only " << bytes_left
                                         << " remain; expected a count the file can hold (truncated or corrupt?)");
}

void
requireRasterBudget(double cols, double rows, std::uint64_t cell_bytes, std::uint64_t budget_bytes,
                    const std::string& what)
{
  // In double: the sizes come from extents that may be absurd (1e7 m at 1 cm overflows int).
  const double bytes = cols * rows * static_cast<double>(cell_bytes);
  if (!(bytes <= static_cast<double>(budget_bytes)))
    PCL_TERRAIN_THROW(InvalidInput, what << ": a raster of " << cols << " x " << rows << " cells of " << cell_bytes
                                         << " bytes needs " << bytes << " bytes; the budget is " << budget_bytes
                                         << " bytes (shrink the extent or coarsen the resolution)");
}

std::optional<std::pair<std::uint32_t, std::uint32_t>>
imageHeaderSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), 2))
    return std::nullopt;
  if (head[0] == 0xFF && head[1] == 0xD8)
    return jpegSize(in);
  constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (!in.read(reinterpret_cast<char*>(head.data()) + 2, 22) || std::memcmp(head.data(), png_signature, 8) != 0 ||
      std::memcmp(head.data() + 12, "IHDR", 4) != 0)
    return std::nullopt;
  return std::make_pair(bigEndian32(head.data() + 16), bigEndian32(head.data() + 20));
}

void
requireImagePixels(std::uint64_t width, std::uint64_t height, std::uint64_t max_pixels, const std::string& what)
{
  if (width * height > max_pixels)
    PCL_TERRAIN_THROW(InvalidInput, what << ": " << width << " x " << height << " = " << width * height
                                         << " pixels; expected at most " << max_pixels
                                         << " (raise max_image_pixels)");
}

} // namespace pcl_terrain::io
