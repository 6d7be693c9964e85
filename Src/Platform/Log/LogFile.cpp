#include "Platform/Log/LogFile.h"

#include "Libs/Mcap/Crc32.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace tessera
{
namespace
{
// A record's head: fixarray of 2, uint 32 (the CRC), bin 32 (the payload's length).
constexpr std::size_t recordHead = 11;
// No frame is this large (two 1280 x 960 images are 5 MB raw): a longer one is corruption,
// and nothing that large is ever allocated for it.
constexpr std::uint64_t maxFrameBytes = std::uint64_t(256) << 20;

std::uint32_t bigEndian32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | static_cast<std::uint32_t>(p[3]);
}

void putBigEndian32(char* p, std::uint32_t value)
{
  for(int i = 0; i < 4; ++i)
    p[i] = static_cast<char>(value >> (24 - 8 * i));
}

bool isImage(const nlohmann::json& value)
{
  return value.is_object() && value.contains("yuyv") && value["yuyv"].is_binary() && value.contains("width") &&
         value["width"].is_number_integer() && value.contains("height") && value["height"].is_number_integer();
}

/** Replaces every image's pixels in `values` (a frame's representations) by their compressed blob. */
void compressImages(nlohmann::json& values, ImageCompressor& compressor)
{
  for(auto& [name, value] : values.items())
  {
    if(!isImage(value))
      continue;
    auto& pixels = value["yuyv"].get_binary();
    const long long width = value["width"], height = value["height"];
    if(!pixels.has_subtype() && compressibleImage(pixels, width, height))
      value["yuyv"] = nlohmann::json::binary(
          compressor.compress(pixels, static_cast<int>(width), static_cast<int>(height)), compressedImageType);
  }
}

/** The inverse of compressImages, anywhere in `value`. Throws std::runtime_error on a damaged image. */
void decompressImages(nlohmann::json& value)
{
  if(value.is_binary() && value.get_binary().has_subtype() && value.get_binary().subtype() == compressedImageType)
    value = nlohmann::json::binary(decompressImage(value.get_binary()));
  else if(value.is_structured())
    for(auto& item : value)
      decompressImages(item);
}
} // namespace

LogWriter::LogWriter(const std::filesystem::path& file, const LogHeader& header, int compressionLevel) : file_(file)
{
  if(compressionLevel < 0 || compressionLevel > maxImageCompressionLevel)
    throw LogError(file.string() + ": image compression level " + std::to_string(compressionLevel) + " is not in 0.." +
                   std::to_string(maxImageCompressionLevel));
  if(compressionLevel > 0 && imageCompressionAvailable())
    compressor = std::make_unique<ImageCompressor>(compressionLevel);
  stream.open(file, std::ios::binary | std::ios::trunc);
  if(!stream)
    throw LogError(file.string() + ": cannot be written");
  const nlohmann::json json = {{"format", logFormatName},
                               {"version", logFormatVersion},
                               {"representations", header.representations},
                               {"settings", header.settings},
                               {"recordedWith", header.recordedWith}};
  nlohmann::json::to_msgpack(json, nlohmann::detail::output_adapter<char>(stream));
  if(!stream)
    throw LogError(file.string() + ": writing the header failed");
}

void LogWriter::write(const LogFrame& frame)
{
  nlohmann::json json = {{"frame", frame.frame}, {"representations", frame.representations}};
  if(compressor)
    compressImages(json["representations"], *compressor);
  const std::vector<std::uint8_t> payload = nlohmann::json::to_msgpack(json);
  if(payload.size() > maxFrameBytes)
    throw LogError(file_.string() + ": frame " + std::to_string(frame.frame) + " is " + std::to_string(payload.size()) +
                   " bytes, more than a log frame may hold");
  char head[recordHead] = {'\x92', '\xce', 0, 0, 0, 0, '\xc6', 0, 0, 0, 0};
  putBigEndian32(head + 2, crc32(payload.data(), payload.size()));
  putBigEndian32(head + 7, static_cast<std::uint32_t>(payload.size()));
  stream.write(head, recordHead);
  stream.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  stream.flush(); // a crash or a kill leaves a log that ends with a whole frame, mostly
  if(!stream)
    throw LogError(file_.string() + ": writing frame " + std::to_string(frame.frame) + " failed");
  ++frames;
}

