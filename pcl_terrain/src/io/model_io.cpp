// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/model_io.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

namespace pcl_terrain::io {

namespace {

constexpr char magic[8] = {'P', 'C', 'L', 'T', 'F', 'R', 'S', 'T'};
constexpr const char* spatial_section = "spatial";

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
  /** A count of items of at least `item_bytes` each, bounded by the bytes left before allocating. */
  std::uint32_t
  count(const char* what, std::size_t item_bytes)
  {
    const auto n = get<std::uint32_t>(what);
    requireCountFits(n, item_bytes, end_ - at_, source_ + ": corrupt model file: " + what);
    return n;
  }
  std::string
  getString(const char* what)
  {
    const std::uint32_t size = count(what, 1);
    need(size, what);
    std::string text = bytes_.substr(at_, size);
    at_ += size;
    return text;
  }
  std::vector<std::string>
  getStrings(const char* what)
  {
    std::vector<std::string> texts(count(what, sizeof(std::uint32_t)));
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

/** The spatial model as YAML, readable in the file with `strings`. */
std::string
spatialToYaml(const crf::SpatialModel& model)
{
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "energy" << YAML::Value << (model.energy == crf::PairwiseEnergy::contrast ? "eq_5_1" : "eq_5_2");
  out << YAML::Key << "appearance" << YAML::Value << crf::appearanceName(model.appearance);
  out << YAML::Key << "neighbourhood" << YAML::Value << static_cast<int>(model.neighbourhood);
  out << YAML::Key << "lambda" << YAML::Value << model.lambda;
  out << YAML::Key << "beta" << YAML::Value << model.beta;
  out << YAML::Key << "adjacency" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "conditional" << YAML::Value << YAML::BeginSeq;
  for (Eigen::Index a = 0; a < model.adjacency.conditional.rows(); ++a) {
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index b = 0; b < model.adjacency.conditional.cols(); ++b)
      out << model.adjacency.conditional(a, b);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::Key << "prior" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < model.adjacency.prior.size(); ++k)
    out << model.adjacency.prior(k);
  out << YAML::EndSeq << YAML::EndMap;
  const crf::AnnealingParameters& annealing = model.annealing;
  out << YAML::Key << "annealing" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "initial_temperature" << YAML::Value << annealing.initial_temperature;
  out << YAML::Key << "cooling" << YAML::Value << annealing.cooling;
  out << YAML::Key << "max_iterations" << YAML::Value << annealing.max_iterations;
  out << YAML::Key << "threshold" << YAML::Value << annealing.threshold;
  out << YAML::Key << "random_order" << YAML::Value << annealing.random_order;
  out << YAML::Key << "seed" << YAML::Value << annealing.seed;
  out << YAML::EndMap << YAML::EndMap;
  return out.c_str();
}

/** Reads the spatial section's keys with messages naming the key (yaml-cpp's own say "bad
 * conversion" or "invalid node" and nothing else). */
class SpatialSectionReader {
public:
  explicit SpatialSectionReader(const std::string& source) : source_(source) {}

  /** The mapping under `key` of `map` (the root for an empty key), with no keys but `known`. */
  YAML::Node
  section(const YAML::Node& map, const char* key, std::initializer_list<const char*> known) const
  {
    const YAML::Node node = *key != '\0' ? child(map, key) : map;
    if (!node.IsMap())
      fail(std::string(*key != '\0' ? key : "the section") + " is not a mapping of keys");
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return name == k; }))
        fail("unknown key '" + name + "' in " + (*key != '\0' ? key : "the section"));
    }
    return node;
  }

  template <typename T>
  T
  value(const YAML::Node& map, const char* key, const char* expected) const
  {
    const YAML::Node node = child(map, key);
    try {
      return node.as<T>();
    }
    catch (const YAML::Exception&) {
      fail(std::string("'") + key + "' is not " + expected);
    }
  }

  [[noreturn]] void
  fail(const std::string& what) const
  {
    PCL_TERRAIN_THROW(InvalidInput, source_ << ": spatial section: " << what);
  }

