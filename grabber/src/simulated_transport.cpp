// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/simulated_transport.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace pcl_terrain::fx6 {

namespace {

constexpr float no_return = std::numeric_limits<float>::quiet_NaN();

} // namespace

Scene
makeScene(const simulation::SyntheticScene& scene)
{
  return [scene](const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                 float& intensity) {
    const simulation::RayHit hit = simulation::castRay(scene, origin, direction);
    if (!std::isfinite(hit.range))
      return no_return;
    intensity = hit.reflectance.mean;
    return hit.range;
  };
}

Scene
makeScene(std::shared_ptr<const simulation::World> world)
{
  if (!world)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::makeScene] world = null; expected a world");
  return [world](const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float& intensity) {
    const simulation::WorldHit hit = world->castRay(origin, direction, max_encodable_range_m);
    if (hit.label == no_class)
      return no_return;
    const float reflectance = hit.obstacle >= 0 ? world->obstacles[static_cast<std::size_t>(hit.obstacle)].reflectance
                                                : world->patchReflectance(hit.region);
    intensity = std::clamp(reflectance * std::max(-direction.dot(hit.normal), 0.0f), 1.0f / 4096.0f, 0.999f);
    return hit.range;
  };
}

std::function<simulation::RobotState(std::uint64_t frame)>
makeRobotStates(std::shared_ptr<const simulation::World> world,
                simulation::Trajectory trajectory,
                const simulation::RobotParameters& robot,
                std::uint32_t seed)
{
  if (!world)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::makeRobotStates] world = null; expected a world");
  struct State {
    std::shared_ptr<const simulation::World> world;
    simulation::Trajectory trajectory;
    simulation::RobotParameters robot;
    std::uint32_t seed;
    std::unique_ptr<simulation::RobotSimulator> simulator;
    std::uint64_t frame{0};
  };
  auto state = std::make_shared<State>(State{world, std::move(trajectory), robot, seed, nullptr, 0});
  state->simulator = std::make_unique<simulation::RobotSimulator>(*state->world, state->trajectory, state->robot, seed);
  return [state](std::uint64_t frame) {
    if (frame < state->frame) {
      state->simulator =
          std::make_unique<simulation::RobotSimulator>(*state->world, state->trajectory, state->robot, state->seed);
      state->frame = 0;
    }
    for (; state->frame < frame; ++state->frame)
      state->simulator->step();
    return state->simulator->state();
  };
}

std::function<Eigen::Isometry3f(std::uint64_t frame)>
makeTrajectoryPoses(std::shared_ptr<const simulation::World> world,
                    simulation::Trajectory trajectory,
                    const simulation::RobotParameters& robot,
                    const simulation::SensorRig& rig,
                    std::uint32_t seed)
{
  auto states = makeRobotStates(std::move(world), std::move(trajectory), robot, seed);
  const Eigen::Isometry3d robot_T_lidar = rig.robot_T_lidar;
  return [states, robot_T_lidar](std::uint64_t frame) { return (states(frame).world_T_robot * robot_T_lidar).cast<float>(); };
}

simulation::SyntheticScene
builtinWorld(const std::string& name)
{
  if (name == "campus")
    return simulation::SyntheticScene::campusPatch();
  if (name != "flat" && name != "boxes")
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::builtinWorld] scene = '"
                                            << name << "'; expected 'flat', 'boxes' or 'campus'");
  simulation::SyntheticScene scene;
  scene.class_names = {"asphalt"};
  scene.class_reflectance = {{0.35f, 0.0f, 0.0f}};
  scene.obstacle_reflectance = {0.6f, 0.0f, 0.0f};
  if (name == "boxes")
    scene.boxes = {
        {Eigen::Vector3f(2.0f, -0.3f, 0.0f), Eigen::Vector3f(2.5f, 0.3f, 0.5f)},
        {Eigen::Vector3f(3.0f, 0.8f, 0.0f), Eigen::Vector3f(3.6f, 1.4f, 0.8f)},
        {Eigen::Vector3f(1.5f, -1.2f, 0.0f), Eigen::Vector3f(1.8f, -0.8f, 0.3f)},
    };
  return scene;
}

