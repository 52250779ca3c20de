// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/exceptions.h>

#include <sstream>
#include <string>
#include <utility>

namespace pcl_terrain {

/** \brief Base of every exception pcl_terrain throws.
 * \details Derives from pcl::PCLException, so `catch (const pcl::PCLException&)` in a PCL
 * application also catches pcl_terrain's errors. Throw through PCL_TERRAIN_THROW so that the
 * source location is recorded.
 * \ingroup common
 */
class Error : public pcl::PCLException {
public:
  /** \brief Constructs the error.
   * \param[in] message what went wrong, naming the thing, the value and what was expected
   * \param[in] file_name source file (a string literal: it is stored as a pointer)
   * \param[in] function_name function (a string literal)
   * \param[in] line_number source line
   */
  explicit Error(const std::string& message,
                 const char* file_name = nullptr,
                 const char* function_name = nullptr,
                 unsigned line_number = 0)
  : pcl::PCLException(message, file_name, function_name, line_number), message_(message)
  {}

  /** \brief The message alone, without the source location that what() prepends. */
  const std::string&
  message() const noexcept
  {
    return message_;
  }

private:
  std::string message_;
};

/** \brief A parameter is invalid on its own or in combination with others.
 * \details The message names the parameter, its value and what was expected, e.g.
 * `[pcl_terrain::TerrainGridBuilder::setCellSize] cell_size = -0.2; expected > 0`.
 * \ingroup common
 */
class InvalidParameter : public Error {
public:
  using Error::Error;

  /** \brief An error about the named parameter (e.g. `grid.cell_size`), so that a config reader
   * can point at the line that set it. */
  InvalidParameter(const std::string& message,
                   std::string parameter,
                   const char* file_name,
                   const char* function_name,
                   unsigned line_number)
  : Error(message, file_name, function_name, line_number), parameter_(std::move(parameter))
  {}

  /** \brief The parameter's name, or empty when the error is not about a single parameter. */
  const std::string&
  parameter() const noexcept
  {
    return parameter_;
  }

private:
  std::string parameter_;
};

/** \brief Input data cannot be used: corrupt or truncated file, mismatched labels, no plane.
 * \ingroup common
 */
class InvalidInput : public Error {
  using Error::Error;
};

/** \brief A file cannot be opened, read, written or renamed.
 * \ingroup common
 */
class IoError : public Error {
  using Error::Error;
};

/** \brief A sensor is missing, not permitted, or was lost mid-stream.
 * \ingroup common
 */
class DeviceError : public Error {
  using Error::Error;
};

} // namespace pcl_terrain

/** \brief Throws ExceptionT with a message built by streaming, recording file, function and line.
 * \code
 * PCL_TERRAIN_THROW(pcl_terrain::InvalidParameter, "cell_size = " << s << "; expected > 0");
 * \endcode
 */
#define PCL_TERRAIN_THROW(ExceptionT, message)                                            \
  do {                                                                                     \
    std::ostringstream pcl_terrain_message_stream_;                                        \
    pcl_terrain_message_stream_ << message;                                                \
    throw ExceptionT(pcl_terrain_message_stream_.str(), __FILE__, __func__, __LINE__);     \
  } while (false)