private:
  YAML::Node
  child(const YAML::Node& map, const char* key) const
  {
    const YAML::Node node = map[key];
    if (!node)
      fail(std::string("missing key '") + key + "'");
    return node;
  }

  const std::string& source_;
};

crf::SpatialModel
spatialFromYaml(const std::string& text, int classes, const std::string& source)
{
  const SpatialSectionReader in(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& error) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt spatial section: " << error.what());
  }
  in.section(root, "", {"energy", "appearance", "neighbourhood", "lambda", "beta", "adjacency", "annealing"});
  crf::SpatialModel model;
  const auto energy = in.value<std::string>(root, "energy", "a string");
  if (energy != "eq_5_1" && energy != "eq_5_2")
    in.fail("energy '" + energy + "'; expected eq_5_1 or eq_5_2");
  model.energy = energy == "eq_5_1" ? crf::PairwiseEnergy::contrast : crf::PairwiseEnergy::adjacency;
  try {
    model.appearance = crf::appearanceFromName(in.value<std::string>(root, "appearance", "a string"));
  }
  catch (const InvalidParameter& error) {
    in.fail(error.message());
  }
  const int neighbourhood = in.value<int>(root, "neighbourhood", "an integer");
  if (neighbourhood != 4 && neighbourhood != 8)
    in.fail("neighbourhood " + std::to_string(neighbourhood) + "; expected 4 or 8");
  model.neighbourhood = static_cast<crf::Neighbourhood>(neighbourhood);
  model.lambda = in.value<double>(root, "lambda", "a number");
  model.beta = in.value<double>(root, "beta", "a number");
  const YAML::Node adjacency = in.section(root, "adjacency", {"conditional", "prior"});
  const auto rows = in.value<std::vector<std::vector<double>>>(adjacency, "conditional", "a list of rows of numbers");
  const auto prior = in.value<std::vector<double>>(adjacency, "prior", "a list of numbers");
  model.adjacency.conditional.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(prior.size()));
  for (std::size_t a = 0; a < rows.size(); ++a) {
    if (rows[a].size() != prior.size())
      in.fail("adjacency row " + std::to_string(a) + " has " + std::to_string(rows[a].size()) + " entries for " +
              std::to_string(prior.size()) + " classes");
    for (std::size_t b = 0; b < prior.size(); ++b)
      model.adjacency.conditional(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = rows[a][b];
  }
  model.adjacency.prior = Eigen::Map<const Eigen::VectorXd>(prior.data(), static_cast<Eigen::Index>(prior.size()));
  const YAML::Node annealing =
      in.section(root, "annealing", {"initial_temperature", "cooling", "max_iterations", "threshold", "random_order", "seed"});
  model.annealing.initial_temperature = in.value<double>(annealing, "initial_temperature", "a number");
  model.annealing.cooling = in.value<double>(annealing, "cooling", "a number");
  model.annealing.max_iterations = in.value<int>(annealing, "max_iterations", "an integer");
  model.annealing.threshold = in.value<double>(annealing, "threshold", "a number");
  model.annealing.random_order = in.value<bool>(annealing, "random_order", "true or false");
  model.annealing.seed = in.value<std::uint32_t>(annealing, "seed", "an unsigned integer");
  try {
    model.validate(classes);
  }
  catch (const InvalidParameter& error) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": invalid spatial section: " << error.message());
  }
  return model;
}

/** Class names name the rows of every output: each must be there and differ from the others. */
void
requireDistinctClassNames(const std::vector<std::string>& names, const std::string& source)
{
  std::map<std::string, std::size_t> first; // not quadratic: a corrupt file may hold many names
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k].empty())
      PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: class " << k << " has an empty name");
    const auto [it, inserted] = first.emplace(names[k], k);
    if (!inserted)
      PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: classes " << it->second << " and " << k
                                             << " are both named '" << names[k] << "'");
  }
}

} // namespace

