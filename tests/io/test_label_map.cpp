// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <scratch_directory.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/label_map.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace {

using pcl_terrain::no_class;
using pcl_terrain::io::LabelMap;
using pcl_terrain_test::errorMessage;

/** The message of the InvalidParameter that parsing `yaml` as `bad.yaml` throws. */
std::string
parseError(const std::string& yaml)
{
  return errorMessage<pcl_terrain::InvalidParameter>([&] { LabelMap::fromString(yaml, "bad.yaml"); });
}

/** A file in a scratch directory of its own, removed when the test ends. */
class TempFile {
public:
  TempFile(const std::string& name, const std::string& text) : path_(directory_.file(name))
  {
    std::ofstream(path_) << text;
  }

  const std::string&
  path() const
  {
    return path_;
  }

private:
  pcl_terrain_test::ScratchDirectory directory_;
  std::string path_;
};

const char* const valid_map = "classes: [road, grass, obstacle]\n"
                              "labels:\n"
                              "  40: road\n"
                              "  60: road\n"
                              "  3: grass\n"
                              "  4294967295: obstacle\n";

} // namespace

TEST(LabelMap, ParsesClassesAndLabels)
{
  const LabelMap map = LabelMap::fromString(valid_map, "test.yaml");
  EXPECT_EQ(map.classNames(), (std::vector<std::string>{"road", "grass", "obstacle"}));
  EXPECT_EQ(map.classOf(40), 0);
  EXPECT_EQ(map.classOf(60), 0);
  EXPECT_EQ(map.classOf(3), 1);
  EXPECT_EQ(map.classOf(4294967295u), 2);
  EXPECT_EQ(map.classIndex("grass"), 1);
  EXPECT_EQ(map.classIndex("sky"), no_class);
  EXPECT_EQ(map.source(), "test.yaml");
}

TEST(LabelMap, HundredThousandClassesOnOneLineLoad)
{
  // Every class was looked up in a list of all before it: 100 000 classes hung (issue 15).
  constexpr int classes = 100000;
  std::string yaml = "classes: [";
  for (int k = 0; k < classes; ++k)
    yaml += (k ? ", c" : "c") + std::to_string(k);
  yaml += "]\nlabels: {";
  for (int k = 0; k < classes; ++k)
    yaml += (k ? ", " : "") + std::to_string(k) + ": c" + std::to_string(classes - 1 - k);
  yaml += "}\n";
  const LabelMap map = LabelMap::fromString(yaml, "big.yaml");
  ASSERT_EQ(map.classNames().size(), static_cast<std::size_t>(classes));
  EXPECT_EQ(map.classOf(0), classes - 1);
  EXPECT_EQ(map.classOf(classes - 1), 0);
  EXPECT_EQ(map.classIndex("c12345"), 12345);
  const std::string twice = "classes: [a, b, a]\nlabels: {1: a}\n";
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { LabelMap::fromString(twice, "t.yaml"); })
                .find("t.yaml:1: classes: 'a' is listed twice (first at line 1); expected distinct class names"),
            std::string::npos);
}

TEST(LabelMap, UnlistedIdsMapToNoClass)
{
  const LabelMap map = LabelMap::fromString(valid_map, "test.yaml");
  for (const std::uint32_t id : {0u, 1u, 39u, 41u, 65536u + 40u})
    EXPECT_EQ(map.classOf(id), no_class) << id;
}

TEST(LabelMap, DefaultConstructedIsEmpty)
{
  const LabelMap map;
  EXPECT_TRUE(map.classNames().empty());
  EXPECT_EQ(map.classOf(0), no_class);
}

TEST(LabelMap, BuiltinNamesAreSorted)
{
  EXPECT_EQ(LabelMap::builtinNames(), (std::vector<std::string>{"fx6sim", "rellis3d", "semantickitti", "semantickitti_objects"}));
}

TEST(LabelMap, EveryBuiltinParsesAndMapsIntoItsClasses)
{
  for (const auto& name : LabelMap::builtinNames()) {
    const LabelMap map = LabelMap::builtin(name);
    EXPECT_FALSE(map.classNames().empty()) << name;
    EXPECT_EQ(map.source(), name + " (built-in)");
    for (std::uint32_t id = 0; id < 1024; ++id) {
      const int index = map.classOf(id);
      EXPECT_TRUE(index == no_class || (index >= 0 && index < static_cast<int>(map.classNames().size())))
          << name << " id " << id;
    }
  }
}

