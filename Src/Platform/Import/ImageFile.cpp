#include "Platform/Import/ImageFile.h"

#include "Libs/Colour/FullRangeYuv.h"
#include "Platform/Import/ImageTable.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>

namespace tessera
{
namespace
{
std::string lowerExtension(const std::filesystem::path& file)
{
  std::string extension = file.extension().string();
  for(char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::string size(int width, int height)
{
  return std::to_string(width) + " x " + std::to_string(height);
}

Image readRaw(const std::filesystem::path& file, const CameraInfo& model)
{
  std::ifstream stream(file, std::ios::binary);
  if(!stream)
    throw ImportError(file.string() + ": cannot be opened");
  Image image;
  image.resize(model.width, model.height);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
  if(bytes.size() != image.yuyv.size())
    throw ImportError(file.string() + ": " + std::to_string(bytes.size()) + " bytes, but raw YUYV of the " +
                      enumName(model.camera) + " camera's " + size(model.width, model.height) + " pixels holds " +
                      std::to_string(image.yuyv.size()));
  image.yuyv = bytes;
  return image;
}
} // namespace

Image readCameraImage(const std::filesystem::path& file, const CameraInfo& model)
{
  if(!std::filesystem::is_regular_file(file))
    throw ImportError(file.string() + ": no such image file");
  const std::string extension = lowerExtension(file);
  Image image;
  if(extension == ".yuv" || extension == ".yuyv")
    image = readRaw(file, model);
  else
  {
    cv::Mat bgr;
    try
    {
      bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
    }
    catch(const cv::Exception&)
    {
      // OpenCV throws on some damaged files and returns nothing on others: both undecodable.
    }
    if(bgr.empty())
      throw ImportError(file.string() + ": cannot be decoded as an image (JPEG, PNG, or raw YUYV named .yuv)");
    if(bgr.cols % 2 != 0)
      throw ImportError(file.string() + ": " + size(bgr.cols, bgr.rows) +
                        " pixels; YUV422 pairs pixels, so the width must be even");
    const double aspect = static_cast<double>(bgr.cols) / bgr.rows,
                 modelAspect = static_cast<double>(model.width) / model.height;
    if(std::abs(aspect / modelAspect - 1.0) > 0.01)
      throw ImportError(file.string() + ": " + size(bgr.cols, bgr.rows) + " pixels, not the aspect ratio of the " +
                        enumName(model.camera) + " camera's " + size(model.width, model.height) +
                        " (a cropped image has other opening angles)");
    if(bgr.cols > CameraInfo::maxSide || bgr.rows > CameraInfo::maxSide)
      throw ImportError(file.string() + ": " + size(bgr.cols, bgr.rows) + " pixels, more than " +
                        std::to_string(CameraInfo::maxSide) + " a side");
    image.resize(bgr.cols, bgr.rows);
    for(int row = 0; row < bgr.rows; ++row)
      rgbRowToYuyv(bgr.ptr<std::uint8_t>(row), bgr.cols, bgrLayout,
                   image.yuyv.data() + static_cast<std::size_t>(row) * bgr.cols * 2);
  }
  image.camera = model.camera;
  return image;
}

void writeRgbImage(const std::filesystem::path& file, const std::vector<std::uint8_t>& rgb, int width, int height,
                   int jpegQuality)
{
  const std::string extension = lowerExtension(file);
  std::vector<int> parameters;
  if(extension == ".jpg" || extension == ".jpeg")
  {
    if(jpegQuality < 1 || jpegQuality > 100)
      throw ImportError(file.string() + ": JPEG quality " + std::to_string(jpegQuality) + " is not in 1..100");
    parameters = {cv::IMWRITE_JPEG_QUALITY, jpegQuality};
  }
  else if(extension != ".png")
    throw ImportError(file.string() + ": write .png or .jpg, not '" + extension + "'");
  cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  bool written = false;
  try
  {
    written = cv::imwrite(file.string(), bgr, parameters);
  }
  catch(const cv::Exception& e)
  {
    throw ImportError(file.string() + ": cannot be written: " + e.what());
  }
  if(!written)
    throw ImportError(file.string() + ": cannot be written");
}
} // namespace tessera
