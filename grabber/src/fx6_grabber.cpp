// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/recording.h>

#include <pcl/console/print.h>

#include <filesystem>

namespace pcl_terrain {

namespace {

fx6::Transport::Ptr
checkedTransport(fx6::Transport::Ptr transport)
{
  if (!transport)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::Fx6Grabber] transport is null");
  return transport;
}

Fx6Grabber::Parameters
replayParameters(const std::string& directory)
{
  const fx6::RecordingInfo info = fx6::readRecordingInfo(directory);
  Fx6Grabber::Parameters parameters;
  parameters.rate_hz = info.rate_hz;
  parameters.geometry = info.geometry;
  return parameters;
}

} // namespace

Fx6Grabber::Fx6Grabber(fx6::Transport::Ptr transport, const Parameters& parameters)
: transport_(checkedTransport(std::move(transport)))
, parameters_(parameters)
, geometry_(parameters.geometry)
, read_buffer_(16384)
{
  const char* where = "pcl_terrain::Fx6Grabber";
  fx6::rateCommand(parameters.rate_hz);
  if (parameters.command_attempts == 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] command_attempts = 0; expected >= 1");
  if (parameters.command_timeout.count() <= 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] command_timeout = "
                                            << parameters.command_timeout.count()
                                            << " ms; expected > 0");
  if (parameters.read_timeout.count() <= 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] read_timeout = "
                                            << parameters.read_timeout.count()
                                            << " ms; expected > 0");
  cloud_signal_ = createSignal<sig_cb_fx6_point_cloud>();
  images_signal_ = createSignal<sig_cb_fx6_images>();
  error_signal_ = createSignal<sig_cb_fx6_error>();
}

Fx6Grabber::Fx6Grabber(fx6::Transport::Ptr transport)
: Fx6Grabber(std::move(transport), Parameters{})
{}

Fx6Grabber::~Fx6Grabber() noexcept
{
  try {
    stop();
  }
  catch (...) {
    // stop() does not throw; nothing may escape a destructor.
  }
}

void
Fx6Grabber::start()
{
  if (running_.load())
    return;
  if (worker_.joinable()) // a stream that ended by itself
    worker_.join();
  {
    std::lock_guard<std::mutex> lock(error_mutex_);
    error_ = nullptr;
  }
  decoder_.reset();
  converter_.clear();
  frames_received_ = frames_dropped_ = bad_patterns_ = 0;
  crc_errors_ = truncated_ = unknown_types_ = skipped_bytes_ = 0;
  first_stamp_us_ = last_stamp_us_ = 0;
  measured_fps_ = 0.0f;
  recent_count_ = 0;
  last_frame_index_ = -1;

  transport_->open();
  try {
    if (transport_->isLive()) {
      sendCommand(fx6::Command::stop_ranging);
      sendCommand(fx6::rateCommand(parameters_.rate_hz));
      sendCommand(fx6::Command::start_ranging);
    }
    running_ = true;
    worker_ = std::thread(&Fx6Grabber::run, this);
  }
  catch (...) {
    running_ = false;
    transport_->close();
    throw;
  }
}

void
Fx6Grabber::stop()
{
  running_ = false;
  if (worker_.joinable()) {
    if (worker_.get_id() == std::this_thread::get_id())
      return; // called from a callback: the worker ends after it; join in the next stop()
    worker_.join();
  }
  if (!transport_->isOpen())
    return;
  if (transport_->isLive() && !hasError()) {
    try {
      sendCommand(fx6::Command::stop_ranging);
    }
    catch (const std::exception& e) {
      PCL_WARN("[pcl_terrain::Fx6Grabber::stop] %s\n", e.what());
    }
  }
  transport_->close();
}

void
Fx6Grabber::setFrameRate(unsigned rate_hz)
{
  fx6::rateCommand(rate_hz);
  const bool was_running = isRunning();
  if (was_running)
    stop();
  parameters_.rate_hz = rate_hz;
  if (was_running)
    start();
}

Fx6Grabber::Statistics
Fx6Grabber::getStatistics() const
{
  Statistics s;
  s.frames_received = frames_received_;
  s.frames_dropped = frames_dropped_;
  s.crc_errors = crc_errors_;
  s.truncated = truncated_;
  s.unknown_types = unknown_types_;
  s.bad_patterns = bad_patterns_;
  s.messages_corrupt = s.crc_errors + s.truncated + s.unknown_types + s.bad_patterns;
  s.skipped_bytes = skipped_bytes_;
  s.first_stamp_us = first_stamp_us_;
  s.last_stamp_us = last_stamp_us_;
  return s;
}

bool
Fx6Grabber::hasError() const
{
  std::lock_guard<std::mutex> lock(error_mutex_);
  return error_ != nullptr;
}

void
Fx6Grabber::rethrowError() const
{
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(error_mutex_);
    error = error_;
  }
  if (error)
    std::rethrow_exception(error);
}