TEST(LabelMap, SemanticKittiGroundClasses)
{
  const LabelMap map = LabelMap::builtin("semantickitti");
  const auto name = [&](std::uint32_t id) {
    const int index = map.classOf(id);
    return index == no_class ? std::string("-") : map.classNames()[static_cast<std::size_t>(index)];
  };
  EXPECT_EQ(name(40), "road");
  EXPECT_EQ(name(60), "road"); // lane-marking
  EXPECT_EQ(name(48), "sidewalk");
  EXPECT_EQ(name(44), "parking");
  EXPECT_EQ(name(72), "terrain");
  EXPECT_EQ(name(49), "terrain");
  EXPECT_EQ(name(70), "vegetation");
  EXPECT_EQ(name(10), "obstacle");
  EXPECT_EQ(name(255), "obstacle");
  EXPECT_EQ(name(0), "-");
  EXPECT_EQ(name(1), "-");
}

TEST(LabelMap, Rellis3dAndFx6simClasses)
{
  const LabelMap rellis = LabelMap::builtin("rellis3d");
  EXPECT_EQ(rellis.classOf(3), rellis.classIndex("grass"));
  EXPECT_EQ(rellis.classOf(23), rellis.classIndex("concrete"));
  EXPECT_EQ(rellis.classOf(33), rellis.classIndex("mud"));
  EXPECT_EQ(rellis.classOf(31), rellis.classIndex("puddle"));
  EXPECT_EQ(rellis.classOf(19), rellis.classIndex("obstacle"));
  EXPECT_EQ(rellis.classOf(0), no_class);
  EXPECT_EQ(rellis.classOf(7), no_class); // sky
  const LabelMap fx6 = LabelMap::builtin("fx6sim");
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(fx6.classOf(static_cast<std::uint32_t>(i)), i);
  EXPECT_EQ(fx6.classNames()[5], "obstacle");
}

TEST(LabelMap, ResolveBuiltinNameAndFile)
{
  EXPECT_EQ(LabelMap::resolve("rellis3d").classNames(), LabelMap::builtin("rellis3d").classNames());
  const TempFile file("resolve.yaml", valid_map);
  const LabelMap map = LabelMap::resolve(file.path());
  EXPECT_EQ(map.classOf(3), 1);
  EXPECT_EQ(map.source(), file.path());
}

TEST(LabelMap, UnknownBuiltinIsInvalidParameterListingNames)
{
  const std::string message = errorMessage<pcl_terrain::InvalidParameter>([] { LabelMap::builtin("kitti"); });
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "'kitti'", message);
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "fx6sim, rellis3d, semantickitti", message);
}

TEST(LabelMap, ResolveRejectsUnknownNameAndEmpty)
{
  const std::string message =
      errorMessage<pcl_terrain::InvalidParameter>([] { LabelMap::resolve("semantic_kitti"); });
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "'semantic_kitti' is neither a built-in map nor a file", message);
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "label map = ''",
                      errorMessage<pcl_terrain::InvalidParameter>([] { LabelMap::resolve(""); }));
}

TEST(LabelMap, MissingFileIsIoErrorNamingIt)
{
  const std::string path = "/nonexistent/pcl_terrain/labels.yaml";
  EXPECT_PRED_FORMAT2(testing::IsSubstring, path,
                      errorMessage<pcl_terrain::IoError>([&] { LabelMap::fromFile(path); }));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, path,
                      errorMessage<pcl_terrain::IoError>([&] { LabelMap::resolve(path); }));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "is a directory", errorMessage<pcl_terrain::IoError>([] {
                        LabelMap::fromFile(std::filesystem::temp_directory_path().string());
                      }));
}

TEST(LabelMap, FileErrorsNameTheFileAndLine)
{
  const TempFile file("typo.yaml", "classes: [road]\nlabels:\n  40: raod\n");
  const std::string message =
      errorMessage<pcl_terrain::InvalidParameter>([&] { LabelMap::fromFile(file.path()); });
  EXPECT_PRED_FORMAT2(testing::IsSubstring, file.path() + ":3:", message);
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "'raod'", message);
}

