// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/transport.h>
#include <pcl_terrain/simulation/robot.h>
#include <pcl_terrain/simulation/synthetic_frame.h>
#include <pcl_terrain/simulation/world.h>

#include <Eigen/Geometry>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::fx6 {

/** \brief A ray caster: range in metres from `origin` along the unit `direction` (both in the
 * scene's world frame), negative or NaN for no return; sets `intensity` in [0, 1) for a return.
 * \ingroup grabber
 */
using Scene = std::function<float(const Eigen::Vector3f& origin,
                                  const Eigen::Vector3f& direction,
                                  float& intensity)>;

/** \brief A Scene that casts rays into a simulation::SyntheticScene (simulation::castRay: the
 * one ray caster of the library); the intensity is the mean reflectance of the surface hit.
 * \details The world frame of the Scene is the SyntheticScene's ground frame (ground z = 0).
 * \ingroup grabber
 */
Scene
makeScene(const simulation::SyntheticScene& scene);

/** \brief A Scene that casts rays into a simulation::World (terrain regions and obstacles); the
 * intensity is the Lambertian return of the surface's mean reflectance (patch reflectance for
 * terrain), without the per-point noise of simulation::LidarSimulator.
 * \details The world is shared: the Scene keeps it alive.
 * \ingroup grabber
 */
Scene
makeScene(std::shared_ptr<const simulation::World> world);

/** \brief The robot's state per ranging frame (true pose with body shaking, odometry with its
 * drift): a robot driving `trajectory` through `world` at the speed and rate of `robot`.
 * \details Frame n is the robot's state after n frame periods (simulation::RobotSimulator, so a
 * drive simulated with the same world, trajectory, parameters and seed has the same true poses
 * and odometry). Frames are expected in increasing order; asking for an earlier one replays from
 * the start. Not thread-safe: one caller thread.
 * \throws InvalidParameter for a null world or invalid robot parameters
 * \ingroup grabber
 */
std::function<simulation::RobotState(std::uint64_t frame)>
makeRobotStates(std::shared_ptr<const simulation::World> world,
                simulation::Trajectory trajectory,
                const simulation::RobotParameters& robot,
                std::uint32_t seed);

/** \brief Poses of laser3d per ranging frame: makeRobotStates() with the LiDAR mounted as in `rig`.
 * \throws as makeRobotStates()
 * \ingroup grabber
 */
std::function<Eigen::Isometry3f(std::uint64_t frame)>
makeTrajectoryPoses(std::shared_ptr<const simulation::World> world,
                    simulation::Trajectory trajectory,
                    const simulation::RobotParameters& robot,
                    const simulation::SensorRig& rig,
                    std::uint32_t seed);

/** \brief The built-in worlds: "flat" (ground only), "boxes" (ground and three boxes 1.5–3.6 m
 * ahead) and "campus" (simulation::SyntheticScene::campusPatch()).
 * \throws InvalidParameter for another name, listing the known ones
 */
simulation::SyntheticScene
builtinWorld(const std::string& name);

/** \brief makeScene(builtinWorld(name)).
 * \throws InvalidParameter for an unknown name
 */
Scene
builtinScene(const std::string& name);

/** \brief A simulated FX6 behind the Transport interface: it answers the protocol's commands
 * with ACKs and emits the exact bytes of XY and ranging messages at 8 or 16 Hz.
 * \details After "start ranging" it sends the XY messages of frames 0 and 1 (from
 * ScanGeometry::synthesizeXyRecords) and then one ranging message per frame period, alternating
 * frame indices 0 and 1, each beam ray-cast into the scene from the pose world_T_lidar. Ranges
 * are quantized to 4 mm, intensities to 12 bits; no return (or a range outside
 * [min_range_m, max_encodable_range_m]) gives range 0 and intensity 0. Reads return at most
 * chunk_size bytes, like USB bulk transfers. With realtime = false frames are produced as fast
 * as they are read and stamped with a virtual clock advancing one period per frame, so a test
 * sees 16 Hz stamps without waiting.
 * Fault injection for tests: corrupt, drop or disconnect after a number of frames.
 * \code
 * fx6::SimulatedTransport::Parameters p;
 * p.scene = fx6::builtinScene("boxes");
 * Fx6Grabber grabber(std::make_unique<fx6::SimulatedTransport>(p));
 * \endcode
 * \ingroup grabber
 */
