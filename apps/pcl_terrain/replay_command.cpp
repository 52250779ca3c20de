// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain replay`: turns an FX6 recording into one organized PCD file per frame.

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/recording.h>
#include <pcl_terrain/io/atomic_file.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct ReplayOptions {
  std::string recording;
  std::string output;
  bool realtime{false};
};

void
runReplay(const ReplayOptions& options)
{
  createOutputDirectory(options.output);
  const fx6::RecordingInfo info = fx6::readRecordingInfo(options.recording);
  Fx6ReplayGrabber grabber(options.recording, options.realtime);

  std::mutex mutex;
  std::ostringstream index;
  index << "frame,file,stamp_us,valid_points\n";
  std::size_t written = 0;
  std::function<Fx6Grabber::sig_cb_fx6_point_cloud> on_cloud =
      [&](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%06zu.pcd", written);
        const std::string path = (fs::path(options.output) / name).string();
        pcl::PCLPointCloud2 blob;
        pcl::toPCLPointCloud2(*cloud, blob);
        io::writePcdAtomically(path, blob);
        std::size_t valid = 0;
        for (const auto& p : cloud->points)
          valid += std::isfinite(p.x) ? 1 : 0;
        std::lock_guard<std::mutex> lock(mutex);
        index << written << ',' << name << ',' << cloud->header.stamp << ',' << valid << '\n';
        ++written;
        if (written % 16 == 0)
          std::fprintf(stderr, "\rreplay: %zu frames", written);
      };
  grabber.registerCallback(on_cloud);
  grabber.start();
  while (grabber.isRunning())
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  grabber.stop();

  {
    std::lock_guard<std::mutex> lock(mutex);
    io::writeTextAtomically((fs::path(options.output) / "index.csv").string(), index.str());
  }
  const Fx6Grabber::Statistics s = grabber.getStatistics();
  std::fprintf(stderr, "\rreplay: %zu frames\n", written);
  std::printf("replayed %llu frames (%.2f Hz measured), %llu dropped, %llu corrupt -> %s\n",
              static_cast<unsigned long long>(s.frames_received), s.meanRateHz(),
              static_cast<unsigned long long>(s.frames_dropped),
              static_cast<unsigned long long>(s.messages_corrupt), options.output.c_str());
  grabber.rethrowError();
  // A recording that decodes to less than it says is damaged, even where no chunk is.
  if (written == 0 || written < info.frames)
    PCL_TERRAIN_THROW(InvalidInput, options.recording << ": replayed " << written << " frames but "
                                                      << fx6::recording_info_file_name << " says " << info.frames
                                                      << "; expected at least one frame and no fewer than recorded");
}

void
setupReplay(CLI::App& app)
{
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Decode an FX6 recording into organized 29 x 59 PCD files plus index.csv");
  sub->add_option("recording", options->recording,
                  "Recording directory written by `pcl_terrain record`")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("-o,--output", options->output,
                  "Output directory (created): frame_NNNNNN.pcd and index.csv")
      ->required();
  sub->add_flag("--realtime", options->realtime,
                "Play at the recorded pace instead of as fast as possible");
  sub->footer("Examples:\n"
              "  pcl_terrain replay drive_sim -o drive_sim_pcd\n"
              "  pcl_terrain replay drive1 -o drive1_pcd --realtime\n"
              "index.csv lists frame, file, host stamp (us) and valid points per frame. A damaged "
              "recording\nkeeps the frames before the damage and exits 1 with the byte offset.");
  sub->callback([options] { runReplay(*options); });
}

const bool replay_registered = registerCommand("replay", &setupReplay);

} // namespace

} // namespace pcl_terrain::apps
