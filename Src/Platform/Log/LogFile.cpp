#include "Platform/Log/LogFile.h"

#include <iterator>

namespace tessera
{
namespace
{
std::uint64_t bigEndian(const std::uint8_t* p, int bytes)
{
  std::uint64_t value = 0;
  for(int i = 0; i < bytes; ++i)
    value = (value << 8) | p[i];
  return value;
}

nlohmann::json decode(const std::vector<std::uint8_t>& bytes, std::size_t begin, std::size_t size)
{
  return nlohmann::json::from_msgpack(bytes.begin() + static_cast<long>(begin),
                                      bytes.begin() + static_cast<long>(begin + size));
}
} // namespace

std::optional<std::size_t> messagePackValueSize(const std::uint8_t* data, std::size_t size, int)
{
  // Walks the value's headers without decoding it: `pending` counts the values still to
  // be skipped. Every value takes at least one byte, so more pending values than bytes
  // left means the value is cut off, however large its declared counts.
  std::size_t position = 0;
  std::uint64_t pending = 1;
  while(pending > 0)
  {
    if(position >= size || pending > size - position)
      return std::nullopt;
    --pending;
    const std::uint8_t type = data[position];
    std::uint64_t header = 1, payload = 0, children = 0;
    auto lengthField = [&](int bytes) -> bool
    {
      if(position + 1 + static_cast<std::size_t>(bytes) > size)
        return false;
      payload = bigEndian(data + position + 1, bytes);
      header = 1 + static_cast<std::uint64_t>(bytes);
      return true;
    };
    auto countField = [&](int bytes, std::uint64_t perEntry) -> bool
    {
      if(!lengthField(bytes))
        return false;
      children = payload * perEntry;
      payload = 0;
      return true;
    };
    bool complete = true;
    if(type <= 0x7f || type >= 0xe0 || type == 0xc0 || type == 0xc2 || type == 0xc3)
      ;
    else if(type >= 0x80 && type <= 0x8f)
      children = 2u * (type & 0x0fu);
    else if(type >= 0x90 && type <= 0x9f)
      children = type & 0x0fu;
    else if(type >= 0xa0 && type <= 0xbf)
      payload = type & 0x1fu;
    else
      switch(type)
      {
      case 0xc4:
        complete = lengthField(1);
        break; // bin 8/16/32
      case 0xc5:
        complete = lengthField(2);
        break;
      case 0xc6:
        complete = lengthField(4);
        break;
      case 0xc7:
        complete = lengthField(1);
        ++header;
        break; // ext 8/16/32: length, then type byte
      case 0xc8:
        complete = lengthField(2);
        ++header;
        break;
      case 0xc9:
        complete = lengthField(4);
        ++header;
        break;
      case 0xca:
        payload = 4;
        break; // float 32/64
      case 0xcb:
        payload = 8;
        break;
      case 0xcc:
      case 0xd0:
        payload = 1;
        break; // (u)int 8/16/32/64
      case 0xcd:
      case 0xd1:
        payload = 2;
        break;
      case 0xce:
      case 0xd2:
        payload = 4;
        break;
      case 0xcf:
      case 0xd3:
        payload = 8;
        break;
      case 0xd4:
        payload = 2;
        break; // fixext 1/2/4/8/16, with the type byte
      case 0xd5:
        payload = 3;
        break;
      case 0xd6:
        payload = 5;
        break;
      case 0xd7:
        payload = 9;
        break;
      case 0xd8:
        payload = 17;
        break;
      case 0xd9:
        complete = lengthField(1);
        break; // str 8/16/32
      case 0xda:
        complete = lengthField(2);
        break;
      case 0xdb:
        complete = lengthField(4);
        break;
      case 0xdc:
        complete = countField(2, 1);
        break; // array 16/32
      case 0xdd:
        complete = countField(4, 1);
        break;
      case 0xde:
        complete = countField(2, 2);
        break; // map 16/32
      case 0xdf:
        complete = countField(4, 2);
        break;
      default:
        throw LogError("byte " + std::to_string(type) + " (0xc1) begins no MessagePack value");
      }
    if(!complete || header + payload > size - position)
      return std::nullopt;
    position += header + payload;
    pending += children;
  }
  return position;
}

LogWriter::LogWriter(const std::filesystem::path& file, const LogHeader& header) : file_(file)
{
  stream.open(file, std::ios::binary | std::ios::trunc);
  if(!stream)
    throw LogError(file.string() + ": cannot be written");
  const nlohmann::json json = {{"format", logFormatName},
                               {"version", header.version},
                               {"representations", header.representations},
                               {"settings", header.settings},
                               {"recordedWith", header.recordedWith}};
  nlohmann::json::to_msgpack(json, nlohmann::detail::output_adapter<char>(stream));
}

void LogWriter::write(const LogFrame& frame)
{
  const nlohmann::json json = {{"frame", frame.frame}, {"representations", frame.representations}};
  nlohmann::json::to_msgpack(json, nlohmann::detail::output_adapter<char>(stream));
  stream.flush(); // a crash or a kill leaves a log that ends with a whole frame, mostly
  if(!stream)
    throw LogError(file_.string() + ": writing frame " + std::to_string(frame.frame) + " failed");
  ++frames;
}

LogReader::LogReader(const std::filesystem::path& file) : name(file.string())
{
  std::ifstream stream(file, std::ios::binary);
  if(!stream)
    throw LogError(name + ": cannot be read");
  bytes.assign(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
  index();
}

LogReader::LogReader(std::vector<std::uint8_t> data, std::string name) : name(std::move(name)), bytes(std::move(data))
{
  index();
}

void LogReader::index()
{
  if(bytes.empty())
    throw LogError(name + ": empty file, not a Tessera log");
  std::optional<std::size_t> headerSize;
  try
  {
    headerSize = messagePackValueSize(bytes.data(), bytes.size());
  }
  catch(const LogError& e)
  {
    throw LogError(name + ": header: " + e.what() + " (not a Tessera log?)");
  }
  if(!headerSize)
    throw LogError(name + ": header is truncated");
  nlohmann::json header;
  try
  {
    header = decode(bytes, 0, *headerSize);
  }
  catch(const nlohmann::json::exception& e)
  {
    throw LogError(name + ": header is corrupted: " + e.what());
  }
  if(!header.is_object() || !header.contains("format") || header["format"] != logFormatName)
    throw LogError(name + ": not a Tessera log (the header has no \"format\": \"" + logFormatName + "\")");
  if(!header.contains("version") || !header["version"].is_number_integer())
    throw LogError(name + ": header has no integer \"version\"");
  header_.version = header["version"];
  if(header_.version > logFormatVersion)
    throw LogError(name + ": written in log format version " + std::to_string(header_.version) +
                   ", newer than this build reads (" + std::to_string(logFormatVersion) + "); update Tessera");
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

  std::size_t position = *headerSize;
  while(position < bytes.size())
  {
    const std::string where =
        name + ": frame " + std::to_string(offsets.size()) + " (byte " + std::to_string(position) + ")";
    try
    {
      const auto size = messagePackValueSize(bytes.data() + position, bytes.size() - position);
      if(!size)
      {
        damage_ = where + " is truncated; " + std::to_string(offsets.size()) + " whole frames before it";
        return;
      }
      offsets.emplace_back(position, *size);
      position += *size;
    }
    catch(const LogError& e)
    {
      damage_ =
          where + " is corrupted: " + e.what() + "; " + std::to_string(offsets.size()) + " whole frames before it";
      return;
    }
  }
}

LogFrame LogReader::frame(std::size_t index) const
{
  if(index >= offsets.size())
    throw LogError(name + ": no frame " + std::to_string(index) + " (the log has " + std::to_string(offsets.size()) +
                   ")");
  const std::string where = name + ": frame " + std::to_string(index);
  nlohmann::json json;
  try
  {
    json = decode(bytes, offsets[index].first, offsets[index].second);
  }
  catch(const nlohmann::json::exception& e)
  {
    throw LogError(where + " is corrupted: " + e.what());
  }
  if(!json.is_object() || !json.contains("frame") || !json["frame"].is_number_integer() ||
     !json.contains("representations") || !json["representations"].is_object())
    throw LogError(where + " is corrupted: expected {\"frame\": integer, \"representations\": map}");
  LogFrame frame;
  frame.frame = json["frame"];
  frame.representations = std::move(json["representations"]);
  return frame;
}

std::size_t cutLog(const std::filesystem::path& input, const std::filesystem::path& output, std::size_t first,
                   std::size_t last)
{
  const LogReader reader(input);
  LogWriter writer(output, reader.header());
  for(std::size_t i = first; i <= last && i < reader.frameCount(); ++i)
    writer.write(reader.frame(i));
  return static_cast<std::size_t>(writer.framesWritten());
}
} // namespace tessera
