#include "Platform/Log/ImageCompression.h"

#include <cstring>
#include <stdexcept>
#include <string>

#ifdef TESSERA_LOG_COMPRESSION
#include <zstd.h>
#endif

namespace tessera
{
namespace
{
constexpr char magic[4] = {'T', 'Y', 'Z', '1'};
constexpr std::size_t blobHeader = 12; // magic, width, height
// Larger than any camera (1280 x 960), small enough that a corrupt size allocates nothing absurd.
constexpr std::uint32_t maxSide = 8192;

void putU32(std::uint8_t* p, std::uint32_t value)
{
  for(int i = 0; i < 4; ++i)
    p[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::uint32_t getU32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

/** YUYV -> Y plane, U plane, V plane, each row as differences from the left neighbour. */
void toPlanes(const std::uint8_t* yuyv, std::size_t width, std::size_t height, std::uint8_t* planes)
{
  const std::size_t pixels = width * height;
  std::uint8_t* y = planes;
  std::uint8_t* u = planes + pixels;
  std::uint8_t* v = u + pixels / 2;
  for(std::size_t row = 0; row < height; ++row)
  {
    const std::uint8_t* p = yuyv + row * width * 2;
    std::uint8_t lastY = 0, lastU = 0, lastV = 0;
    for(std::size_t pair = 0; pair < width / 2; ++pair, p += 4)
    {
      *y++ = static_cast<std::uint8_t>(p[0] - lastY);
      *y++ = static_cast<std::uint8_t>(p[2] - p[0]);
      lastY = p[2];
      *u++ = static_cast<std::uint8_t>(p[1] - lastU);
      lastU = p[1];
      *v++ = static_cast<std::uint8_t>(p[3] - lastV);
      lastV = p[3];
    }
  }
}

/** The inverse of toPlanes. */
void fromPlanes(const std::uint8_t* planes, std::size_t width, std::size_t height, std::uint8_t* yuyv)
{
  const std::size_t pixels = width * height;
  const std::uint8_t* y = planes;
  const std::uint8_t* u = planes + pixels;
  const std::uint8_t* v = u + pixels / 2;
  for(std::size_t row = 0; row < height; ++row)
  {
    std::uint8_t* p = yuyv + row * width * 2;
    std::uint8_t lastY = 0, lastU = 0, lastV = 0;
    for(std::size_t pair = 0; pair < width / 2; ++pair, p += 4)
    {
      p[0] = static_cast<std::uint8_t>(lastY + *y++);
      p[2] = static_cast<std::uint8_t>(p[0] + *y++);
      lastY = p[2];
      p[1] = lastU = static_cast<std::uint8_t>(lastU + *u++);
      p[3] = lastV = static_cast<std::uint8_t>(lastV + *v++);
    }
  }
}
} // namespace

bool compressibleImage(const std::vector<std::uint8_t>& yuyv, long long width, long long height)
{
  return width > 0 && height > 0 && width % 2 == 0 && width <= maxSide && height <= maxSide &&
         yuyv.size() == static_cast<std::size_t>(width * height * 2);
}

#ifdef TESSERA_LOG_COMPRESSION
struct ImageCompressor::Context
{
  ZSTD_CCtx* zstd = ZSTD_createCCtx();
  std::vector<std::uint8_t> planes;
  ~Context() { ZSTD_freeCCtx(zstd); }
};

bool imageCompressionAvailable()
{
  return true;
}

ImageCompressor::ImageCompressor(int level) : context(std::make_unique<Context>())
{
  if(level < 1 || level > maxImageCompressionLevel)
    throw std::invalid_argument("image compression level " + std::to_string(level) + " is not in 1.." +
                                std::to_string(maxImageCompressionLevel));
  if(!context->zstd)
    throw std::runtime_error("zstd: cannot create a compression context");
  ZSTD_CCtx_setParameter(context->zstd, ZSTD_c_compressionLevel, level);
  ZSTD_CCtx_setParameter(context->zstd, ZSTD_c_checksumFlag, 1);
}

std::vector<std::uint8_t> ImageCompressor::compress(const std::vector<std::uint8_t>& yuyv, int width, int height)
{
  if(!compressibleImage(yuyv, width, height))
    throw std::invalid_argument("compress: " + std::to_string(yuyv.size()) + " bytes are no " + std::to_string(width) +
                                " x " + std::to_string(height) + " YUYV image");
  context->planes.resize(yuyv.size());
  toPlanes(yuyv.data(), static_cast<std::size_t>(width), static_cast<std::size_t>(height), context->planes.data());
  std::vector<std::uint8_t> blob(blobHeader + ZSTD_compressBound(yuyv.size()));
  std::memcpy(blob.data(), magic, 4);
  putU32(blob.data() + 4, static_cast<std::uint32_t>(width));
  putU32(blob.data() + 8, static_cast<std::uint32_t>(height));
  const std::size_t size = ZSTD_compress2(context->zstd, blob.data() + blobHeader, blob.size() - blobHeader,
                                          context->planes.data(), context->planes.size());
  if(ZSTD_isError(size))
    throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(size));
  blob.resize(blobHeader + size);
  return blob;
}

std::vector<std::uint8_t> decompressImage(const std::vector<std::uint8_t>& blob)
{
  if(blob.size() < blobHeader || std::memcmp(blob.data(), magic, 4) != 0)
    throw std::runtime_error("not a compressed image (no \"TYZ1\" at its start)");
  const std::uint32_t width = getU32(blob.data() + 4), height = getU32(blob.data() + 8);
  if(width == 0 || height == 0 || width % 2 || width > maxSide || height > maxSide)
    throw std::runtime_error("compressed image of impossible size " + std::to_string(width) + " x " +
                             std::to_string(height));
  const std::size_t bytes = std::size_t(width) * height * 2;
  const unsigned long long declared = ZSTD_getFrameContentSize(blob.data() + blobHeader, blob.size() - blobHeader);
  if(declared != bytes)
    throw std::runtime_error("compressed image: its zstd frame is damaged or does not hold " + std::to_string(width) +
                             " x " + std::to_string(height) + " pixels");
  std::vector<std::uint8_t> planes(bytes);
  const std::size_t size =
      ZSTD_decompress(planes.data(), planes.size(), blob.data() + blobHeader, blob.size() - blobHeader);
  if(ZSTD_isError(size) || size != bytes)
    throw std::runtime_error(std::string("compressed image is damaged: zstd: ") +
                             (ZSTD_isError(size) ? ZSTD_getErrorName(size) : "short frame"));
  std::vector<std::uint8_t> yuyv(bytes);
  fromPlanes(planes.data(), width, height, yuyv.data());
  return yuyv;
}
#else
struct ImageCompressor::Context
{
};

bool imageCompressionAvailable()
{
  return false;
}

ImageCompressor::ImageCompressor(int)
{
  throw std::invalid_argument("this build has no image compression (built without zstd)");
}

std::vector<std::uint8_t> ImageCompressor::compress(const std::vector<std::uint8_t>&, int, int)
{
  return {};
}

std::vector<std::uint8_t> decompressImage(const std::vector<std::uint8_t>&)
{
  throw std::runtime_error("the image is compressed with zstd, and this build has none (TESSERA_LOG_COMPRESSION is off:"
                           " the 32-bit NAO cross-build); read the log with a host build");
}
#endif

ImageCompressor::~ImageCompressor() = default;
} // namespace tessera
