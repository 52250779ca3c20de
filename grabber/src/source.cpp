// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/serial_transport.h>
#include <pcl_terrain/grabber/simulated_transport.h>
#include <pcl_terrain/grabber/source.h>
#include <pcl_terrain/grabber/usb_transport.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/random_objects.h>

#include <cstdlib>

namespace pcl_terrain::fx6 {

namespace {

/** The seed of a simulated world's random objects and robot: `simulate`'s default. */
constexpr std::uint32_t simulated_seed = 1;

constexpr const char* expected_sources =
    "expected serial:DEVICE, usb:VID:PID (hex ids), sim[:flat|boxes|campus] or sim:WORLD.yaml";

std::uint16_t
parseUsbId(const std::string& source, const std::string& text)
{
  char* end = nullptr;
  const unsigned long value = std::strtoul(text.c_str(), &end, 16);
  if (text.empty() || text.size() > 4 || *end != '\0' || value > 0xFFFF)
    PCL_TERRAIN_THROW(InvalidParameter, "source = '" << source << "': USB id '" << text
                                                     << "'; expected 1 to 4 hex digits");
  return static_cast<std::uint16_t>(value);
}

} // namespace

Transport::Ptr
makeTransport(const std::string& source, const SourceOptions& options)
{
  const auto colon = source.find(':');
  const std::string kind = source.substr(0, colon);
  const std::string rest = colon == std::string::npos ? std::string() : source.substr(colon + 1);
  if (kind == "serial") {
    if (rest.empty())
      PCL_TERRAIN_THROW(InvalidParameter,
                        "source = '" << source << "': no device; expected serial:/dev/ttyUSB0");
    SerialTransport::Parameters p;
    p.device = rest;
    p.baud = options.baud;
    return std::make_unique<SerialTransport>(p);
  }
  if (kind == "usb") {
    UsbTransport::Parameters p;
    if (!rest.empty()) {
      const auto separator = rest.find(':');
      if (separator == std::string::npos)
        PCL_TERRAIN_THROW(InvalidParameter,
                          "source = '" << source << "'; expected usb:VID:PID, e.g. usb:0403:6001");
      p.vendor_id = parseUsbId(source, rest.substr(0, separator));
      p.product_id = parseUsbId(source, rest.substr(separator + 1));
    }
    p.interface_number = options.usb_interface;
    p.endpoint_in = options.usb_endpoint_in;
    p.endpoint_out = options.usb_endpoint_out;
    return std::make_unique<UsbTransport>(p);
  }
  if (kind == "sim") {
    if (const auto world = readSimulatedWorld(source, options))
      return makeTransport(*world, options);
    SimulatedTransport::Parameters p;
    p.scene_name = rest.empty() ? "boxes" : rest;
    p.scene = builtinScene(p.scene_name);
    p.geometry = options.geometry;
    p.rate_hz = options.rate_hz;
    p.realtime = options.realtime;
    return std::make_unique<SimulatedTransport>(std::move(p));
  }
  PCL_TERRAIN_THROW(InvalidParameter, "source = '" << source << "'; " << expected_sources);
}

std::optional<SimulatedWorld>
readSimulatedWorld(const std::string& source, const SourceOptions& options)
{
  constexpr std::size_t prefix = 4; // "sim:"
  const bool world_file = source.rfind("sim:", 0) == 0 && source.size() > prefix + 5 &&
                          source.rfind(".yaml") == source.size() - 5;
  if (!world_file)
    return std::nullopt;
  SimulatedWorld simulated;
  simulated.file = source.substr(prefix);
  simulation::World world = io::readWorld(simulated.file);
  // The world's random objects where `simulate` puts them with its default seed: the same world.
  simulation::placeRandomObjects(world, simulated_seed);
  simulated.world = std::make_shared<const simulation::World>(std::move(world));
  if (simulated.world->waypoints.size() >= 2) {
    // The sensor rides the world's own trajectory, mounted as in data set II.
    std::vector<Eigen::Vector2d> waypoints;
    for (const auto& w : simulated.world->waypoints)
      waypoints.push_back(w.cast<double>());
    simulation::RobotParameters robot;
    robot.speed_mps = simulated.world->speed_mps;
    robot.rate_hz = options.rate_hz;
    simulated.robot =
        makeRobotStates(simulated.world, simulation::Trajectory(std::move(waypoints), simulated.world->closed_loop), robot, simulated_seed);
    simulated.world_T_lidar = [states = simulated.robot, robot_T_lidar = simulated.robot_T_lidar](std::uint64_t frame) {
      return (states(frame).world_T_robot * robot_T_lidar).cast<float>();
    };
  }
  return simulated;
}

Transport::Ptr
makeTransport(const SimulatedWorld& world, const SourceOptions& options)
{
  SimulatedTransport::Parameters p;
  p.scene_name = world.file;
  p.scene = makeScene(world.world);
  p.trajectory = world.world_T_lidar;
  p.geometry = options.geometry;
  p.rate_hz = options.rate_hz;
  p.realtime = options.realtime;
  return std::make_unique<SimulatedTransport>(std::move(p));
}

} // namespace pcl_terrain::fx6
