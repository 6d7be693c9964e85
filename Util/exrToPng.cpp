// Converts one HDR panorama (OpenEXR, linear light) to an 8-bit sRGB-ish PNG for the
// simulator's backdrop: scale by an exposure, clamp to [0, 1], gamma 1/2.2.
// Built and run by Util/fetchBackdrops.sh before the project itself is configured,
// so it depends on nothing but OpenCV.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv)
{
  if(argc < 3 || argc > 4)
  {
    std::fprintf(stderr, "usage: %s input.exr output.png [exposure]\n", argv[0]);
    return 2;
  }
  // Debian's OpenCV 4.6 reads EXR by default; older builds need this switch, set it anyway.
  setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
  const cv::Mat hdr = cv::imread(argv[1], cv::IMREAD_UNCHANGED);
  if(hdr.empty() || (hdr.channels() != 3 && hdr.channels() != 4))
  {
    std::fprintf(stderr, "exrToPng: cannot read '%s' as a 3- or 4-channel EXR image\n", argv[1]);
    return 1;
  }
  const double exposure = argc == 4 ? std::atof(argv[3]) : 1.0;
  cv::Mat linear;
  hdr.convertTo(linear, CV_32F, exposure);
  if(linear.channels() == 4)
  {
    std::vector<cv::Mat> planes; // drop alpha
    cv::split(linear, planes);
    planes.resize(3);
    cv::merge(planes, linear);
  }
  // DWA compression leaves small negative values; the sun or lamps exceed 1.
  cv::min(cv::max(linear, 0.0), 1.0, linear);
  cv::pow(linear, 1.0 / 2.2, linear);
  cv::Mat out;
  linear.convertTo(out, CV_8U, 255.0, 0.5);
  if(!cv::imwrite(argv[2], out))
  {
    std::fprintf(stderr, "exrToPng: cannot write '%s'\n", argv[2]);
    return 1;
  }
  return 0;
}
