// One NAO camera through Video4Linux2: YUV422 (YUYV) frames at the resolution the
// configuration's CameraIntrinsics give, streamed through memory-mapped driver buffers.
// Every error names the device and what failed.
#pragma once

#include "Representations/Infrastructure/Image.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

struct v4l2_buffer;

namespace tessera
{
class CameraError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/**
 * Copies a YUYV frame whose rows are `bytesPerLine` apart (a driver may pad them) into
 * `image` (width x height, rows packed). `size` is what the driver filled; too little is
 * a CameraError naming `device`.
 */
void copyYuyvFrame(const std::uint8_t* data, std::size_t size, int bytesPerLine, int width, int height, Image& image,
                   const std::string& device);

class NaoCamera
{
public:
  struct Settings
  {
    std::string device; // e.g. /dev/video0
    CameraId camera = CameraId::upper;
    int width = 640;
    int height = 480;
    int frameRate = 30; // frames per second asked of the driver
    int buffers = 4;    // memory-mapped driver buffers
    bool flip = false;  // rotate by 180 degrees in the sensor (a camera mounted upside down)
  };

  /** Opens the device, sets the format and starts streaming. Throws CameraError. */
  explicit NaoCamera(const Settings& settings);
  ~NaoCamera();
  NaoCamera(const NaoCamera&) = delete;
  NaoCamera& operator=(const NaoCamera&) = delete;

  /**
   * Waits at most `timeoutMs` for the next frame and copies it into `image` (with the
   * driver's timestamp, seconds of CLOCK_MONOTONIC, in image.timestamp; 0 if the driver
   * stamps with another clock). False on timeout.
   */
  bool capture(Image& image, int timeoutMs);

  const Settings& settings() const { return settings_; }
  int fileDescriptor() const { return fd; }
  std::int64_t framesCaptured() const { return frames; }

private:
  [[noreturn]] void fail(const std::string& what) const;
  void control(unsigned id, int value, const char* name);
  void requeue(v4l2_buffer& buffer);
  void release();

  Settings settings_;
  int fd = -1;
  int bytesPerLine = 0;
  struct Buffer
  {
    void* start = nullptr;
    std::size_t length = 0;
  };
  std::vector<Buffer> buffers;
  bool streaming = false;
  std::int64_t frames = 0;
};
} // namespace tessera