Scene
builtinScene(const std::string& name)
{
  return makeScene(builtinWorld(name));
}

Eigen::Isometry3f
SimulatedTransport::defaultPose()
{
  Eigen::Isometry3f world_T_lidar = Eigen::Isometry3f::Identity();
  world_T_lidar.translation() = Eigen::Vector3f(0.0f, 0.0f, 0.5f);
  world_T_lidar.linear() =
      Eigen::AngleAxisf(25.0f * static_cast<float>(M_PI) / 180.0f, Eigen::Vector3f::UnitY())
          .toRotationMatrix();
  return world_T_lidar;
}

SimulatedTransport::SimulatedTransport(Parameters parameters)
: parameters_(std::move(parameters))
, world_T_lidar_(parameters_.trajectory ? parameters_.trajectory(0) : parameters_.world_T_lidar)
, geometry_(parameters_.geometry)
, rate_hz_(parameters_.rate_hz)
{
  rateCommand(parameters_.rate_hz); // validates 8 or 16
  if (parameters_.chunk_size == 0)
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::fx6::SimulatedTransport] chunk_size = 0; expected > 0");
  if (!parameters_.scene)
    parameters_.scene = builtinScene("boxes");
  for (unsigned frame = 0; frame < 2; ++frame)
    patterns_.emplace_back(geometry_, frame, geometry_.synthesizeXyRecords(frame));
}

void
SimulatedTransport::open()
{
  open_ = true;
  ranging_ = false;
  pending_.clear();
  pending_position_ = 0;
  command_decoder_.reset();
  start_steady_ = std::chrono::steady_clock::now();
  start_stamp_us_ = parameters_.start_stamp_us != 0 ? parameters_.start_stamp_us : hostNowUs();
  virtual_now_us_ = start_stamp_us_;
}

void
SimulatedTransport::close() noexcept
{
  open_ = false;
  ranging_ = false;
}

std::uint64_t
SimulatedTransport::virtualNowUs() const
{
  return parameters_.realtime ? hostNowUs() : virtual_now_us_;
}

float
SimulatedTransport::castRay(const Eigen::Vector3f& direction, float& intensity) const
{
  const Eigen::Vector3f world_direction = world_T_lidar_.linear() * direction;
  const float range = parameters_.scene(world_T_lidar_.translation(), world_direction, intensity);
  if (!(range >= parameters_.min_range_m) || !(range <= max_encodable_range_m))
    return no_return;
  return range;
}

void
SimulatedTransport::write(const std::uint8_t* data, std::size_t size)
{
  if (!open_)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": write on a closed device");
  command_decoder_.feed(data, size, 0);
  for (DecodeEvent event; command_decoder_.next(event);) {
    if (event.outcome != DecodeOutcome::message ||
        event.message.type != MessageType::command)
      continue;
    ++commands_received_;
    if (!parameters_.respond_to_commands)
      continue;
    const std::optional<Command> command = event.message.command();
    if (pending_position_ == pending_.size()) {
      pending_.clear();
      pending_position_ = 0;
    }
    appendResponse(pending_, command.has_value());
    pending_stamp_us_ = virtualNowUs();
    if (!command)
      continue;
    switch (*command) {
    case Command::start_ranging:
      if (!ranging_) {
        ranging_ = true;
        frames_since_start_ = 0;
        ranging_start_steady_ = std::chrono::steady_clock::now();
        ranging_start_virtual_us_ = virtual_now_us_;
        const auto stamp = static_cast<std::uint16_t>((virtualNowUs() - start_stamp_us_) / 1000);
        for (std::uint8_t frame = 0; frame < 2; ++frame)
          appendXyData(pending_, frame, geometry_.synthesizeXyRecords(frame), stamp);
      }
      break;
    case Command::stop_ranging:
      ranging_ = false;
      break;
    case Command::rate_16hz:
    case Command::rate_8hz:
      rate_hz_ = *command == Command::rate_16hz ? 16 : 8;
      // Rebase the frame clock so that the new period applies from now on.
      frames_since_start_ = 0;
      ranging_start_steady_ = std::chrono::steady_clock::now();
      ranging_start_virtual_us_ = virtual_now_us_;
      break;
    }
  }
}

