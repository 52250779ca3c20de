// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace pcl_terrain::io {

// The bounds every reader applies before it allocates (docs/reliability.md), so that readers
// written later follow them too:
// - a path is opened only when it names a regular file (requireRegularFile()): a FIFO would block
//   forever, /dev/zero never ends, a folder fails deep inside the stream library;
// - a count read from a file is trusted only when the bytes left can hold that many items
//   (requireCountFits()), so that a few corrupt bytes cannot ask for gigabytes;
// - a raster sized from the extent of an input has a byte budget (requireRasterBudget());
// - an image has a pixel budget, checked on its header before it is decoded (requireImagePixels()).

/** \brief The default budget of a raster sized from an input (a world's terrain map, its
 * acceleration grids, a grid image): 2 GiB.
 * \ingroup io */
constexpr std::uint64_t default_raster_budget_bytes = std::uint64_t{2} << 30;

/** \brief The default budget of an image read as input: 64 Mpx, 16 times a 4K frame.
 * \ingroup io */
constexpr std::uint64_t default_max_image_pixels = std::uint64_t{64} << 20;

/** \brief Checks that `path` names a regular file (a symbolic link to one is fine) and returns its size.
 * \param[in] path the file
 * \param[in] what what the file is, for the message (e.g. "cloud", "model file")
 * \return the size in bytes
 * \throws IoError naming the path if it does not exist, or is a folder, FIFO, socket or device
 * \ingroup io
 */
std::uint64_t
requireRegularFile(const std::string& path, const std::string& what);

/** \brief The whole content of a regular file, read in binary.
 * \param[in] path the file
 * \param[in] what what the file is, for the message (e.g. "the world file")
 * \throws IoError naming the path and `what` if it is not a regular file (requireRegularFile()),
 * cannot be opened or cannot be read
 * \ingroup io
 */
std::string
readTextFile(const std::string& path, const std::string& what);

/** \brief Checks that `count` items of at least `item_bytes` each fit in the `bytes_left` of a file.
 * \param[in] count the count as read from the file
 * \param[in] item_bytes the smallest size one item can have in the file, > 0
 * \param[in] bytes_left the bytes of the file after the count
 * \param[in] what the file and the count, e.g. "model.forest: nodes"
 * \throws InvalidInput "what: count 1000000000 needs at least 1.2e+10 bytes but only 180 remain; …"
 * \ingroup io
 */
void
requireCountFits(std::uint64_t count, std::uint64_t item_bytes, std::uint64_t bytes_left, const std::string& what);

/** \brief Checks that a raster of `cols` × `rows` cells of `cell_bytes` fits in `budget_bytes`.
 * \param[in] cols, rows the raster's size in cells
 * \param[in] cell_bytes bytes per cell
 * \param[in] budget_bytes the budget (raster_budget_bytes unless configured)
 * \param[in] what what sizes the raster, naming the file, line and key where there is one,
 * e.g. "world.yaml:12: regions[3].polygon"
 * \throws InvalidInput "what: a raster of 10000000 × 10000000 cells of 8 bytes needs 8e+14
 * bytes; the budget is 2147483648 bytes (shrink the extent or coarsen the resolution)"
 * \ingroup io
 */
void
requireRasterBudget(double cols, double rows, std::uint64_t cell_bytes, std::uint64_t budget_bytes,
                    const std::string& what);

/** \brief The width and height an image file declares in its header, read without decoding it.
 * \details PNG (IHDR) and JPEG (the SOF segment); empty for other formats or an unreadable header.
 * \param[in] path the image file
 * \ingroup io
 */
std::optional<std::pair<std::uint32_t, std::uint32_t>>
imageHeaderSize(const std::string& path);

/** \brief Checks an image's pixel count against `max_pixels`.
 * \param[in] width, height the image size in pixels
 * \param[in] max_pixels the budget (max_image_pixels unless configured)
 * \param[in] what the image path
 * \throws InvalidInput "what: 20000 × 20000 = 400000000 pixels; expected at most 67108864
 * (raise max_image_pixels)"
 * \ingroup io
 */
void
requireImagePixels(std::uint64_t width, std::uint64_t height, std::uint64_t max_pixels, const std::string& what);

} // namespace pcl_terrain::io
