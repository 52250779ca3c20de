// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/label_map.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace pcl_terrain::io {

namespace {

namespace fs = std::filesystem;

constexpr const char* supported_extensions =
    ".pcd (x y z intensity [label]; ascii, binary or binary_compressed), "
    ".bin (KITTI float32 x y z intensity records, labels in a .label file)";
constexpr const char* no_fields_line = ": not a PCD file: no FIELDS line in the header";
constexpr const char* no_data_line = ": no DATA line in the header; expected DATA ascii, binary or binary_compressed";
constexpr std::size_t bin_record_bytes = 16;
constexpr std::size_t label_bytes = 4;
constexpr std::uint32_t semantic_id_mask = 0xFFFFu;

/** A cloud before its labels are mapped: raw ids per point, -1 where a point has no id. */
struct RawCloud {
  pcl::PointCloud<pcl::PointXYZI>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZI>};
  bool has_ids{false};
  std::vector<std::int64_t> ids;
  std::vector<int> instances; // the upper 16 bits of a .label file's entries
  const char* default_label_map{""};
};

std::vector<std::uint8_t>
readBytes(const std::string& path, const char* what)
{
  requireRegularFile(path, what);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open " << what << " (" << std::strerror(errno) << ")");
  const std::streamoff size = in.tellg();
  in.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (size < 0 || !in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot read " << what << " (" << std::strerror(errno) << ")");
  return bytes;
}

float
littleEndianFloat(const std::uint8_t* bytes)
{
  const std::uint32_t bits = static_cast<std::uint32_t>(bytes[0]) |
                             static_cast<std::uint32_t>(bytes[1]) << 8 |
                             static_cast<std::uint32_t>(bytes[2]) << 16 |
                             static_cast<std::uint32_t>(bytes[3]) << 24;
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::uint32_t
littleEndianUint32(const std::uint8_t* bytes)
{
  return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
         static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
}

bool
isFinite(const pcl::PointXYZI& point)
{
  return std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z);
}

// ---------------------------------------------------------------------------------------------
// .bin / .label

RawCloud
readBin(const std::string& path)
{
  const std::vector<std::uint8_t> bytes = readBytes(path, "cloud");
  if (bytes.size() % bin_record_bytes != 0)
    PCL_TERRAIN_THROW(InvalidInput, path << ": size " << bytes.size()
                                         << " bytes is not a multiple of the 16-byte record "
                                            "(truncated?); expected float32 x y z intensity per point");
  RawCloud raw;
  auto& points = raw.cloud->points;
  points.resize(bytes.size() / bin_record_bytes);
  const float no_return = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint8_t* record = bytes.data() + i * bin_record_bytes;
    pcl::PointXYZI& point = points[i];
    point.x = littleEndianFloat(record);
    point.y = littleEndianFloat(record + 4);
    point.z = littleEndianFloat(record + 8);
    point.intensity = littleEndianFloat(record + 12);
    if (!isFinite(point) || !std::isfinite(point.intensity))
      PCL_TERRAIN_THROW(InvalidInput, path << ": record " << i << " (byte " << i * bin_record_bytes
                                           << ") holds a non-finite value (" << point.x << ", " << point.y << ", "
                                           << point.z << ", " << point.intensity
                                           << "); expected finite x y z intensity, (0, 0, 0) for no return");
    // Exactly (0, 0, 0) is how RELLIS-3D's Ouster scans mark a no-return (no real return lies at
    // the sensor origin); the point stays in place so that the .label file remains aligned.
    if (point.x == 0.0f && point.y == 0.0f && point.z == 0.0f)
      point.x = point.y = point.z = no_return;
  }
  raw.cloud->width = static_cast<std::uint32_t>(points.size());
  raw.cloud->height = 1;
  return raw;
}

/** The semantic ids (lower 16 bits) of a .label file into raw.ids, the instance ids (upper 16
 * bits) into raw.instances. */
