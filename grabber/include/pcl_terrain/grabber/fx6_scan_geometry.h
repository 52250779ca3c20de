// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_codec.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain::fx6 {

/** \brief The FX6 mirror model: beam directions from pixel times (§3.2.2, Eq. 3.1–3.3).
 * \details For a pixel at time t (sensor clock ticks since the first record of its frame), the
 * mirror angles are
 * `φx = −A_x sin(2π t / (2 Tx) − π/2)` (inner axis, A_x = 12.5°, horizontal) and
 * `φy = A_y sin(2π t / (2 Ty) − π/2)` (outer axis, A_y = 15°, vertical), and the beam is the
 * laser direction `(0, −cos γ, −sin γ)` reflected at the mirror normal tilted by α = −21°, γ = 48°
 * (FX6_PROTOCOL.md). That gives a unit vector in the *driver frame* of the public driver:
 * z along the optical axis, y horizontal (±25°), x vertical (±30°), x negated for frame 1 (the
 * return half-period of the outer axis).
 *
 * **Frames.** pcl_terrain's sensor frame `laser3d` is x forward, y left, z up (REP 103). The
 * rotation `lidar_R_driver` maps driver vectors into it; the default
 * \code
 *   x_lidar =  z_driver,   y_lidar = y_driver,   z_lidar = −x_driver
 * \endcode
 * puts the optical axis forward and the start of frame 0 (φy = −15°) at the top. It is the only
 * place where the two frames meet; if a real sensor turns out mirrored, set another rotation
 * (it must be proper: orthonormal with determinant +1).
 *
 * **Grid.** The organized output is `columns` = 29 wide (horizontal, 50°, XY byte b4) and `rows`
 * = 59 high (vertical, 60°, XY byte b5), row 0 at the top and column 0 at the left (+y), as PCL's
 * organized clouds from cameras; at(column, row) = points[row * 29 + column].
 * \note Tx and Ty are per-device values printed on the back of the sensor; the defaults are
 * assumed values (no real unit's are public) and only the simulator's pattern is
 * consistent with them.
 * \ingroup grabber
 */
class ScanGeometry {
public:
  /** \brief Settings of the mirror model. */
  struct Parameters {
    /** \brief Inner-axis period constant Tx in clock ticks. Device-specific (printed on the
     * back of the sensor); the default is an assumed value, not a real unit's: Ty / Tx = 200 gives the simulator one
     * inner-axis crossing per cell and a regular grid. */
    double tx_ticks{3000.0};
    /** \brief Outer-axis period constant Ty in clock ticks (device-specific; the default is assumed, as for Tx). One
     * frame spans Ty ticks. */
    double ty_ticks{600000.0};
    /** \brief Mechanical half-angle of the inner axis in degrees (12.5: 50° optical). */
    double half_angle_x_deg{12.5};
    /** \brief Mechanical half-angle of the outer axis in degrees (15: 60° optical). */
    double half_angle_y_deg{15.0};
    /** \brief Mirror mounting angle α in degrees. */
    double alpha_deg{-21.0};
    /** \brief Laser mounting angle γ in degrees. */
    double gamma_deg{48.0};
    /** \brief Rotation from the driver frame into laser3d (x fwd, y left, z up). */
    Eigen::Matrix3d lidar_R_driver{defaultLidarRDriver()};
  };

  /** \brief The default rotation: x = z_driver, y = y_driver, z = −x_driver. */
  static Eigen::Matrix3d
  defaultLidarRDriver();

  /** \brief Builds the model with default parameters. */
  ScanGeometry() : ScanGeometry(Parameters{}) {}

  /** \brief Builds the model.
   * \throws InvalidParameter if Tx or Ty is not positive, a half-angle is not in (0, 45), or
   * lidar_R_driver is not a proper rotation
   */
  explicit ScanGeometry(const Parameters& parameters);

  /** \brief The parameters. */
  const Parameters&
  getParameters() const noexcept
  {
    return parameters_;
  }

  /** \brief Unit beam direction in the driver frame for time `t_ticks` of frame `frame_index`. */
  Eigen::Vector3d
  directionInDriverFrame(double t_ticks, unsigned frame_index) const;

  /** \brief Unit beam direction in laser3d (x fwd, y left, z up). */
  Eigen::Vector3f
  direction(double t_ticks, unsigned frame_index) const;

