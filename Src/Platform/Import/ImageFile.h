// Camera pictures on disk to the NAO's YUYV and back: JPEG and PNG through OpenCV, converted
// with the camera's own colour space (BT.601 full range, Libs/Colour/FullRangeYuv.h, the one
// the simulator renders into), or raw YUYV as the NAO's driver delivers it.
#pragma once

#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace tessera
{
/**
 * The picture in `file`: a raw YUYV file (.yuv, .yuyv) of `model`'s resolution, or anything
 * OpenCV decodes (JPEG, PNG) of an even width and `model`'s aspect ratio (a crop would change
 * the opening angles). A missing, unreadable, undecodable or misshapen file is an ImportError
 * naming it.
 */
Image readCameraImage(const std::filesystem::path& file, const CameraInfo& model);

/**
 * Writes `width` x `height` RGB pixels (rows top to bottom) to `file`, as its extension says:
 * .png lossless, .jpg/.jpeg at `jpegQuality` (1..100; libjpeg's 4:2:0 chroma, as cameras write it).
 */
void writeRgbImage(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgb, int width, int height,
                   int jpegQuality = 90);
} // namespace tessera
