// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// What every fuzz target shares: the readers' only allowed way of refusing an input, and scratch
// files for readers that take a path.
#pragma once

#include <pcl_terrain/common/error.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace pcl_terrain_fuzz {

/** \brief The input as text. */
inline std::string
asText(const std::uint8_t* data, std::size_t size)
{
  return std::string(reinterpret_cast<const char*>(data), size);
}

/** \brief Runs `read` on one input: a pcl_terrain::Error is the reader refusing it properly; any
 * other exception (a raw std::out_of_range, std::bad_alloc, YAML::Exception …) escapes to the
 * fuzzer as a crash, as do sanitizer reports.
 */
template <typename Read>
int
refuseOnlyWithError(Read read)
{
  try {
    read();
  }
  catch (const pcl_terrain::Error&) {
  }
  return 0;
}

/** \brief A directory of this process for the files of one input, made on first use, reused by
 * every input and removed at exit, so that a path-taking reader sees regular files as on disk.
 */
class ScratchDirectory {
public:
  ScratchDirectory()
  {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/pcl_terrain_fuzz_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr)
      std::abort();
    path_ = pattern;
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory&
  operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  /** \brief The directory. */
  const std::filesystem::path&
  path() const noexcept
  {
    return path_;
  }

private:
  std::filesystem::path path_;
};

/** \brief This process's scratch directory. */
inline const std::filesystem::path&
scratchDirectory()
{
  static const ScratchDirectory directory;
  return directory.path();
}

/** \brief Writes `bytes` to `name` in the scratch directory and returns its path. */
inline std::string
writeScratchFile(const std::string& name, std::string_view bytes)
{
  const std::filesystem::path path = scratchDirectory() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
    std::abort();
  return path.string();
}

/** \brief The two files of a two-file input, split at the first `separator`; without one, all of
 * the input is the first file and the second is empty.
 */
inline std::pair<std::string_view, std::string_view>
splitInput(std::string_view input, std::string_view separator)
{
  const std::size_t at = input.find(separator);
  if (at == std::string_view::npos)
    return {input, {}};
  return {input.substr(0, at), input.substr(at + separator.size())};
}

/** \brief The files of a many-file input, split at every `separator`, in order. */
inline std::vector<std::string_view>
splitInputs(std::string_view input, std::string_view separator)
{
  std::vector<std::string_view> parts;
  for (std::size_t at = input.find(separator); at != std::string_view::npos; at = input.find(separator)) {
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + separator.size());
  }
  parts.push_back(input);
  return parts;
}

} // namespace pcl_terrain_fuzz