void
readLabelFile(const std::string& label_path, const std::string& cloud_path, RawCloud& raw)
{
  const std::size_t point_count = raw.cloud->size();
  const std::vector<std::uint8_t> bytes = readBytes(label_path, "label file");
  if (bytes.size() % label_bytes != 0)
    PCL_TERRAIN_THROW(InvalidInput, label_path << ": size " << bytes.size()
                                               << " bytes is not a multiple of the 4-byte label "
                                                  "(truncated?); labels for "
                                               << cloud_path);
  const std::size_t count = bytes.size() / label_bytes;
  if (count != point_count)
    PCL_TERRAIN_THROW(InvalidInput, label_path << " has " << count << " labels but " << cloud_path
                                               << " has " << point_count
                                               << " points; expected one label per point");
  raw.ids.resize(count);
  raw.instances.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t label = littleEndianUint32(bytes.data() + i * label_bytes);
    raw.ids[i] = label & semantic_id_mask;
    raw.instances[i] = static_cast<int>(label >> 16);
  }
}

/** `<dir>/<stem>.label` (RELLIS-3D), then `<dir>/../labels/<stem>.label` (SemanticKITTI). */
std::string
findLabelFile(const std::string& cloud_path)
{
  const fs::path path(cloud_path);
  const fs::path name = path.stem().string() + ".label";
  for (const fs::path& candidate : {path.parent_path() / name, path.parent_path() / ".." / "labels" / name}) {
    std::error_code error;
    if (fs::exists(candidate, error)) {
      // A folder or device of that name is a mistake to report, not a cloud without labels.
      requireRegularFile(candidate.string(), "label file");
      return candidate.string();
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// PCD

/** Calls `visit(T{})` with the C++ type of a PCD field datatype; false for an unknown datatype. */
template <typename Visitor>
bool
visitFieldType(std::uint8_t datatype, Visitor&& visit)
{
  switch (datatype) {
  case pcl::PCLPointField::BOOL:
    visit(bool{});
    return true;
  case pcl::PCLPointField::INT8:
    visit(std::int8_t{});
    return true;
  case pcl::PCLPointField::UINT8:
    visit(std::uint8_t{});
    return true;
  case pcl::PCLPointField::INT16:
    visit(std::int16_t{});
    return true;
  case pcl::PCLPointField::UINT16:
    visit(std::uint16_t{});
    return true;
  case pcl::PCLPointField::INT32:
    visit(std::int32_t{});
    return true;
  case pcl::PCLPointField::UINT32:
    visit(std::uint32_t{});
    return true;
  case pcl::PCLPointField::INT64:
    visit(std::int64_t{});
    return true;
  case pcl::PCLPointField::UINT64:
    visit(std::uint64_t{});
    return true;
  case pcl::PCLPointField::FLOAT32:
    visit(float{});
    return true;
  case pcl::PCLPointField::FLOAT64:
    visit(double{});
    return true;
  default:
    return false;
  }
}

/** `TYPE SIZE` as written in a PCD header, e.g. `F 4`. */
std::string
pcdTypeName(const pcl::PCLPointField& field)
{
  return std::string(1, pcl::getFieldType(field.datatype)) + " " +
         std::to_string(pcl::getFieldSize(field.datatype));
}

double
numericValue(const std::uint8_t* bytes, std::uint8_t datatype)
{
  double result = 0.0;
  visitFieldType(datatype, [&](auto tag) {
    using T = decltype(tag);
    if constexpr (std::is_same_v<T, bool>) {
      result = *bytes != 0 ? 1.0 : 0.0;
    }
    else {
      T value;
      std::memcpy(&value, bytes, sizeof value);
      result = static_cast<double>(value);
    }
  });
  return result;
}

/** A raw label id, or -1 for negative values of signed fields (they name no class). */
std::int64_t
labelValue(const std::uint8_t* bytes, std::uint8_t datatype)
{
  std::int64_t result = -1;
  visitFieldType(datatype, [&](auto tag) {
    using T = decltype(tag);
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      T value;
      std::memcpy(&value, bytes, sizeof value);
      if constexpr (std::is_signed_v<T>)
        result = value < 0 ? -1 : static_cast<std::int64_t>(value);
      else
        result = value > std::numeric_limits<std::uint32_t>::max() ? -1
                                                                    : static_cast<std::int64_t>(value);
    }
  });
  return result;
}

/** Parses one ASCII token into the field's binary representation; false if it does not fit. */
bool
parseToken(std::string_view token, std::uint8_t datatype, std::uint8_t* out)
{
  bool ok = false;
  visitFieldType(datatype, [&](auto tag) {
    using T = decltype(tag);
    using Parsed = std::conditional_t<std::is_same_v<T, bool>, std::uint8_t, T>;
    Parsed value{};
    const char* last = token.data() + token.size();
    const auto result = std::from_chars(token.data(), last, value);
    ok = result.ec == std::errc() && result.ptr == last;
    if constexpr (std::is_same_v<T, bool>)
      ok = ok && value <= 1;
    if (ok) {
      const T stored = static_cast<T>(value);
      std::memcpy(out, &stored, sizeof stored);
    }
  });
  return ok;
}

/** One line of a PCD header: its 1-based number and whitespace-separated tokens. */
struct HeaderLine {
  int number{0};
  std::vector<std::string> tokens;
  std::size_t end{0};  ///< offset just past the line
  int earlier_number{0}; ///< the number of an earlier line of the same keyword, 0 if none
};

/** What std::istream's >> skips: PCL reads a header line's keyword and numbers with it, so that
 * `SIZE\v99… 4 4 4` is a SIZE line to PCL. */
constexpr const char* pcd_spaces = " \t\r\v\f";

std::vector<std::string_view>
splitTokens(std::string_view line)
{
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t begin = line.find_first_not_of(pcd_spaces, pos);
    if (begin == std::string_view::npos)
      break;
    const std::size_t end = std::min(line.find_first_of(pcd_spaces, begin), line.size());
    tokens.push_back(line.substr(begin, end - begin));
    pos = end;
  }
  return tokens;
}

/** The keyword of a header line's first token as pcl::PCDReader::readHeader matches it, by
 * prefix: `SIZE\xff…` is a SIZE line to PCL (found by fuzz_pcd, corpus
 * pcd/size_keyword_with_a_suffix). A token that no keyword begins is its own keyword. */
std::string
pcdKeyword(std::string_view token)
{
  for (const std::string_view keyword : {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
    if (token.substr(0, keyword.size()) == keyword)
      return std::string(keyword);
  if (token.substr(0, 7) == "COLUMNS") // PCL's old name of FIELDS
    return "FIELDS";
  return std::string(token);
}

/** The keyword lines of a PCD header, up to and including DATA, by keyword (last one wins; an
 * earlier one is remembered). */
std::map<std::string, HeaderLine>
scanHeader(const std::vector<std::uint8_t>& bytes)
{
  std::map<std::string, HeaderLine> lines;
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::size_t pos = 0;
  for (int number = 1; pos < text.size(); ++number) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const auto tokens = splitTokens(text.substr(pos, end - pos));
    pos = end + 1;
    if (tokens.empty() || tokens.front().front() == '#')
      continue;
    const std::string keyword = pcdKeyword(tokens.front());
    HeaderLine& line = lines[keyword];
    line.earlier_number = line.number;
    line.number = number;
    line.tokens.assign(tokens.begin() + 1, tokens.end());
    line.end = std::min(pos, text.size());
    if (keyword == "DATA")
      break;
  }
  return lines;
}

/** Why pcl::PCDReader::readHeader rejected a header, as `:LINE: reason`, from our own scan. */
std::string
diagnoseHeader(const std::vector<std::uint8_t>& bytes)
{
  auto lines = scanHeader(bytes);
  std::ostringstream reason;
  const auto fields = lines.find("FIELDS");
  if (fields == lines.end())
    return ": no FIELDS line; expected a PCD header (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, "
           "HEIGHT, VIEWPOINT, POINTS, DATA)";
  for (const char* keyword : {"SIZE", "TYPE", "COUNT"}) {
    const auto line = lines.find(keyword);
    if (line != lines.end() && line->second.tokens.size() != fields->second.tokens.size()) {
      reason << ":" << line->second.number << ": " << keyword << " has "
             << line->second.tokens.size() << " entries but FIELDS has "
             << fields->second.tokens.size() << "; expected one per field";
      return reason.str();
    }
  }
  const auto number = [&](const char* keyword) -> long long {
    const auto line = lines.find(keyword);
    return line == lines.end() || line->second.tokens.empty() ? -1
                                                               : std::atoll(line->second.tokens[0].c_str());
  };
  const long long width = number("WIDTH");
  const long long height = number("HEIGHT");
  const long long points = number("POINTS");
  if (height > 0 && width <= 0)
    return ": HEIGHT " + std::to_string(height) + " is given but WIDTH is missing or 0";
  if (width >= 0 && height >= 0 && points >= 0 && width * height != points) {
    reason << ":" << lines["POINTS"].number << ": WIDTH " << width << " x HEIGHT " << height
           << " = " << width * height << " but POINTS = " << points << "; expected them equal";
    return reason.str();
  }
  if (lines.find("DATA") == lines.end())
    return no_data_line;
  return ": malformed header (rejected by pcl::PCDReader::readHeader)";
}

const pcl::PCLPointField*
findField(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  const auto it = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                               [&](const pcl::PCLPointField& field) { return field.name == name; });
  return it == cloud.fields.end() ? nullptr : &*it;
}

std::string
fieldList(const pcl::PCLPointCloud2& cloud)
{
  std::string names;
  for (const auto& field : cloud.fields)
    names += (names.empty() ? "" : " ") + field.name;
  return names;
}

/** Parses an ASCII body strictly (PCL's reader turns bad tokens and short rows into zeros). */
void
parseAsciiBody(const std::string& path,
               const std::vector<std::uint8_t>& bytes,
               std::size_t data_idx,
               pcl::PCLPointCloud2& cloud)
{
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  std::size_t elements = 0;
  for (const auto& field : cloud.fields)
    if (field.name != "_")
      elements += field.count;
  cloud.data.assign(points * cloud.point_step, 0);

  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  int number = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(data_idx), '\n'));
  std::size_t row = 0;
  for (std::size_t pos = data_idx; pos < text.size(); ++number) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const auto tokens = splitTokens(text.substr(pos, end - pos));
    pos = end + 1;
    if (tokens.empty())
      continue;
    if (row == points)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << number << ": more data rows than POINTS = "
                                           << points);
    if (tokens.size() != elements)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << number << ": point " << row << " has "
                                           << tokens.size() << " values; expected " << elements
                                           << " (FIELDS " << fieldList(cloud) << ")");
    std::uint8_t* point = cloud.data.data() + row * cloud.point_step;
    std::size_t token = 0;
    for (const auto& field : cloud.fields) {
      if (field.name == "_")
        continue;
      const int size = pcl::getFieldSize(field.datatype);
      for (std::uint32_t element = 0; element < field.count; ++element, ++token)
        if (!parseToken(tokens[token], field.datatype, point + field.offset + element * size))
          PCL_TERRAIN_THROW(InvalidInput, path << ":" << number << ": '" << tokens[token]
                                               << "' is not a value of type " << pcdTypeName(field)
                                               << " for field '" << field.name << "'");
    }
    ++row;
  }
  if (row != points)
    PCL_TERRAIN_THROW(InvalidInput, path << ": " << row << " data rows; expected POINTS = " << points
                                         << " (truncated?)");
}

