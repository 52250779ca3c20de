// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/terrain_classes.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace pcl_terrain::io {

/** \brief Maps the raw label ids of a data set to pcl_terrain's terrain class indices.
 * \details A label map is written in YAML with exactly two keys:
 * \code{.yaml}
 * classes: [road, sidewalk, obstacle]   # output classes; the index is the position
 * labels:                               # raw id → class name (one of `classes`)
 *   40: road
 *   60: road                            # several ids may share a class
 *   48: sidewalk
 *   10: obstacle
 * \endcode
 * Ids that are not listed map to pcl_terrain::no_class (no ground truth). Parsing is strict, so
 * that a typo does not silently drop a class: an unknown or repeated top-level key, a missing
 * key, a class listed twice, an id that is not a decimal integer in [0, 2^32 − 1] (leading
 * zeros are rejected because YAML 1.1 reads them as octal), an id listed twice, a class name
 * that is not in `classes`, or a value of the wrong YAML type throws InvalidParameter with the
 * message `SOURCE:LINE: what; expected …` (LINE is 1-based).
 *
 * Built-in maps (compiled in from the YAML files in `samples/config/labels/`): `semantickitti`,
 * `rellis3d`, `fx6sim`.
 *
 * \note classOf() looks the id up as given. SemanticKITTI and RELLIS-3D `.label` values carry the
 * instance id in their upper 16 bits: pass `raw & 0xFFFF` (readCloud() does this for `.label`
 * files; the `label` field of a PCD is passed unchanged).
 * \note Thread safety: a LabelMap is immutable after construction; concurrent const use is safe.
 *
 * \code
 * const auto map = pcl_terrain::io::LabelMap::resolve("semantickitti"); // or a YAML path
 * const int road = map.classIndex("road");
 * const int cls = map.classOf(raw_label & 0xFFFFu); // == road for raw 40 or 60
 * \endcode
 * \ingroup io
 */
class LabelMap {
public:
  /** \brief An empty map: no classes, every id maps to pcl_terrain::no_class. */
  LabelMap() = default;

  /** \brief Reads a label map from a YAML file.
   * \param[in] path the YAML file; messages name it as given
   * \throws IoError if the file cannot be opened or read
   * \throws InvalidParameter if the text is not a valid label map (see the class details)
   */
  static LabelMap
  fromFile(const std::string& path);

  /** \brief Parses a label map from YAML text.
   * \param[in] yaml_text the YAML document
   * \param[in] source_name how messages name the text (a file name, `semantickitti (built-in)`)
   * \throws InvalidParameter if the text is not a valid label map (see the class details)
   */
  static LabelMap
  fromString(const std::string& yaml_text, const std::string& source_name);

  /** \brief One of the compiled-in label maps.
   * \param[in] name one of builtinNames()
   * \throws InvalidParameter if no built-in map has that name (the message lists them)
   */
  static LabelMap
  builtin(const std::string& name);

  /** \brief The names of the built-in label maps, sorted (`fx6sim`, `rellis3d`, `semantickitti`). */
  static std::vector<std::string>
  builtinNames();

  /** \brief A built-in map by name, otherwise the YAML file at that path.
   * \details A built-in name wins over a file of the same name in the working directory; write
   * `./semantickitti` to read such a file.
   * \param[in] name_or_path a built-in name or a path to a YAML label map
   * \throws InvalidParameter if `name_or_path` is empty, or is neither a built-in name nor an
   * existing file and does not look like a path (no `/`, no `.yaml`/`.yml` ending)
   * \throws IoError if it looks like a path but cannot be read
   */
  static LabelMap
  resolve(const std::string& name_or_path);

  /** \brief The output class names; a class's index is its position. */
  const std::vector<std::string>&
  classNames() const noexcept
  {
    return class_names_;
  }

  /** \brief The class index of a raw id, or pcl_terrain::no_class if the id is not listed.
   * \param[in] raw_id the id exactly as listed in the map (mask `.label` values, see the note)
   */
  int
  classOf(std::uint32_t raw_id) const
  {
    const auto it = class_of_id_.find(raw_id);
    return it == class_of_id_.end() ? no_class : it->second;
  }

  /** \brief The index of a class name, or pcl_terrain::no_class if it is not one of classNames(). */
  int
  classIndex(const std::string& class_name) const;

  /** \brief Where the map came from (file path or `NAME (built-in)`), for messages. */
  const std::string&
  source() const noexcept
  {
    return source_;
  }

private:
  std::vector<std::string> class_names_;
  std::unordered_map<std::uint32_t, int> class_of_id_;
  std::string source_;
};

} // namespace pcl_terrain::io
