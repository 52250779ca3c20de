// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <functional>
#include <string>

namespace pcl_terrain::io {

/** \brief Writes a file so that it is either complete or absent: never half-written.
 * \details `write` is called with a temporary path in the target's directory (same extension,
 * so that format-by-extension writers such as cv::imwrite work); when it returns, the file is
 * renamed over `path`. If `write` throws, or the rename fails, the temporary file is removed and
 * any previous file at `path` is left untouched.
 * \param[in] path the final path; its directory must exist
 * \param[in] write writes the complete file to the path it is given
 * \throws IoError if the rename fails; whatever `write` throws
 * \ingroup io
 */
void
writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

/** \brief Writes `text` to `path` atomically (see writeAtomically()).
 * \throws IoError if the file cannot be written
 */
void
writeTextAtomically(const std::string& path, const std::string& text);

} // namespace pcl_terrain::io