class SimulatedTransport : public Transport {
public:
  /** \brief Settings. */
  struct Parameters {
    /** \brief The world (default: the "boxes" scene). */
    Scene scene;
    /** \brief Scene name used by describe() ("sim:<name>"). */
    std::string scene_name{"boxes"};
    /** \brief Pose of laser3d in the world; default 0.5 m above the ground, pitched 25° down. */
    Eigen::Isometry3f world_T_lidar{defaultPose()};
    /** \brief If set, the pose of laser3d for ranging frame n (0-based, counted from
     * construction, dropped frames included), replacing world_T_lidar: a robot driving through
     * the world (see makeTrajectoryPoses()). */
    std::function<Eigen::Isometry3f(std::uint64_t frame)> trajectory;
    /** \brief Mirror model (Tx, Ty, …); the grabber must use the same to decode. */
    ScanGeometry::Parameters geometry;
    /** \brief Frame rate before any rate command, 8 or 16. */
    unsigned rate_hz{16};
    /** \brief Pace frames by the wall clock (true) or as fast as they are read (false). */
    bool realtime{true};
    /** \brief Largest read in bytes. */
    std::size_t chunk_size{4096};
    /** \brief Shortest range returned, metres (FX6: 0.1 m). */
    float min_range_m{0.1f};
    /** \brief Answer commands (false simulates a mute device: no ACKs, no data). */
    bool respond_to_commands{true};
    /** \brief If > 0: reads throw DeviceError once this many ranging frames were sent. */
    std::uint64_t disconnect_after_frames{0};
    /** \brief If > 0: every n-th ranging message has one body byte flipped (bad CRC). */
    std::uint64_t corrupt_every_n_frames{0};
    /** \brief If > 0: every n-th ranging message is not sent (a dropped frame). */
    std::uint64_t drop_every_n_frames{0};
    /** \brief Host time of the first frame in fast mode, µs; 0 = the clock at open(). */
    std::uint64_t start_stamp_us{0};
  };

  /** \brief 0.5 m above the ground, pitched 25° down (about +y). */
  static Eigen::Isometry3f
  defaultPose();

  /** \brief Builds the simulator.
   * \throws InvalidParameter for a rate other than 8/16, chunk_size 0, or invalid geometry
   */
  explicit SimulatedTransport(Parameters parameters);

  void
  open() override;
  void
  close() noexcept override;
  bool
  isOpen() const noexcept override
  {
    return open_;
  }
  bool
  isLive() const noexcept override
  {
    return true;
  }
  /** \brief Accepts command bytes (any split); answers each known command with an ACK. */
  void
  write(const std::uint8_t* data, std::size_t size) override;
  ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override;
  std::string
  describe() const override
  {
    return "sim:" + parameters_.scene_name;
  }

  /** \brief Commands received since construction (all attempts counted). */
  std::uint64_t
  commandsReceived() const noexcept
  {
    return commands_received_;
  }

  /** \brief Ranging frames produced (including corrupted and dropped ones). */
  std::uint64_t
  framesProduced() const noexcept
  {
    return frames_produced_;
  }

  /** \brief The current frame rate in Hz. */
  unsigned
  rateHz() const noexcept
  {
    return rate_hz_;
  }

  /** \brief Whether the simulated sensor is ranging. */
  bool
  isRanging() const noexcept
  {
    return ranging_;
  }

  /** \brief The expected range (metres, NaN for none) of the beam `direction` (laser3d) from the
   * current pose (that of the last frame produced, or the first one), as the simulator would
   * measure it before quantization; for tests. */
  float
  castRay(const Eigen::Vector3f& direction, float& intensity) const;

private:
  std::uint64_t
  virtualNowUs() const;

  void
  appendFrame();

  Parameters parameters_;
  Eigen::Isometry3f world_T_lidar_;
  ScanGeometry geometry_;
  std::vector<ScanPattern> patterns_;
  StreamDecoder command_decoder_;
  std::vector<std::uint8_t> pending_;
  std::size_t pending_position_{0};
  std::uint64_t pending_stamp_us_{0};
  bool open_{false};
  bool ranging_{false};
  unsigned rate_hz_;
  std::uint64_t commands_received_{0};
  std::uint64_t frames_produced_{0};
  std::uint64_t frames_since_start_{0};
  std::uint64_t start_stamp_us_{0};
  std::chrono::steady_clock::time_point start_steady_;
  std::chrono::steady_clock::time_point ranging_start_steady_;
  std::uint64_t ranging_start_virtual_us_{0};
  std::uint64_t virtual_now_us_{0};
};

} // namespace pcl_terrain::fx6