  /** \brief A plausible XY pattern for frame `frame_index`: every cell once, in time order.
   * \details Used by the simulated FX6. Each row is centred on the time at which the outer axis
   * passes its angle, each cell at the nearest time at which the inner axis passes the column's
   * angle, so the beams fall near a regular grid (with the slight shear of a real Lissajous scan).
   * Frame 1 uses the times of the vertically mirrored cells, matching the driver's sign flip.
   */
  std::vector<XyRecord>
  synthesizeXyRecords(unsigned frame_index) const;

private:
  Parameters parameters_;
  double cos_alpha_, sin_alpha_, cos_gamma_, sin_gamma_;
};

/** \brief The decoded scan pattern of one frame index: cell and beam direction per record.
 * \ingroup grabber
 */
class ScanPattern {
public:
  /** \brief Builds the pattern from the XY records of frame `frame_index`.
   * \throws InvalidInput if the record count is not pixel_count, a column or row is out of range,
   * or a cell occurs twice
   */
  ScanPattern(const ScanGeometry& geometry,
              unsigned frame_index,
              const std::vector<XyRecord>& records);

  /** \brief Frame index (0 or 1) this pattern belongs to. */
  unsigned
  frameIndex() const noexcept
  {
    return frame_index_;
  }

  /** \brief Organized index (row * columns + column) of record i. */
  const std::vector<std::uint16_t>&
  cells() const noexcept
  {
    return cells_;
  }

  /** \brief Unit direction in laser3d of record i. */
  const std::vector<Eigen::Vector3f>&
  directions() const noexcept
  {
    return directions_;
  }

  /** \brief Time of record i in clock ticks since the first record. */
  const std::vector<std::uint64_t>&
  times() const noexcept
  {
    return times_;
  }

private:
  unsigned frame_index_;
  std::vector<std::uint16_t> cells_;
  std::vector<Eigen::Vector3f> directions_;
  std::vector<std::uint64_t> times_;
};

/** \brief Range and intensity images of one frame, rows × columns, row-major like the cloud.
 * \ingroup grabber
 */
struct Images {
  /** \brief Shared pointer to const, the type the grabber's image signal carries. */
  using ConstPtr = std::shared_ptr<const Images>;
  /** \brief Row-major float image. */
  using Image = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /** \brief Range in metres; NaN for an invalid pixel. */
  Image range_m{Image::Constant(rows, columns, 0.0f)};
  /** \brief Intensity in [0, 1); 0 for an invalid pixel. */
  Image intensity{Image::Constant(rows, columns, 0.0f)};
  /** \brief Host time of reception in µs (the cloud's header.stamp). */
  std::uint64_t stamp_us{0};
  /** \brief Frame index 0 or 1 of the sensor's alternation. */
  unsigned frame_index{0};
  /** \brief The sensor's own 16-bit timestamp (unit not known). */
  std::uint16_t sensor_timestamp{0};
};

/** \brief Turns ranging messages into organized clouds, with the cached patterns of frames 0 and 1.
 * \details A pixel is invalid when its intensity or its range is 0: its point is NaN and its
 * intensity 0 (§4.3.1), and the cloud's is_dense is false. A cloud with only invalid pixels is
 * a valid 29 × 59 output. The cost is one pass over 1711 records (see docs/fx6.md, Performance).
 * \code
 * fx6::FrameConverter converter;
 * converter.setPattern(fx6::ScanPattern(geometry, 0, fx6::decodeXyData(xy_message)));
 * pcl::PointCloud<pcl::PointXYZI> cloud;
 * if (converter.convert(ranging_message, cloud, nullptr)) use(cloud);
 * \endcode
 * \ingroup grabber
 */
class FrameConverter {
public:
  /** \brief Stores the pattern for its frame index, replacing an older one. */
  void
  setPattern(const ScanPattern& pattern);

  /** \brief Whether a pattern for `frame_index` is cached. */
  bool
  hasPattern(unsigned frame_index) const noexcept
  {
    return frame_index < 2 && patterns_[frame_index] != nullptr;
  }

  /** \brief Forgets both patterns. */
  void
  clear() noexcept;

  /** \brief Converts a ranging message.
   * \param[in] message a ranging message (MessageType::ranging_data)
   * \param[out] cloud fully overwritten: 29 × 59, header.stamp = message.host_stamp_us
   * \param[out] images if not null, fully overwritten with the range and intensity images
   * \return false (outputs untouched) if no pattern for the message's frame index is cached
   * \throws InvalidInput if the message is not a ranging message of the right size or its frame
   * index is not 0 or 1
   */
  bool
  convert(const MessageView& message,
          pcl::PointCloud<pcl::PointXYZI>& cloud,
          Images* images) const;

private:
  std::array<std::shared_ptr<const ScanPattern>, 2> patterns_;
};

} // namespace pcl_terrain::fx6