LogReader::LogReader(const std::filesystem::path& file) : name(file.string())
{
  auto in = std::make_unique<std::ifstream>(file, std::ios::binary);
  if(!*in || std::filesystem::is_directory(file))
    throw LogError(name + ": cannot be read");
  in->seekg(0, std::ios::end);
  size = static_cast<std::uint64_t>(std::max<std::streamoff>(0, in->tellg()));
  stream = std::move(in);
  index();
}

LogReader::LogReader(const std::vector<std::uint8_t>& bytes, std::string name)
    : name(std::move(name)), stream(std::make_unique<std::istringstream>(std::string(bytes.begin(), bytes.end()))),
      size(bytes.size())
{
  index();
}

std::vector<std::uint8_t> LogReader::read(std::uint64_t offset, std::uint64_t count) const
{
  std::vector<std::uint8_t> bytes;
  if(offset >= size)
    return bytes;
  bytes.resize(static_cast<std::size_t>(std::min(count, size - offset)));
  stream->clear();
  stream->seekg(static_cast<std::streamoff>(offset));
  stream->read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if(stream->gcount() != static_cast<std::streamsize>(bytes.size()))
    throw LogError(name + ": reading " + std::to_string(bytes.size()) + " bytes at byte " + std::to_string(offset) +
                   " failed (did the file change while it was read?)");
  return bytes;
}

std::string LogReader::where(std::size_t frame, std::uint64_t offset) const
{
  return name + ": frame " + std::to_string(frame) + " (byte " + std::to_string(offset) + ")";
}

void LogReader::readHeader()
{
  if(size == 0)
    throw LogError(name + ": empty file, not a Tessera log");
  // A header is a few hundred bytes; one larger than this is no header.
  const std::vector<std::uint8_t> start = read(0, 1 << 20);
  std::optional<std::size_t> length;
  try
  {
    length = messagePackValueSize(start.data(), start.size());
  }
  catch(const LogError& e)
  {
    throw LogError(name + ": header: " + e.what() + " (not a Tessera log?)");
  }
  if(!length)
    throw LogError(name + ": header is truncated");
  headerSize = *length;
  nlohmann::json header;
  try
  {
    header = nlohmann::json::from_msgpack(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(*length));
  }
  catch(const nlohmann::json::exception& e)
  {
    throw LogError(name + ": header is corrupted: " + e.what());
  }
  if(!header.is_object() || !header.contains("format") || header["format"] != logFormatName)
    throw LogError(name + ": not a Tessera log (the header has no \"format\": \"" + logFormatName + "\")");
  const nlohmann::json& version = header.contains("version") ? header["version"] : nlohmann::json();
  if(!version.is_number_integer())
    throw LogError(name + ": header has no integer \"version\"");
  // Compared as the 64-bit number it is: a version of 2^31 must not wrap into a negative int.
  if(version.is_number_unsigned() ? version.get<std::uint64_t>() > std::uint64_t(logFormatVersion)
                                  : version.get<std::int64_t>() > logFormatVersion)
    throw LogError(name + ": written in log format version " + version.dump() + ", newer than this build reads (" +
                   std::to_string(logFormatVersion) + "); update Tessera");
  if(version.is_number_unsigned() ? version.get<std::uint64_t>() == 0 : version.get<std::int64_t>() < 1)
    throw LogError(name + ": header \"version\" " + version.dump() + " is no log format version (1.." +
                   std::to_string(logFormatVersion) + ")");
  header_.version = version.get<int>();
  if(!header.contains("representations") || !header["representations"].is_array())
    throw LogError(name + ": header has no \"representations\" list");
  for(const auto& entry : header["representations"])
  {
    if(!entry.is_string())
      throw LogError(name + ": header: \"representations\" must hold names");
    header_.representations.push_back(entry);
  }
  header_.settings = header.value("settings", nlohmann::json::object());
  header_.recordedWith = header.value("recordedWith", nlohmann::json::object());
  if(!header_.settings.is_object() || !header_.recordedWith.is_object())
    throw LogError(name + ": header: \"settings\" and \"recordedWith\" must be maps");
}

