#include "Platform/Nao/NaoCamera.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

namespace tessera
{
namespace
{
int xioctl(int fd, unsigned long request, void* argument)
{
  int result;
  do
    result = ::ioctl(fd, request, argument);
  while(result < 0 && errno == EINTR);
  return result;
}

std::string fourcc(std::uint32_t code)
{
  std::string s(4, ' ');
  for(int i = 0; i < 4; ++i)
    s[static_cast<std::size_t>(i)] = static_cast<char>((code >> (8 * i)) & 0xff);
  return s;
}
} // namespace

void copyYuyvFrame(const std::uint8_t* data, std::size_t size, int bytesPerLine, int width, int height, Image& image,
                   const std::string& device)
{
  const std::size_t row = static_cast<std::size_t>(width) * 2;
  if(bytesPerLine < static_cast<int>(row))
    throw CameraError(device + ": rows of " + std::to_string(bytesPerLine) + " bytes cannot hold " +
                      std::to_string(width) + " YUYV pixels");
  const std::size_t needed = static_cast<std::size_t>(bytesPerLine) * static_cast<std::size_t>(height - 1) + row;
  if(size < needed)
    throw CameraError(device + ": frame of " + std::to_string(size) + " bytes, a " + std::to_string(width) + "x" +
                      std::to_string(height) + " YUYV frame needs " + std::to_string(needed));
  if(image.width != width || image.height != height || image.yuyv.size() != row * static_cast<std::size_t>(height))
    image.resize(width, height);
  if(static_cast<std::size_t>(bytesPerLine) == row)
    std::memcpy(image.yuyv.data(), data, row * static_cast<std::size_t>(height));
  else
    for(int y = 0; y < height; ++y)
      std::memcpy(image.yuyv.data() + row * static_cast<std::size_t>(y),
                  data + static_cast<std::size_t>(bytesPerLine) * static_cast<std::size_t>(y), row);
}

NaoCamera::NaoCamera(const Settings& settings) : settings_(settings)
{
  if(settings_.width <= 0 || settings_.height <= 0 || settings_.width % 2 != 0)
    fail("cannot capture " + std::to_string(settings_.width) + "x" + std::to_string(settings_.height) +
         " (YUYV needs a positive, even width)");
  fd = ::open(settings_.device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if(fd < 0)
    fail(std::string("cannot open: ") + std::strerror(errno));
  try
  {
    v4l2_capability capability{};
    if(xioctl(fd, VIDIOC_QUERYCAP, &capability) != 0)
      fail(std::string("not a Video4Linux2 device (VIDIOC_QUERYCAP: ") + std::strerror(errno) + ")");
    const std::uint32_t caps =
        (capability.capabilities & V4L2_CAP_DEVICE_CAPS) ? capability.device_caps : capability.capabilities;
    if(!(caps & V4L2_CAP_VIDEO_CAPTURE))
      fail("is no video capture device");
    if(!(caps & V4L2_CAP_STREAMING))
      fail("does not support streaming I/O");

    v4l2_format format{};
    format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    format.fmt.pix.width = static_cast<std::uint32_t>(settings_.width);
    format.fmt.pix.height = static_cast<std::uint32_t>(settings_.height);
    format.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
    format.fmt.pix.field = V4L2_FIELD_NONE;
    if(xioctl(fd, VIDIOC_S_FMT, &format) != 0)
      fail(std::string("VIDIOC_S_FMT YUYV ") + std::to_string(settings_.width) + "x" +
           std::to_string(settings_.height) + ": " + std::strerror(errno));
    // Drivers adjust what they cannot do instead of failing; the modules need exactly this.
    if(format.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV || static_cast<int>(format.fmt.pix.width) != settings_.width ||
       static_cast<int>(format.fmt.pix.height) != settings_.height)
      fail("offers " + fourcc(format.fmt.pix.pixelformat) + " " + std::to_string(format.fmt.pix.width) + "x" +
           std::to_string(format.fmt.pix.height) + " instead of YUYV " + std::to_string(settings_.width) + "x" +
           std::to_string(settings_.height) + " (the resolution comes from cameraIntrinsics.json)");
    bytesPerLine = format.fmt.pix.bytesperline ? static_cast<int>(format.fmt.pix.bytesperline) : settings_.width * 2;

    v4l2_streamparm parameters{};
    parameters.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if(xioctl(fd, VIDIOC_G_PARM, &parameters) == 0 && (parameters.parm.capture.capability & V4L2_CAP_TIMEPERFRAME))
    {
      parameters.parm.capture.timeperframe.numerator = 1;
      parameters.parm.capture.timeperframe.denominator = static_cast<std::uint32_t>(settings_.frameRate);
      if(xioctl(fd, VIDIOC_S_PARM, &parameters) != 0)
        fail("cannot set " + std::to_string(settings_.frameRate) + " frames a second: " + std::strerror(errno));
    }
    if(settings_.flip)
    {
      control(V4L2_CID_HFLIP, 1, "horizontal flip");
      control(V4L2_CID_VFLIP, 1, "vertical flip");
    }

    v4l2_requestbuffers request{};
    request.count = static_cast<std::uint32_t>(settings_.buffers);
    request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    request.memory = V4L2_MEMORY_MMAP;
    if(xioctl(fd, VIDIOC_REQBUFS, &request) != 0)
      fail(std::string("VIDIOC_REQBUFS (memory-mapped buffers): ") + std::strerror(errno));
    if(request.count < 2)
      fail("gives " + std::to_string(request.count) + " buffer(s); streaming needs at least 2");
    buffers.resize(request.count);
    for(std::uint32_t i = 0; i < request.count; ++i)
    {
      v4l2_buffer buffer{};
      buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      buffer.memory = V4L2_MEMORY_MMAP;
      buffer.index = i;
      if(xioctl(fd, VIDIOC_QUERYBUF, &buffer) != 0)
        fail("VIDIOC_QUERYBUF " + std::to_string(i) + ": " + std::strerror(errno));
      void* start = ::mmap(nullptr, buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, buffer.m.offset);
      if(start == MAP_FAILED)
        fail("mmap of buffer " + std::to_string(i) + ": " + std::strerror(errno));
      buffers[i] = {start, buffer.length};
      if(xioctl(fd, VIDIOC_QBUF, &buffer) != 0)
        fail("VIDIOC_QBUF " + std::to_string(i) + ": " + std::strerror(errno));
    }
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if(xioctl(fd, VIDIOC_STREAMON, &type) != 0)
      fail(std::string("VIDIOC_STREAMON: ") + std::strerror(errno));
    streaming = true;
  }
  catch(...)
  {
    release();
    throw;
  }
}

NaoCamera::~NaoCamera()
{
  release();
}

void NaoCamera::release()
{
  if(fd < 0)
    return;
  if(streaming)
  {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(fd, VIDIOC_STREAMOFF, &type);
    streaming = false;
  }
  for(const Buffer& buffer : buffers)
    if(buffer.start)
      ::munmap(buffer.start, buffer.length);
  buffers.clear();
  ::close(fd);
  fd = -1;
}

void NaoCamera::fail(const std::string& what) const
{
  throw CameraError(std::string("camera ") + (settings_.camera == CameraId::upper ? "upper" : "lower") + " (" +
                    settings_.device + "): " + what);
}

void NaoCamera::control(unsigned id, int value, const char* name)
{
  v4l2_control setting{};
  setting.id = id;
  setting.value = value;
  if(xioctl(fd, VIDIOC_S_CTRL, &setting) != 0)
    fail(std::string("cannot set the ") + name + ": " + std::strerror(errno));
}

bool NaoCamera::capture(Image& image, int timeoutMs)
{
  for(;;)
  {
    pollfd waiting{fd, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, timeoutMs);
    if(ready < 0 && errno == EINTR)
      continue;
    if(ready < 0)
      fail(std::string("poll: ") + std::strerror(errno));
    if(ready == 0)
      return false;
    if(waiting.revents & (POLLERR | POLLHUP | POLLNVAL))
      fail("the device reports an error (unplugged or reset?)");

    // Take every frame that is ready and keep the newest: a cycle slower than the camera
    // then works on the current image, not on one that waited in the queue.
    v4l2_buffer newest{};
    bool have = false;
    for(;;)
    {
      v4l2_buffer buffer{};
      buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      buffer.memory = V4L2_MEMORY_MMAP;
      if(xioctl(fd, VIDIOC_DQBUF, &buffer) != 0)
      {
        if(errno == EAGAIN)
          break;
        fail(std::string("VIDIOC_DQBUF: ") + std::strerror(errno));
      }
      if(buffer.index >= buffers.size())
        fail("VIDIOC_DQBUF returned buffer " + std::to_string(buffer.index) + " of " + std::to_string(buffers.size()));
      // A frame the driver flags as damaged is dropped; the next one is usually fine.
      if(buffer.flags & V4L2_BUF_FLAG_ERROR)
      {
        requeue(buffer);
        continue;
      }
      if(have)
        requeue(newest);
      newest = buffer;
      have = true;
    }
    if(!have)
      continue;
    copyYuyvFrame(static_cast<const std::uint8_t*>(buffers[newest.index].start),
                  newest.bytesused ? newest.bytesused : buffers[newest.index].length, bytesPerLine, settings_.width,
                  settings_.height, image, settings_.device);
    image.camera = settings_.camera;
    // Older drivers stamp with the wall clock; such a stamp is left out (0) rather than mixed in.
    const bool monotonic = (newest.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
    image.timestamp =
        monotonic ? static_cast<double>(newest.timestamp.tv_sec) + 1e-6 * static_cast<double>(newest.timestamp.tv_usec)
                  : 0.0;
    ++frames;
    requeue(newest);
    return true;
  }
}

void NaoCamera::requeue(v4l2_buffer& buffer)
{
  if(xioctl(fd, VIDIOC_QBUF, &buffer) != 0)
    fail(std::string("VIDIOC_QBUF: ") + std::strerror(errno));
}
} // namespace tessera