/** Rejects a header whose counts the file cannot hold, before pcl::PCDReader::readHeader sizes
 * (and zero-fills) its buffer from them: a 200-byte file claiming POINTS 1e9 would take 16 GB.
 * PCL's buffer is thus bounded by 1 MiB or a small multiple of the file's size. */
void
checkHeaderClaims(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
  const auto header = scanHeader(bytes);
  if (header.find("FIELDS") == header.end())
    PCL_TERRAIN_THROW(InvalidInput, path << no_fields_line);
  const auto data = header.find("DATA");
  if (data == header.end())
    PCL_TERRAIN_THROW(InvalidInput, path << no_data_line);
  // PCL sizes its buffer at every POINTS line, not only the last: POINTS 10^9 then POINTS 1 took
  // 16 GB. A valid header has each keyword once.
  for (const auto& [keyword, line] : header)
    if (line.earlier_number != 0)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line.number << ": a second " << keyword << " line (the first is line "
                                           << line.earlier_number << "); expected each header keyword once");
  // PCL reads any other kind as ascii or binary (by prefix) and sizes its buffer from the claims
  // before the kind could be refused afterwards (DATA binaryish, POINTS 10^9: 16 GB).
  const std::string kind = data->second.tokens.empty() ? "" : data->second.tokens[0];
  if (kind.empty())
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << data->second.number << ": DATA without a kind; expected ascii, binary or binary_compressed");
  if (kind != "ascii" && kind != "binary" && kind != "binary_compressed")
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << data->second.number << ": DATA '" << kind
                                         << "'; expected ascii, binary or binary_compressed");
  auto count = [&](const char* keyword) -> std::uint64_t {
    const auto line = header.find(keyword);
    if (line == header.end() || line->second.tokens.empty())
      return 0;
    const std::string& token = line->second.tokens[0];
    std::uint64_t value = 0;
    const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
    if (result.ec != std::errc() || result.ptr != token.data() + token.size())
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line->second.number << ": " << keyword << " '" << token
                                           << "'; expected a non-negative integer");
    return value;
  };
  const std::uint64_t points = std::max(count("POINTS"), count("WIDTH") * std::max<std::uint64_t>(count("HEIGHT"), 1));
  // Bytes and values per point, as PCL sizes its buffer: SIZE x COUNT of each field, in int
  // arithmetic that a size beyond 8 bytes, a negative or a huge entry wraps into gigabytes
  // (found by fuzz_pcd, corpus pcd/size_beyond_int). Such a field is invalid anyway: refused here.
  const std::vector<std::string>& fields = header.at("FIELDS").tokens;
  const auto entry = [&](const char* keyword, std::size_t f, bool (*valid)(std::uint64_t),
                         const char* expected) -> std::uint64_t {
    const auto line = header.find(keyword);
    if (line == header.end() || f >= line->second.tokens.size())
      return 1; // a missing entry is left to PCL's own diagnosis
    const std::string& token = line->second.tokens[f];
    std::uint64_t value = 0;
    const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
    if (result.ec != std::errc() || result.ptr != token.data() + token.size() || !valid(value))
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line->second.number << ": " << keyword << " '" << token
                                           << "' of field '" << fields[f] << "'; expected " << expected);
    return value;
  };
  std::uint64_t point_bytes = 0, values = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const std::uint64_t size = entry("SIZE", f, [](std::uint64_t v) { return v == 1 || v == 2 || v == 4 || v == 8; },
                                     "1, 2, 4 or 8 bytes");
    const std::uint64_t elements = entry("COUNT", f, [](std::uint64_t v) { return v >= 1 && v <= std::numeric_limits<std::int32_t>::max(); },
                                         "a count from 1 to 2147483647");
    point_bytes += size * elements;
    values += elements;
  }
  // Small claims are left to the row counts and truncation figures further on.
  constexpr std::uint64_t small_claim_bytes = 1u << 20;
  if (points <= small_claim_bytes / std::max<std::uint64_t>(point_bytes, 1))
    return;
  const std::uint64_t available = bytes.size() - std::min(data->second.end, bytes.size());
  // An ASCII value takes at least one character and a separator; LZF expands at most 88-fold
  // (a 3-byte back-reference copies 264 bytes).
  constexpr std::uint64_t lzf_max_expansion = 88;
  const std::string claim = path + ": header claims " + std::to_string(points) + " points";
  if (kind == "ascii")
    requireCountFits(points, 2 * std::max<std::uint64_t>(values, 1), available + 1, claim + " of " + std::to_string(values) + " values");
  else if (kind == "binary")
    requireCountFits(points, std::max<std::uint64_t>(point_bytes, 1), available, claim + " of " + std::to_string(point_bytes) + " bytes");
  else
    requireCountFits(points, std::max<std::uint64_t>(point_bytes, 1), available * lzf_max_expansion,
                     claim + " of " + std::to_string(point_bytes) + " bytes, and the " + std::to_string(available) +
                         " compressed bytes decompress to at most " + std::to_string(available * lzf_max_expansion));
}