void LogReader::index()
{
  readHeader();
  if(header_.version == 1)
    return indexVersion1(headerSize);
  std::uint64_t position = headerSize;
  while(position < size)
  {
    const std::string here = where(records.size(), position);
    const std::string before = "; " + std::to_string(records.size()) + " whole frames before it";
    const std::vector<std::uint8_t> head = read(position, recordHead);
    if(head.size() < recordHead)
    {
      damage_ = here + " is truncated" + before;
      return;
    }
    if(head[0] != 0x92 || head[1] != 0xce || head[6] != 0xc6)
    {
      damage_ = here + " is corrupted: no frame record begins there" + before;
      return;
    }
    const std::uint64_t length = bigEndian32(head.data() + 7);
    if(length > maxFrameBytes)
    {
      damage_ =
          here + " is corrupted: it declares " + std::to_string(length) + " bytes, more than a frame holds" + before;
      return;
    }
    if(length > size - position - recordHead)
    {
      damage_ = here + " is truncated: it declares " + std::to_string(length) + " bytes, the file holds " +
                std::to_string(size - position - recordHead) + before;
      return;
    }
    records.push_back({position + recordHead, length, bigEndian32(head.data() + 2)});
    position += recordHead + length;
  }
}

void LogReader::indexVersion1(std::uint64_t position)
{
  // A version-1 frame says how long it is only through its structure: it is scanned in a
  // window that starts at 1 MiB and grows until the frame fits, so memory stays near the
  // largest frame, never the file.
  std::uint64_t window = 1 << 20;
  while(position < size)
  {
    const std::string here = where(records.size(), position);
    const std::string before = "; " + std::to_string(records.size()) + " whole frames before it";
    for(;;)
    {
      const std::vector<std::uint8_t> bytes = read(position, window);
      std::optional<std::size_t> length;
      try
      {
        length = messagePackValueSize(bytes.data(), bytes.size());
      }
      catch(const LogError& e)
      {
        damage_ = here + " is corrupted: " + e.what() + before;
        return;
      }
      if(length)
      {
        records.push_back({position, *length, 0});
        position += *length;
        break;
      }
      if(bytes.size() < window) // the frame runs past the end of the file
      {
        damage_ = here + " is truncated" + before;
        return;
      }
      if(window >= maxFrameBytes)
      {
        damage_ = here + " is corrupted: longer than a frame can be" + before;
        return;
      }
      window *= 4;
    }
  }
}

LogFrame LogReader::frame(std::size_t index) const
{
  if(index >= records.size())
    throw LogError(name + ": no frame " + std::to_string(index) + " (the log has " + std::to_string(records.size()) +
                   ")");
  const Record& record = records[index];
  const std::string here = where(index, record.begin - (header_.version == 1 ? 0 : recordHead));
  const std::vector<std::uint8_t> bytes = read(record.begin, record.size);
  if(header_.version >= 2 && crc32(bytes.data(), bytes.size()) != record.crc)
    throw LogError(here + " is corrupted: its checksum does not match");
  nlohmann::json json;
  try
  {
    json = nlohmann::json::from_msgpack(bytes);
  }
  catch(const nlohmann::json::exception& e)
  {
    throw LogError(here + " is corrupted: " + e.what());
  }
  if(!json.is_object() || !json.contains("frame") || !json["frame"].is_number_integer() ||
     !json.contains("representations") || !json["representations"].is_object())
    throw LogError(here + " is corrupted: expected {\"frame\": integer, \"representations\": map}");
  try
  {
    decompressImages(json["representations"]);
  }
  catch(const std::runtime_error& e)
  {
    throw LogError(here + ": " + e.what());
  }
  LogFrame frame;
  frame.frame = json["frame"];
  frame.representations = std::move(json["representations"]);
  return frame;
}

void refuseToOverwrite(const std::filesystem::path& input, const std::filesystem::path& output)
{
  std::error_code error;
  if(std::filesystem::equivalent(input, output, error))
    throw LogError(output.string() + " is the log being read (" + input.string() +
                   "); write to another file, the input would be lost");
}

std::size_t cutLog(const std::filesystem::path& input, const std::filesystem::path& output, std::size_t first,
                   std::size_t last, int compressionLevel)
{
  refuseToOverwrite(input, output);
  const LogReader reader(input);
  LogWriter writer(output, reader.header(), compressionLevel);
  for(std::size_t i = first; i <= last && i < reader.frameCount(); ++i)
    writer.write(reader.frame(i));
  return static_cast<std::size_t>(writer.framesWritten());
}
} // namespace tessera
