// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace cv {
class Mat;
}
namespace pcl {
struct PCLPointCloud2;
}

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

/** \brief Writes an image atomically with cv::imwrite (the format by the path's extension).
 * \param[in] path the final path, e.g. `classes.png`
 * \param[in] image the image
 * \param[in] parameters cv::imwrite's flags (e.g. the PNG strategy)
 * \throws IoError naming the path if OpenCV cannot write the image
 * \ingroup io
 */
void
writeImageAtomically(const std::string& path, const cv::Mat& image, const std::vector<int>& parameters = {});

/** \brief Writes a binary PCD file atomically.
 * \throws IoError naming the path if PCL cannot write it
 * \ingroup io
 */
void
writePcdAtomically(const std::string& path, const pcl::PCLPointCloud2& cloud);

/** \brief Writes a directory so that `directory` holds either its old content or the complete
 * new one, never a mix: `write` fills a fresh sibling directory, which then replaces `directory`
 * in one atomic exchange (renameat2 RENAME_EXCHANGE; a plain rename when there is no old one).
 * \details On any failure (`write` throws, the disk is full) the temporary directory is removed
 * and `directory` is untouched. Used for maps (saveTerrainMap() into the temporary directory).
 * \param[in] directory the directory to create or replace; its parent must exist
 * \param[in] write called with the temporary directory's path (created, empty)
 * \throws IoError naming `directory` if the temporary directory cannot be made or exchanged;
 * what `write` throws
 * \ingroup io
 */
void
writeDirectoryAtomically(const std::string& directory, const std::function<void(const std::string&)>& write);

} // namespace pcl_terrain::io
