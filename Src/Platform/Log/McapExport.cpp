#include "Platform/Log/McapExport.h"

#include "Representations/Infrastructure/FrameInfo.h"

namespace tessera
{
namespace
{
using json = nlohmann::json;

json numberSchema()
{
  return {{"type", "number"}};
}

json pose2fSchema()
{
  return {{"type", "object"},
          {"properties",
           {{"rotation", numberSchema()},
            {"translation", {{"type", "array"}, {"items", numberSchema()}, {"minItems", 2}, {"maxItems", 2}}}}},
          {"required", {"rotation", "translation"}}};
}

/** JSON schemas of the representations worth one; the rest get {"type": "object"}. */
json representationSchema(const std::string& name)
{
  json properties;
  if(name == "RobotPose")
    properties = {{"pose", pose2fSchema()},
                  {"covariance", {{"type", "array"}, {"items", numberSchema()}, {"minItems", 9}, {"maxItems", 9}}},
                  {"isValid", {{"type", "boolean"}}},
                  {"validity", numberSchema()},
                  {"timestamp", numberSchema()}};
  else if(name == "GroundTruthRobotPose")
    properties = {{"pose", pose2fSchema()}, {"upright", {{"type", "boolean"}}}, {"timestamp", numberSchema()}};
  else if(name == "FrameInfo")
    properties = {{"time", numberSchema()}, {"frame", {{"type", "integer"}}}};
  else
    return {{"title", "tessera." + name}, {"type", "object"}};
  json required = json::array();
  for(const auto& item : properties.items())
    required.push_back(item.key());
  return {{"title", "tessera." + name}, {"type", "object"}, {"properties", properties}, {"required", required}};
}

/** JSON has no bytes: blobs become base64 strings. */
json withoutBinary(const json& value)
{
  if(value.is_binary())
    return foxglove::base64(value.get_binary().data(), value.get_binary().size());
  if(!value.is_structured())
    return value;
  json copy = value;
  for(auto& item : copy)
    item = withoutBinary(item);
  return copy;
}

bool isYuyvImage(const json& value)
{
  return value.is_object() && value.contains("yuyv") && value["yuyv"].is_binary() && value.contains("width") &&
         value.contains("height");
}
} // namespace

std::uint64_t exportLog(const LogReader& log, foxglove::JsonMcap& out, const McapLogPlace& place,
                        const McapImageEncoder& encoder)
{
  std::uint64_t written = 0;
  double time = 0.0; // a frame without FrameInfo keeps the last frame's time
  for(std::size_t i = 0; i < log.frameCount(); ++i)
  {
    const LogFrame frame = log.frame(i);
    const json& values = frame.representations;
    if(values.contains("FrameInfo"))
      time = values["FrameInfo"].get<FrameInfo>().time;
    const std::uint64_t ns = foxglove::nanoseconds(time);
    for(const auto& [name, value] : values.items())
    {
      const std::string topic = place.topicPrefix + "/" + name;
      if(isYuyvImage(value) && encoder)
      {
        out.write(topic, "foxglove.CompressedImage", ns, encoder(ns, value.get<Image>()));
        ++written;
        continue;
      }
      if(isYuyvImage(value))
      {
        const int width = value["width"].get<int>();
        const std::string frameId = value.value("camera", std::string("camera"));
        out.write(topic, "foxglove.RawImage", ns,
                  foxglove::rawImage(ns, frameId, width, value["height"].get<int>(), "yuyv", 2 * width,
                                     value["yuyv"].get_binary()));
        ++written;
        continue;
      }
      out.write(topic, "tessera." + name, representationSchema(name), ns,
                value.is_object() ? withoutBinary(value) : json{{"value", withoutBinary(value)}});
      ++written;
      if((name == "RobotPose" || name == "GroundTruthRobotPose") && value.contains("pose"))
      {
        out.write(topic + "/pose", "foxglove.PoseInFrame", ns,
                  foxglove::poseInFrame(ns, place.fieldFrame, value["pose"].get<Pose2f>()));
        ++written;
      }
    }
  }
  return written;
}

std::uint64_t exportLog(const LogReader& log, const std::filesystem::path& file)
{
  McapWriter writer(file);
  foxglove::JsonMcap out(writer);
  const std::uint64_t written = exportLog(log, out);
  writer.close();
  return written;
}
} // namespace tessera
