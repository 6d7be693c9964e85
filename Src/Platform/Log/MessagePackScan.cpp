#include "Platform/Log/MessagePackScan.h"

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
} // namespace tessera
