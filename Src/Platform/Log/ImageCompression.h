// Camera images compressed losslessly for a log. The YUYV bytes are split into their Y, U
// and V planes and each sample is replaced by its difference from its left neighbour (PNG's
// "Sub" filter): neighbours in one plane are alike, while interleaved Y and chroma bytes are
// not, so a general-purpose compressor finds far more to share. The three planes of
// differences are one zstd frame, with zstd's checksum so that a damaged image is an error
// rather than wrong pixels.
// A compressed image is a blob of its own: "TYZ1", width and height (u32, little-endian),
// then the zstd frame; it decompresses without anything around it.
// Builds without zstd (TESSERA_LOG_COMPRESSION off: the 32-bit NAO cross-build) write
// images raw and refuse compressed ones with a message that says so.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace tessera
{
constexpr int defaultImageCompressionLevel = 3; // zstd's default: ~100 MB/s a core here, see README
constexpr int maxImageCompressionLevel = 19;

/** Whether this build can compress and decompress images (it was built with zstd). */
bool imageCompressionAvailable();

class ImageCompressor
{
public:
  /** zstd `level` in 1..maxImageCompressionLevel; throws std::invalid_argument otherwise or without zstd. */
  explicit ImageCompressor(int level);
  ~ImageCompressor();
  ImageCompressor(const ImageCompressor&) = delete;
  ImageCompressor& operator=(const ImageCompressor&) = delete;

  /** The blob of a `width` x `height` YUYV image (`width` even, yuyv.size() == 2 * width * height). */
  std::vector<std::uint8_t> compress(const std::vector<std::uint8_t>& yuyv, int width, int height);

private:
  struct Context;
  std::unique_ptr<Context> context;
};

/** Whether `yuyv` is the size a `width` x `height` image has and its rows split into planes. */
bool compressibleImage(const std::vector<std::uint8_t>& yuyv, long long width, long long height);

/** The YUYV bytes of a blob `compress` made; std::runtime_error saying what is wrong with a damaged one. */
std::vector<std::uint8_t> decompressImage(const std::vector<std::uint8_t>& blob);
} // namespace tessera