RawCloud
readPcd(const std::string& path)
{
  const std::vector<std::uint8_t> bytes = readBytes(path, "cloud");
  checkHeaderClaims(path, bytes);
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int data_type = 0;
  unsigned int data_idx = 0;
  int header_result = -1;
  try {
    header_result = reader.readHeader(path, cloud, origin, orientation, version, data_type, data_idx);
  }
  catch (const std::out_of_range&) {
    // PCL indexes some header lines with vector::at(): such a header throws instead of failing
    // (found by fuzz_pcd, corpus pcd/readheader_out_of_range).
  }
  if (header_result < 0)
    PCL_TERRAIN_THROW(InvalidInput, path << diagnoseHeader(bytes));
  // PCL accepts a header without FIELDS (any text file) and then crashes reading it.
  if (cloud.fields.empty())
    PCL_TERRAIN_THROW(InvalidInput, path << no_fields_line);
  const auto header = scanHeader(bytes);
  const auto data_line = header.find("DATA");
  if (data_line == header.end() || data_idx == 0)
    PCL_TERRAIN_THROW(InvalidInput, path << no_data_line);
  const std::string kind = data_line->second.tokens[0]; // one of the three (checkHeaderClaims)

  for (const auto& field : cloud.fields)
    if (pcl::getFieldSize(field.datatype) == 0 || field.count == 0)
      PCL_TERRAIN_THROW(InvalidInput, path << ": field '" << field.name
                                           << "' has an invalid SIZE/TYPE/COUNT; expected "
                                              "TYPE I, U or F with SIZE 1, 2, 4 or 8 and COUNT >= 1");
  std::array<const pcl::PCLPointField*, 4> xyzi{};
  const std::array<const char*, 4> required{"x", "y", "z", "intensity"};
  for (std::size_t i = 0; i < required.size(); ++i) {
    xyzi[i] = findField(cloud, required[i]);
    if (xyzi[i] == nullptr)
      PCL_TERRAIN_THROW(InvalidInput, path << ": no field '" << required[i] << "' (FIELDS "
                                           << fieldList(cloud)
                                           << "); expected x y z intensity: pcl_terrain needs "
                                              "the LiDAR intensity");
    if (xyzi[i]->count != 1)
      PCL_TERRAIN_THROW(InvalidInput, path << ": field '" << required[i] << "' has COUNT "
                                           << xyzi[i]->count << "; expected 1");
  }
  const pcl::PCLPointField* label = findField(cloud, "label");
  if (label != nullptr) {
    const char type = pcl::getFieldType(label->datatype);
    if ((type != 'I' && type != 'U') || label->count != 1)
      PCL_TERRAIN_THROW(InvalidInput, path << ": field 'label' is TYPE " << pcdTypeName(*label)
                                           << " COUNT " << label->count
                                           << "; expected an integer id (TYPE U 4, COUNT 1)");
  }

  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  const std::size_t body_bytes = points * cloud.point_step;
  const std::size_t available = bytes.size() - std::min<std::size_t>(data_idx, bytes.size());
  if (kind == "ascii") {
    parseAsciiBody(path, bytes, data_idx, cloud);
  }
  else if (kind == "binary") {
    if (available < body_bytes)
      PCL_TERRAIN_THROW(InvalidInput, path << ": binary data truncated: " << available
                                           << " bytes after the header; expected " << body_bytes
                                           << " (" << points << " points x " << cloud.point_step
                                           << " bytes)");
    cloud.data.assign(bytes.begin() + data_idx, bytes.begin() + static_cast<std::ptrdiff_t>(data_idx + body_bytes));
  }
  else if (points > 0) {
    // binary_compressed: uint32 compressed size, uint32 uncompressed size, LZF data. Checked here
    // so that a truncated file gets figures, not PCL's "corrupted" log line.
    if (available < 8)
      PCL_TERRAIN_THROW(InvalidInput, path << ": binary_compressed data truncated: " << available
                                           << " bytes after the header; expected at least 8");
    const std::uint32_t compressed = littleEndianUint32(bytes.data() + data_idx);
    const std::uint32_t uncompressed = littleEndianUint32(bytes.data() + data_idx + 4);
    if (uncompressed != body_bytes)
      PCL_TERRAIN_THROW(InvalidInput, path << ": binary_compressed data holds " << uncompressed
                                           << " bytes uncompressed; expected " << body_bytes << " ("
                                           << points << " points x " << cloud.point_step << " bytes)");
    if (available - 8 < compressed)
      PCL_TERRAIN_THROW(InvalidInput, path << ": binary_compressed data truncated: "
                                           << available - 8 << " bytes of compressed data; expected "
                                           << compressed);
    pcl::PCLPointCloud2 decoded;
    if (reader.read(path, decoded, origin, orientation, version) < 0 || decoded.data.size() != body_bytes)
      PCL_TERRAIN_THROW(InvalidInput, path << ": binary_compressed data is corrupt (LZF "
                                              "decompression failed)");
    cloud.data = std::move(decoded.data);
  }

  RawCloud raw;
  auto& out = *raw.cloud;
  out.points.resize(points);
  out.width = cloud.width;
  out.height = cloud.height;
  out.sensor_origin_ = origin;
  out.sensor_orientation_ = orientation;
  if (label != nullptr) {
    raw.has_ids = true;
    raw.ids.resize(points);
    raw.default_label_map = "fx6sim";
  }
  for (std::size_t i = 0; i < points; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    pcl::PointXYZI& p = out.points[i];
    p.x = static_cast<float>(numericValue(point + xyzi[0]->offset, xyzi[0]->datatype));
    p.y = static_cast<float>(numericValue(point + xyzi[1]->offset, xyzi[1]->datatype));
    p.z = static_cast<float>(numericValue(point + xyzi[2]->offset, xyzi[2]->datatype));
    p.intensity = static_cast<float>(numericValue(point + xyzi[3]->offset, xyzi[3]->datatype));
    if (label != nullptr)
      raw.ids[i] = labelValue(point + label->offset, label->datatype);
  }
  return raw;
}