void
Fx6Grabber::sendCommand(fx6::Command command)
{
  const auto bytes = fx6::encodeCommand(command);
  for (unsigned attempt = 0; attempt < parameters_.command_attempts; ++attempt) {
    transport_->write(bytes.data(), bytes.size());
    positive_response_ = negative_response_ = false;
    const auto deadline = std::chrono::steady_clock::now() + parameters_.command_timeout;
    while (!positive_response_ && !negative_response_) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline)
        break;
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now) +
                        std::chrono::milliseconds(1);
      const auto result = transport_->read(read_buffer_.data(), read_buffer_.size(), wait);
      if (result.size > 0)
        decoder_.feed(read_buffer_.data(), result.size, result.host_stamp_us);
      if (result.end_of_stream)
        PCL_TERRAIN_THROW(DeviceError, transport_->describe()
                                           << ": stream ended while waiting for the response to '"
                                           << fx6::commandName(command) << "'");
      drain(false);
    }
    if (positive_response_)
      return;
  }
  PCL_TERRAIN_THROW(DeviceError, transport_->describe()
                                     << ": no positive response to '" << fx6::commandName(command)
                                     << "' after " << parameters_.command_attempts
                                     << " attempts (" << parameters_.command_timeout.count()
                                     << " ms each); is it an FX6, at the right baud rate?");
}

void
Fx6Grabber::drain(bool deliver)
{
  // The worker delivers every message of the bytes it has read, even when stop() is under way,
  // so that a replay of the recording (which holds exactly those bytes before the stop
  // command) yields the same frames. In the handshake, stop at the response so that the bytes
  // after it stay for the worker.
  for (fx6::DecodeEvent event; (deliver || !positive_response_) && decoder_.next(event);)
    handleEvent(event, deliver);
  const fx6::DecoderCounters& counters = decoder_.counters();
  crc_errors_ = counters.crc_errors;
  truncated_ = counters.truncated;
  unknown_types_ = counters.unknown_types;
  skipped_bytes_ = counters.skipped_bytes;
}

void
Fx6Grabber::handleEvent(const fx6::DecodeEvent& event, bool deliver)
{
  if (event.outcome != fx6::DecodeOutcome::message)
    return;
  const fx6::MessageView& message = event.message;
  switch (message.type) {
  case fx6::MessageType::response:
    if (message.isPositiveResponse())
      positive_response_ = true;
    else
      negative_response_ = true;
    break;
  case fx6::MessageType::xy_data:
    try {
      converter_.setPattern(
          fx6::ScanPattern(geometry_, message.frameIndex(), fx6::decodeXyData(message)));
    }
    catch (const InvalidInput& e) {
      ++bad_patterns_;
      PCL_DEBUG("[pcl_terrain::Fx6Grabber] XY message ignored: %s\n", e.message().c_str());
    }
    break;
  case fx6::MessageType::ranging_data:
    if (deliver)
      deliverFrame(message);
    break;
  case fx6::MessageType::command:
    break; // an echo of our own command on a loop-back link: nothing to do
  }
}

void
Fx6Grabber::deliverFrame(const fx6::MessageView& message)
{
  const unsigned frame_index = message.frameIndex();
  if (frame_index > 1 || !converter_.hasPattern(frame_index)) {
    ++frames_dropped_;
    return;
  }
  // The sensor alternates 0, 1, 0, …: a repeated index means an odd number of frames went
  // missing, which we count as one.
  if (last_frame_index_ >= 0 && static_cast<unsigned>(last_frame_index_) == frame_index)
    ++frames_dropped_;
  last_frame_index_ = static_cast<int>(frame_index);

  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  const bool want_images = images_signal_->num_slots() > 0;
  auto images = want_images ? std::make_shared<fx6::Images>() : nullptr;
  converter_.convert(message, *cloud, images.get());
  cloud->header.frame_id = parameters_.frame_id;
  cloud->header.seq = static_cast<std::uint32_t>(frames_received_.load());

  recent_stamps_[recent_count_ % recent_stamps_.size()] = message.host_stamp_us;
  ++recent_count_;
  if (recent_count_ >= 2) {
    const std::size_t n = std::min(recent_count_, recent_stamps_.size());
    const std::uint64_t newest = message.host_stamp_us;
    const std::uint64_t oldest = recent_stamps_[(recent_count_ - n) % recent_stamps_.size()];
    if (newest > oldest)
      measured_fps_ = static_cast<float>(static_cast<double>(n - 1) * 1e6 /
                                         static_cast<double>(newest - oldest));
  }
  if (frames_received_ == 0)
    first_stamp_us_ = message.host_stamp_us;
  last_stamp_us_ = message.host_stamp_us;
  ++frames_received_;
  (*cloud_signal_)(cloud);
  if (want_images)
    (*images_signal_)(images);
}

void
Fx6Grabber::run()
{
  try {
    // Bytes that followed the last ACK in the handshake are already buffered.
    drain(true);
    while (running_) {
      const auto result =
          transport_->read(read_buffer_.data(), read_buffer_.size(), parameters_.read_timeout);
      if (result.size > 0)
        decoder_.feed(read_buffer_.data(), result.size, result.host_stamp_us);
      if (result.end_of_stream)
        decoder_.finish();
      drain(true);
      if (result.end_of_stream)
        break;
    }
  }
  catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(error_mutex_);
      error_ = std::current_exception();
    }
    running_ = false;
    const auto* error = dynamic_cast<const Error*>(&e);
    const std::string message = error ? error->message() : std::string(e.what());
    try {
      (*error_signal_)(message);
    }
    catch (...) {
      PCL_WARN("[pcl_terrain::Fx6Grabber] the error callback threw; error was: %s\n",
               message.c_str());
    }
  }
  running_ = false;
}

Fx6ReplayGrabber::Fx6ReplayGrabber(const std::string& recording_directory, bool realtime)
: Fx6Grabber(std::make_unique<fx6::ReplayTransport>(
                 (std::filesystem::path(recording_directory) / fx6::raw_stream_file_name).string(),
                 realtime),
             replayParameters(recording_directory))
{}

} // namespace pcl_terrain
