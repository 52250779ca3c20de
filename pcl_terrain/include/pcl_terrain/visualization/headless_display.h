// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

namespace pcl_terrain {

/** \brief The X display that off-screen VTK rendering needs: the one in `DISPLAY`, or else a
 * private Xvfb server started for this process and stopped when the last holder lets it go.
 * \details Debian's VTK 9.1 renders through GLX even off-screen, so it needs an X server though
 * no window is ever shown. acquire() reuses a live private server, then `DISPLAY`, and only then
 * starts `Xvfb -displayfd` (no TCP, killed with this process through PR_SET_PDEATHSIG), sets
 * `DISPLAY` to it, and restores the unset `DISPLAY` when the server is stopped.
 * \code
 * const pcl_terrain::HeadlessDisplay::Ptr display = pcl_terrain::HeadlessDisplay::acquire();
 * // ... create and use VTK render windows while `display` is held ...
 * \endcode
 * \note Not thread-safe: acquire the display before starting threads that render. Keep it longer
 * than every render window that uses it (SceneRenderer holds one).
 * \ingroup visualization
 */
class HeadlessDisplay {
public:
  using Ptr = std::shared_ptr<HeadlessDisplay>;

  /** \brief The display to render on.
   * \param[in] xvfb_executable the Xvfb program, a name looked up in `PATH` or a path (default
   * `Xvfb`); used only when `DISPLAY` is unset or empty
   * \throws DeviceError when `DISPLAY` is unset and the Xvfb program is not found, exits, or does
   * not report a display within 10 s; the message names `xvfb-run -a` as the alternative
   */
  static Ptr
  acquire(const std::string& xvfb_executable = "Xvfb");

  HeadlessDisplay(const HeadlessDisplay&) = delete;
  HeadlessDisplay&
  operator=(const HeadlessDisplay&) = delete;

  /** \brief Stops the private Xvfb (if this display started one) and unsets `DISPLAY` again. */
  ~HeadlessDisplay();

  /** \brief The display name, e.g. `:0`. */
  const std::string&
  name() const noexcept
  {
    return name_;
  }

  /** \brief Whether this process started the server (a private Xvfb). */
  bool
  isPrivate() const noexcept
  {
    return server_pid_ > 0;
  }

private:
  HeadlessDisplay(std::string name, pid_t server_pid) : name_(std::move(name)), server_pid_(server_pid) {}

  std::string name_;
  pid_t server_pid_{-1};
};

} // namespace pcl_terrain