std::string
lowerCaseExtension(const std::string& path)
{
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace

LabeledCloud
readCloud(const std::string& path, const CloudReadOptions& options)
{
  check::greater("pcl_terrain::io::readCloud", "intensity_scale", options.intensity_scale, 0.0f);
  // An explicit map is resolved first, so that a bad option fails before any file is read.
  std::optional<LabelMap> label_map;
  if (!options.label_map.empty())
    label_map = LabelMap::resolve(options.label_map);

  std::error_code error;
  if (!fs::exists(path, error))
    PCL_TERRAIN_THROW(IoError, path << ": cannot open cloud ("
                                    << (error ? error.message() : "No such file or directory") << ")");
  const std::string extension = lowerCaseExtension(path);
  RawCloud raw;
  if (extension == ".pcd")
    raw = readPcd(path);
  else if (extension == ".bin")
    raw = readBin(path);
  else
    PCL_TERRAIN_THROW(InvalidInput, path << ": unknown extension '" << extension
                                         << "'; supported: " << supported_extensions);

  std::string label_file = options.label_file;
  if (label_file.empty() && extension == ".bin")
    label_file = findLabelFile(path);
  if (!label_file.empty()) {
    readLabelFile(label_file, path, raw);
    raw.has_ids = true;
    raw.default_label_map = "semantickitti";
    PCL_DEBUG("[pcl_terrain::io::readCloud] %s: labels from %s\n", path.c_str(), label_file.c_str());
  }

  LabeledCloud result;
  result.cloud = raw.cloud;
  result.source = path;
  result.instances = std::move(raw.instances);
  if (!label_map && raw.has_ids)
    label_map = LabelMap::builtin(raw.default_label_map);
  if (label_map)
    result.class_names = label_map->classNames();
  if (raw.has_ids) {
    result.labels.resize(raw.ids.size());
    std::transform(raw.ids.begin(), raw.ids.end(), result.labels.begin(), [&](std::int64_t id) {
      return id < 0 ? no_class : label_map->classOf(static_cast<std::uint32_t>(id));
    });
  }

  bool dense = true;
  for (std::size_t i = 0; i < result.cloud->size(); ++i) {
    auto& point = (*result.cloud)[i];
    // NaN is PCL's mark of a point without a return; an infinite coordinate or the intensity of
    // a real point that is not a number is corruption.
    if (std::isinf(point.x) || std::isinf(point.y) || std::isinf(point.z) ||
        (isFinite(point) && !std::isfinite(point.intensity)))
      PCL_TERRAIN_THROW(InvalidInput, path << ": point " << i << " is (" << point.x << ", " << point.y << ", "
                                           << point.z << ") with intensity " << point.intensity
                                           << "; expected finite values, or NaN coordinates for no return");
    point.intensity *= options.intensity_scale;
    dense = dense && isFinite(point);
  }
  result.cloud->is_dense = dense;
  return result;
}

} // namespace pcl_terrain::io