namespace {

/** A label map that must be rejected, and what the message must say (`bad.yaml:LINE: …`). */
struct BadMap {
  const char* name;
  const char* yaml;
  std::vector<std::string> parts;
};

const BadMap bad_maps[] = {
    {"UnknownTopLevelKey", "classes: [road]\nlabels: {40: road}\ncolours: {road: grey}\n",
     {"bad.yaml:3: unknown key 'colours'; expected 'classes' or 'labels'"}},
    {"RepeatedTopLevelKey", "classes: [road]\nlabels: {40: road}\nclasses: [grass]\n",
     {"bad.yaml:3: key 'classes' is given twice"}},
    {"MissingLabels", "classes: [road]\n", {"bad.yaml:1: missing key 'labels'"}},
    {"MissingClasses", "labels: {40: road}\n", {"bad.yaml:1: missing key 'classes'"}},
    {"EmptyDocument", "", {"bad.yaml: empty label map"}},
    {"DocumentIsSequence", "[road, grass]\n", {"bad.yaml:1: the document is a sequence"}},
    {"ClassesIsScalar", "labels: {40: road}\nclasses: road\n",
     {"bad.yaml:2: 'classes' is a scalar; expected a sequence of class names"}},
    {"ClassesIsEmpty", "classes: []\nlabels: {}\n", {"bad.yaml:1: 'classes' is empty"}},
    {"ClassIsNull", "classes:\n  - road\n  -\nlabels: {}\n", {"bad.yaml:1: classes[1] is null"}},
    {"ClassesIsNull", "classes:\nlabels: {}\n", {"bad.yaml:1: 'classes' is null"}},
    {"LabelValueIsNull", "classes: [road]\nlabels:\n  40:\n  60: road\n", {"bad.yaml:3: labels: 40 is null"}},
    {"DuplicateClass", "classes:\n  - road\n  - grass\n  - road\nlabels: {}\n",
     {"bad.yaml:4: classes: 'road' is listed twice (first at line 2)"}},
    {"LabelsIsSequence", "classes: [road]\nlabels: [40, road]\n",
     {"bad.yaml:2: 'labels' is a sequence; expected a map"}},
    {"LabelValueIsMap", "classes: [road]\nlabels:\n  40: road\n  60: {name: road}\n",
     {"bad.yaml:4: labels: 60 is a map; expected a class name, one of [road]"}},
    {"UnknownClass", "classes: [road, grass]\nlabels:\n  40: road\n  72: terrain\n",
     {"bad.yaml:4: labels: 72: 'terrain' is not in classes; expected one of [road, grass]"}},
    {"WordKey", "classes: [road]\nlabels:\n  forty: road\n", {"bad.yaml:3: labels: key 'forty' is not a label id"}},
    {"FloatKey", "classes: [road]\nlabels:\n  4.0: road\n", {"bad.yaml:3: labels: key '4.0' is not a label id"}},
    {"NegativeKey", "classes: [road]\nlabels:\n  -1: road\n", {"bad.yaml:3: labels: key '-1' is not a label id"}},
    {"HexKey", "classes: [road]\nlabels:\n  0x28: road\n", {"bad.yaml:3: labels: key '0x28' is not a label id"}},
    {"OctalLookingKey", "classes: [road]\nlabels:\n  040: road\n", {"bad.yaml:3: labels: key '040'"}},
    {"KeyAboveUint32", "classes: [road]\nlabels:\n  4294967296: road\n",
     {"bad.yaml:3: labels: key '4294967296' is not a label id; expected a decimal integer in [0, 4294967295]"}},
    {"PlusSignKey", "classes: [road]\nlabels:\n  +40: road\n", {"bad.yaml:3: labels: key '+40'"}},
    {"EmptyKey", "classes: [road]\nlabels:\n  '': road\n", {"bad.yaml:3: labels: key ''"}},
    {"SequenceKey", "classes: [road]\nlabels:\n  [40]: road\n", {"bad.yaml:3: labels: key a sequence"}},
    {"DuplicateId", "classes: [road]\nlabels:\n  40: road\n  40: road\n",
     {"bad.yaml:4: labels: id 40 is listed twice (first at line 3)"}},
    {"YamlSyntax", "classes: [road\nlabels:\n  40: road\n", {"bad.yaml:", "invalid YAML"}},
};

/** Test names and failure messages show the case's name, not its bytes. */
void
PrintTo(const BadMap& bad, std::ostream* out)
{
  *out << bad.name;
}

class LabelMapRejects : public ::testing::TestWithParam<BadMap> {};

} // namespace

TEST_P(LabelMapRejects, WithFileLineAndKey)
{
  const std::string message = parseError(GetParam().yaml);
  for (const auto& part : GetParam().parts)
    EXPECT_PRED_FORMAT2(testing::IsSubstring, part, message);
}

INSTANTIATE_TEST_SUITE_P(LabelMap,
                         LabelMapRejects,
                         ::testing::ValuesIn(bad_maps),
                         [](const ::testing::TestParamInfo<BadMap>& param_info) { return param_info.param.name; });
