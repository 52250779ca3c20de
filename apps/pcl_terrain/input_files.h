// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/** \brief Files named on the command line, with each folder replaced by its files whose
 * extension is one of `extensions`, sorted by name (LiDAR frames come from io::openFrameSource()).
 * \throws InvalidInput if a folder holds no such file
 */
std::vector<std::string>
expandInputs(const std::vector<std::string>& paths, const std::vector<std::string>& extensions);

/** \brief Creates an output directory (and its parents) unless it exists.
 * \throws IoError naming the directory if it cannot be created
 */
void
createOutputDirectory(const std::string& directory);

/** \brief The batch loop of the tools: for each input, prints `[i/n] input`, calls `process(i)`,
 * and on an exception reports it (prefixed with the input) through `failed(i, message)` and goes
 * on with the next input, so that one bad file loses no other.
 * \return the number of inputs that failed
 */
std::size_t
processEachInput(const std::vector<std::string>& inputs,
                 const std::function<void(std::size_t)>& process,
                 const std::function<void(std::size_t, const std::string&)>& failed);

/** \brief The message of an error while processing `input`, prefixed with the input's path unless
 * the message already names it. */
std::string
errorMessage(const std::exception& error, const std::string& input);

} // namespace pcl_terrain::apps
