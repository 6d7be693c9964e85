// libFuzzer target for the log reader: whatever the bytes, reading must end in a log or
// a LogError, never a crash, a hang or another exception. Built and run by Make/fuzz.sh.
// With TESSERA_FUZZ_SEED=FILE set, it writes a small valid log there to seed the corpus.
#include "Platform/Log/LogFile.h"

#include <cstdlib>

using namespace tessera;

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  if(const char* seed = std::getenv("TESSERA_FUZZ_SEED"))
  {
    LogHeader header;
    header.representations = {"FrameInfo", "Image"};
    LogWriter writer(seed, header);
    for(int f = 0; f < 3; ++f)
      writer.write({f,
                    {{"FrameInfo", {{"time", 0.1 * f}, {"frame", f}}},
                     {"Image", {{"width", 2}, {"height", 1}, {"yuyv", nlohmann::json::binary({1, 2, 3, 4})}}}}});
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const LogReader reader(std::vector<std::uint8_t>(data, data + size), "fuzz.log");
    for(std::size_t i = 0; i < reader.frameCount(); ++i)
    {
      try
      {
        reader.frame(i);
      }
      catch(const LogError&)
      {
      }
    }
  }
  catch(const LogError&)
  {
  }
  return 0;
}