std::uint64_t
modelChecksum(const char* data, std::size_t size) noexcept
{
  std::uint64_t hash = 14695981039346656037ull; // FNV-1a 64-bit
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<std::uint8_t>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string
modelToBytes(const TerrainModel& model)
{
  const RandomForest& forest = model.forest;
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
  out.put(static_cast<std::uint32_t>(model.spatial ? 1 : 0));
  if (model.spatial) {
    out.putString(spatial_section);
    out.putString(spatialToYaml(*model.spatial));
  }
  out.put(modelChecksum(out.bytes().data(), out.bytes().size()));
  return std::move(out.bytes());
}

TerrainModel
modelFromBytes(const std::string& bytes, const std::string& source)
{
  if (bytes.size() < sizeof(magic) || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
    PCL_TERRAIN_THROW(InvalidInput, source << ": not a pcl_terrain model file (no PCLTFRST magic)");
  if (bytes.size() < sizeof(magic) + 4 + 8)
    PCL_TERRAIN_THROW(InvalidInput, source << ": model file truncated (" << bytes.size() << " bytes)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + sizeof(magic), 4);
  if (version != 1 && version != forest_format_version)
    PCL_TERRAIN_THROW(InvalidInput, source << ": model format version " << version << "; this build reads versions 1 to "
                                           << forest_format_version << " (retrain or convert the model)");
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != modelChecksum(bytes.data(), body))
    PCL_TERRAIN_THROW(InvalidInput, source << ": model file corrupt or truncated (checksum mismatch)");

  Reader in(bytes, body, source);
  in.get<std::uint64_t>("magic");
  in.get<std::uint32_t>("version");
  ModelSchema schema;
  schema.feature_set = in.getString("feature set");
  schema.feature_names = in.getStrings("feature names");
  schema.class_names = in.getStrings("class names");
  std::vector<std::int32_t> offsets(in.count("tree offsets", sizeof(std::int32_t)));
  for (auto& offset : offsets)
    offset = in.get<std::int32_t>("tree offsets");
  std::vector<RandomForest::Node> nodes(in.count("nodes", sizeof(float) + 2 * sizeof(std::int32_t)));
  for (auto& node : nodes) {
    node.threshold = in.get<float>("nodes");
    node.feature = in.get<std::int32_t>("nodes");
    node.right = in.get<std::int32_t>("nodes");
  }
  std::vector<std::pair<std::string, std::string>> sections(version == 1 ? 0 : in.count("sections", 2 * sizeof(std::uint32_t)));
  for (auto& [tag, payload] : sections) {
    tag = in.getString("section tag");
    payload = in.getString("section");
  }
  if (in.position() != body)
    PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: " << body - in.position() << " unexpected bytes");
  requireDistinctClassNames(schema.class_names, source);
  const int classes = static_cast<int>(schema.class_names.size());
  std::optional<RandomForest> forest;
  try {
    forest = RandomForest::fromNodes(std::move(nodes), std::move(offsets), std::move(schema));
  }
  catch (const InvalidInput& error) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": corrupt model file: " << error.message());
  }
  TerrainModel model{std::move(*forest), std::nullopt};
  for (const auto& [tag, payload] : sections)
    if (tag == spatial_section)
      model.spatial = spatialFromYaml(payload, classes, source);
  // Sections of later minor additions are skipped: a reader uses what it knows.
  return model;
}

std::string
forestToBytes(const RandomForest& forest)
{
  return modelToBytes({forest, std::nullopt});
}

RandomForest
forestFromBytes(const std::string& bytes, const std::string& source)
{
  return modelFromBytes(bytes, source).forest;
}

void
writeModel(const std::string& path, const TerrainModel& model)
{
  const std::string bytes = modelToBytes(model);
  writeAtomically(path, [&bytes](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
      PCL_TERRAIN_THROW(IoError, temporary << ": cannot write the model file");
  });
}

TerrainModel
readModel(const std::string& path)
{
  return modelFromBytes(readTextFile(path, "the model file"), path);
}

void
writeForest(const std::string& path, const RandomForest& forest)
{
  writeModel(path, {forest, std::nullopt});
}

RandomForest
readForest(const std::string& path)
{
  return readModel(path).forest;
}

} // namespace pcl_terrain::io