void
SimulatedTransport::appendFrame()
{
  const std::uint64_t frame = frames_produced_++;
  ++frames_since_start_;
  if (parameters_.trajectory)
    world_T_lidar_ = parameters_.trajectory(frame);
  // The sensor alternates frame indices from 0 after every start.
  const auto frame_index = static_cast<std::uint8_t>((frames_since_start_ - 1) % 2);
  if (parameters_.drop_every_n_frames > 0 && (frame + 1) % parameters_.drop_every_n_frames == 0)
    return;
  const ScanPattern& pattern = patterns_[frame_index];
  std::vector<RangingRecord> records(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    float intensity = 0.0f;
    const float range = castRay(pattern.directions()[i], intensity);
    if (!std::isfinite(range))
      continue; // range 0, intensity 0: invalid
    records[i].range = static_cast<std::uint16_t>(
        std::clamp<long>(std::lround(range / range_unit_m), 1, 4095));
    records[i].intensity = static_cast<std::uint16_t>(
        std::clamp<long>(std::lround(intensity / intensity_scale), 1, 4095));
  }
  if (pending_position_ == pending_.size()) {
    pending_.clear();
    pending_position_ = 0;
  }
  const std::size_t begin = pending_.size();
  const auto stamp = static_cast<std::uint16_t>((virtualNowUs() - start_stamp_us_) / 1000);
  appendRangingData(pending_, frame_index, records, stamp);
  if (parameters_.corrupt_every_n_frames > 0 &&
      (frame + 1) % parameters_.corrupt_every_n_frames == 0)
    pending_[begin + sync_size + header_size + 100] ^= 0x5A;
  pending_stamp_us_ = virtualNowUs();
}

Transport::ReadResult
SimulatedTransport::read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout)
{
  if (!open_)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": read on a closed device");
  ReadResult result;
  if (pending_position_ == pending_.size() && ranging_) {
    if (parameters_.disconnect_after_frames > 0 &&
        frames_produced_ >= parameters_.disconnect_after_frames) {
      open_ = false;
      PCL_TERRAIN_THROW(DeviceError, describe() << ": device lost (simulated disconnect after "
                                                << frames_produced_ << " frames)");
    }
    const auto period_us = std::chrono::microseconds(1000000 / rate_hz_);
    const auto frame_number = static_cast<long>(frames_since_start_ + 1);
    if (parameters_.realtime) {
      const auto due = ranging_start_steady_ + period_us * frame_number;
      const auto now = std::chrono::steady_clock::now();
      if (now < due) {
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(due - now, timeout));
        if (std::chrono::steady_clock::now() < due)
          return result;
      }
    }
    else {
      virtual_now_us_ = ranging_start_virtual_us_ +
                        static_cast<std::uint64_t>(period_us.count()) *
                            static_cast<std::uint64_t>(frame_number);
    }
    appendFrame();
  }
  if (pending_position_ == pending_.size()) {
    if (!ranging_) // an idle sensor sends nothing: wait like a real read would
      std::this_thread::sleep_for(timeout);
    return result;
  }
  result.size = std::min({capacity, parameters_.chunk_size, pending_.size() - pending_position_});
  std::memcpy(buffer, pending_.data() + pending_position_, result.size);
  pending_position_ += result.size;
  result.host_stamp_us = parameters_.realtime ? hostNowUs() : pending_stamp_us_;
  return result;
}

} // namespace pcl_terrain::fx6
