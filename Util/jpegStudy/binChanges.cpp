// How a second log's images (the same frames, e.g. through JPEG) move the pixels of the first's across
// the histogram's bins (Libs/Colour/ColourClassifier.h, default thresholds), every 10th frame:
// binChanges FIRST.log SECOND.log
#include "Libs/Colour/ColourClassifier.h"
#include "Platform/Log/LogFile.h"
#include "Representations/Infrastructure/Image.h"
#include <cmath>
#include <cstdio>
using namespace tessera;
int main(int argc, char** argv)
{
  LogReader direct(argv[1]), jpeg(argv[2]);
  const ColourThresholds t;
  long total = 0, same = 0, toChromatic = 0, toAchromatic = 0, quadrant = 0, layer = 0;
  double sumR = 0, sumR2 = 0;
  long nearThreshold = 0;
  for(std::size_t i = 0; i < direct.frameCount(); i += 10)
  {
    const Image a = direct.frame(i).representations.at("Image").get<Image>();
    const Image b = jpeg.frame(i).representations.at("Image").get<Image>();
    for(int y = 0; y < a.height; ++y)
      for(int x = 0; x < a.width; ++x)
      {
        const int ya = a.y(x, y), ua = a.u(x, y), va = a.v(x, y), yb = b.y(x, y), ub = b.u(x, y), vb = b.v(x, y);
        const std::size_t ba = ColourClassifier::classify(t, ya, ua, va),
                          bb = ColourClassifier::classify(t, yb, ub, vb);
        const double ra = std::hypot(ua - 128.0, va - 128.0), rb = std::hypot(ub - 128.0, vb - 128.0);
        ++total;
        sumR += rb - ra;
        sumR2 += (rb - ra) * (rb - ra);
        nearThreshold += std::abs(ra - t.chromaRadius) < 2.0;
        if(ba == bb)
        {
          ++same;
          continue;
        }
        const bool ca = ra >= t.chromaRadius, cb = rb >= t.chromaRadius;
        if(!ca && cb)
          ++toChromatic;
        else if(ca && !cb)
          ++toAchromatic;
        else if(ca && cb && ((ua >= 128) != (ub >= 128) || (va >= 128) != (vb >= 128)))
          ++quadrant;
        else
          ++layer;
      }
  }
  const double n = total;
  std::printf("pixels %ld: bin changed %.2f %% (to chromatic %.2f, to achromatic %.2f, Cb/Cr sign %.2f, Y %.2f); "
              "chroma radius change mean %+.3f sd %.3f; within 2 of the radius threshold %.2f %%\n",
              total, 100 * (total - same) / n, 100 * toChromatic / n, 100 * toAchromatic / n, 100 * quadrant / n,
              100 * layer / n, sumR / n, std::sqrt(sumR2 / n - (sumR / n) * (sumR / n)), 100 * nearThreshold / n);
}
