// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "input_files.h"

#include <pcl_terrain/common/error.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace pcl_terrain::apps {

namespace fs = std::filesystem;

std::vector<std::string>
expandInputs(const std::vector<std::string>& paths, const std::vector<std::string>& extensions)
{
  std::vector<std::string> files;
  for (const auto& path : paths) {
    if (!fs::is_directory(path)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(path))
      if (entry.is_regular_file() &&
          std::find(extensions.begin(), extensions.end(), entry.path().extension().string()) != extensions.end())
        found.push_back(entry.path().string());
    if (found.empty()) {
      std::string list;
      for (const auto& extension : extensions)
        list += (list.empty() ? "" : ", ") + extension;
      PCL_TERRAIN_THROW(InvalidInput, path << ": folder holds no input file (" << list << ")");
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

void
createOutputDirectory(const std::string& directory)
{
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory))
    PCL_TERRAIN_THROW(IoError, directory << ": cannot create the output directory"
                                         << (error ? ": " + error.message() : std::string()));
}

std::size_t
processEachInput(const std::vector<std::string>& inputs,
                 const std::function<void(std::size_t)>& process,
                 const std::function<void(std::size_t, const std::string&)>& failed)
{
  std::size_t failures = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    std::cout << "[" << i + 1 << "/" << inputs.size() << "] " << inputs[i] << "\n" << std::flush;
    try {
      process(i);
    }
    catch (const std::exception& e) {
      const std::string message = errorMessage(e, inputs[i]);
      std::cerr << "  error: " << message << "\n";
      failed(i, message);
      ++failures;
    }
  }
  return failures;
}

std::string
errorMessage(const std::exception& error, const std::string& input)
{
  const auto* own = dynamic_cast<const Error*>(&error);
  const std::string message = own != nullptr ? own->message() : error.what();
  return message.find(input) != std::string::npos ? message : input + ": " + message;
}

} // namespace pcl_terrain::apps
