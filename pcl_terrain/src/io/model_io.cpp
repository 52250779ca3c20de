// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/model_io.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace pcl_terrain::io {

namespace {

constexpr char magic[8] = {'P', 'C', 'L', 'T', 'F', 'R', 'S', 'T'};
constexpr std::uint32_t max_count = 1u << 28; // guards allocations against corrupt counts

std::uint64_t
fnv1a(const char* data, std::size_t size)
{
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<std::uint8_t>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

class Writer {
public:
  template <typename T>
  void
  put(T value)
  {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    bytes_.append(raw, sizeof(T));
  }
  void
  putString(const std::string& text)
  {
    put(static_cast<std::uint32_t>(text.size()));
    bytes_ += text;
  }
  void
  putStrings(const std::vector<std::string>& texts)
  {
    put(static_cast<std::uint32_t>(texts.size()));
    for (const auto& text : texts)
      putString(text);
  }
  std::string&
  bytes()
  {
    return bytes_;
  }

private:
  std::string bytes_;
};

class Reader {
public:
  Reader(const std::string& bytes, std::size_t end, const std::string& source)
  : bytes_(bytes), end_(end), source_(source)
  {}
  template <typename T>
  T
  get(const char* what)
  {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::uint32_t
  count(const char* what)
  {
    const auto n = get<std::uint32_t>(what);
    if (n > max_count)
      PCL_TERRAIN_THROW(InvalidInput, source_ << ": corrupt model file: " << what << " count " << n);
    return n;
  }
  std::string
  getString(const char* what)
  {
    const std::uint32_t size = count(what);
    need(size, what);
    std::string text = bytes_.substr(at_, size);
    at_ += size;
    return text;
  }
  std::vector<std::string>
  getStrings(const char* what)
  {
    std::vector<std::string> texts(count(what));
    for (auto& text : texts)
      text = getString(what);
    return texts;
  }
  std::size_t
  position() const
  {
    return at_;
  }

private:
  void
  need(std::size_t size, const char* what)
  {
    if (end_ - at_ < size)
      PCL_TERRAIN_THROW(InvalidInput, source_ << ": model file truncated while reading " << what << " (byte " << at_
                                              << " of " << end_ << ")");
  }
  const std::string& bytes_;
  std::size_t end_;
  std::size_t at_{0};
  const std::string& source_;
};

} // namespace

std::string
forestToBytes(const RandomForest& forest)
{
  Writer out;
  out.bytes().append(magic, sizeof(magic));
  out.put(forest_format_version);
  out.putString(forest.schema().feature_set);
  out.putStrings(forest.schema().feature_names);
  out.putStrings(forest.schema().class_names);
  out.put(static_cast<std::uint32_t>(forest.treeOffsets().size()));
  for (const std::int32_t offset : forest.treeOffsets())
    out.put(offset);
  out.put(static_cast<std::uint32_t>(forest.nodes().size()));
  for (const auto& node : forest.nodes()) {
    out.put(node.threshold);
    out.put(node.feature);
    out.put(node.right);
  }
  out.put(fnv1a(out.bytes().data(), out.bytes().size()));
  return std::move(out.bytes());
}

RandomForest
forestFromBytes(const std::string& bytes, const std::string& source)
{
  if (bytes.size() < sizeof(magic) || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
    PCL_TERRAIN_THROW(InvalidInput, source << ": not a pcl_terrain model file (no PCLTFRST magic)");
  if (bytes.size() < sizeof(magic) + 4 + 8)
    PCL_TERRAIN_THROW(InvalidInput, source << ": model file truncated (" << bytes.size() << " bytes)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + sizeof(magic), 4);
  if (version != forest_format_version)
    PCL_TERRAIN_THROW(InvalidInput, source << ": model format version " << version << "; this build reads version "
                                           << forest_format_version << " (retrain or convert the model)");
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != fnv1a(bytes.data(), body))
    PCL_TERRAIN_THROW(InvalidInput, source << ": model file corrupt or truncated (checksum mismatch)");

  Reader in(bytes, body, source);
  in.get<std::uint64_t>("magic");
  in.get<std::uint32_t>("version");
  ModelSchema schema;
  schema.feature_set = in.getString("feature set");
  schema.feature_names = in.getStrings("feature names");
  schema.class_names = in.getStrings("class names");
  std::vector<std::int32_t> offsets(in.count("tree offsets"));
  for (auto& offset : offsets)
    offset = in.get<std::int32_t>("tree offsets");
  std::vector<RandomForest::Node> nodes(in.count("nodes"));
  for (auto& node : nodes) {
    node.threshold = in.get<float>("nodes");
    node.feature = in.get<std::int32_t>("nodes");
    node.right = in.get<std::int32_t>("nodes");
  }
  if (in.position() != body)
    PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: " << body - in.position() << " unexpected bytes");
  try {
    return RandomForest::fromNodes(std::move(nodes), std::move(offsets), std::move(schema));
  }
  catch (const InvalidInput& error) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: " << error.message());
  }
}

void
writeForest(const std::string& path, const RandomForest& forest)
{
  const std::string bytes = forestToBytes(forest);
  writeAtomically(path, [&bytes](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
      PCL_TERRAIN_THROW(IoError, temporary << ": cannot write the model file");
  });
}

RandomForest
readForest(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open the model file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    PCL_TERRAIN_THROW(IoError, path << ": cannot read the model file");
  return forestFromBytes(buffer.str(), path);
}

} // namespace pcl_terrain::io
