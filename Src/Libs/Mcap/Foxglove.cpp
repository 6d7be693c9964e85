#include "Libs/Mcap/Foxglove.h"

#include <cmath>

namespace tessera::foxglove
{
namespace
{
using json = nlohmann::json;

json object(const std::string& title, json properties)
{
  json required = json::array();
  for(const auto& item : properties.items())
    required.push_back(item.key());
  return {{"title", title}, {"type", "object"}, {"properties", std::move(properties)}, {"required", required}};
}
json number()
{
  return {{"type", "number"}};
}
json integer()
{
  return {{"type", "integer"}};
}
json string()
{
  return {{"type", "string"}};
}
json boolean()
{
  return {{"type", "boolean"}};
}
json arrayOf(json items)
{
  return {{"type", "array"}, {"items", std::move(items)}};
}

json timeSchema()
{
  return object("time", {{"sec", integer()}, {"nsec", integer()}});
}
json vector3Schema(const std::string& title)
{
  return object(title, {{"x", number()}, {"y", number()}, {"z", number()}});
}
json poseSchema()
{
  return object("foxglove.Pose",
                {{"position", vector3Schema("foxglove.Vector3")},
                 {"orientation", object("foxglove.Quaternion",
                                        {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}})}});
}
json colourSchema()
{
  return object("foxglove.Color", {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}

json sceneUpdateSchema()
{
  const json point = vector3Schema("foxglove.Point3");
  json entity =
      object("foxglove.SceneEntity",
             {{"timestamp", timeSchema()},
              {"frame_id", string()},
              {"id", string()},
              {"lifetime", object("duration", {{"sec", integer()}, {"nsec", integer()}})},
              {"frame_locked", boolean()},
              {"metadata", arrayOf(object("foxglove.KeyValuePair", {{"key", string()}, {"value", string()}}))},
              {"arrows", arrayOf(object("foxglove.ArrowPrimitive", {{"pose", poseSchema()},
                                                                    {"shaft_length", number()},
                                                                    {"shaft_diameter", number()},
                                                                    {"head_length", number()},
                                                                    {"head_diameter", number()},
                                                                    {"color", colourSchema()}}))},
              {"cubes", arrayOf({{"type", "object"}})},
              {"spheres", arrayOf(object("foxglove.SpherePrimitive", {{"pose", poseSchema()},
                                                                      {"size", vector3Schema("foxglove.Vector3")},
                                                                      {"color", colourSchema()}}))},
              {"cylinders", arrayOf({{"type", "object"}})},
              {"lines", arrayOf(object("foxglove.LinePrimitive", {{"type", integer()},
                                                                  {"pose", poseSchema()},
                                                                  {"thickness", number()},
                                                                  {"scale_invariant", boolean()},
                                                                  {"points", arrayOf(point)},
                                                                  {"color", colourSchema()},
                                                                  {"colors", arrayOf(colourSchema())},
                                                                  {"indices", arrayOf(integer())}}))},
              {"triangles", arrayOf({{"type", "object"}})},
              {"texts", arrayOf(object("foxglove.TextPrimitive", {{"pose", poseSchema()},
                                                                  {"billboard", boolean()},
                                                                  {"font_size", number()},
                                                                  {"scale_invariant", boolean()},
                                                                  {"color", colourSchema()},
                                                                  {"text", string()}}))},
              {"models", arrayOf({{"type", "object"}})}});
  const json deletion =
      object("foxglove.SceneEntityDeletion", {{"timestamp", timeSchema()}, {"type", integer()}, {"id", string()}});
  return object("foxglove.SceneUpdate", {{"deletions", arrayOf(deletion)}, {"entities", arrayOf(entity)}});
}

json point(const Eigen::Vector3f& p)
{
  return {{"x", rounded(p.x())}, {"y", rounded(p.y())}, {"z", rounded(p.z())}};
}

json primitivePose(const Eigen::Vector3f& at)
{
  return {{"position", point(at)}, {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}};
}
} // namespace

double rounded(double value)
{
  return std::round(value * 1e6) / 1e6;
}

std::uint64_t nanoseconds(double seconds)
{
  return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0u;
}

json timestamp(std::uint64_t ns)
{
  return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}};
}

std::string base64(const std::uint8_t* data, std::size_t size)
{
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for(std::size_t i = 0; i < size; i += 3)
  {
    const std::uint32_t n = (std::uint32_t{data[i]} << 16) | (i + 1 < size ? std::uint32_t{data[i + 1]} << 8 : 0u) |
                            (i + 2 < size ? std::uint32_t{data[i + 2]} : 0u);
    out.push_back(alphabet[(n >> 18) & 63u]);
    out.push_back(alphabet[(n >> 12) & 63u]);
    out.push_back(i + 1 < size ? alphabet[(n >> 6) & 63u] : '=');
    out.push_back(i + 2 < size ? alphabet[n & 63u] : '=');
  }
  return out;
}

json colour(const Colour& c)
{
  return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}};
}

json pose(const Pose2f& p, float z)
{
  const double half = 0.5 * p.rotation;
  return {{"position", point({p.translation.x(), p.translation.y(), z})},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", rounded(std::sin(half))}, {"w", rounded(std::cos(half))}}}};
}

json poseInFrame(std::uint64_t ns, const std::string& frame, const Pose2f& p, float z)
{
  return {{"timestamp", timestamp(ns)}, {"frame_id", frame}, {"pose", pose(p, z)}};
}

json frameTransform(std::uint64_t ns, const std::string& parent, const std::string& child, const Pose2f& p, float z)
{
  const json placed = pose(p, z);
  return {{"timestamp", timestamp(ns)},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", placed["position"]},
          {"rotation", placed["orientation"]}};
}

json rawImage(std::uint64_t ns, const std::string& frame, int width, int height, const std::string& encoding, int step,
              const std::vector<std::uint8_t>& data)
{
  return {{"timestamp", timestamp(ns)},
          {"frame_id", frame},
          {"width", width},
          {"height", height},
          {"encoding", encoding},
          {"step", step},
          {"data", base64(data.data(), data.size())}};
}

json compressedImage(std::uint64_t ns, const std::string& frame, const std::string& format,
                     const std::vector<std::uint8_t>& data)
{
  return {{"timestamp", timestamp(ns)},
          {"frame_id", frame},
          {"data", base64(data.data(), data.size())},
          {"format", format}};
}

json log(std::uint64_t ns, int level, const std::string& message, const std::string& name)
{
  return {
      {"timestamp", timestamp(ns)}, {"level", level}, {"message", message}, {"name", name}, {"file", ""}, {"line", 0}};
}

json sceneEntity(std::uint64_t ns, const std::string& frame, const std::string& id)
{
  json entity = {{"timestamp", timestamp(ns)},
                 {"frame_id", frame},
                 {"id", id},
                 {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                 {"frame_locked", false}};
  for(const char* list :
      {"metadata", "arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"})
    entity[list] = json::array();
  return entity;
}

json lineList(const std::vector<Eigen::Vector3f>& points, float thickness, const Colour& c)
{
  json list = json::array();
  for(const Eigen::Vector3f& p : points)
    list.push_back(point(p));
  return {{"type", 2},
          {"pose", primitivePose(Eigen::Vector3f::Zero())},
          {"thickness", thickness},
          {"scale_invariant", false},
          {"points", list},
          {"color", colour(c)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json sphere(const Eigen::Vector3f& centre, float diameter, const Colour& c)
{
  return {{"pose", primitivePose(centre)},
          {"size", {{"x", diameter}, {"y", diameter}, {"z", diameter}}},
          {"color", colour(c)}};
}

json arrow(const Pose2f& p, float z, float length, const Colour& c)
{
  return {{"pose", pose(p, z)},           {"shaft_length", 0.7f * length},   {"shaft_diameter", 0.06f * length},
          {"head_length", 0.3f * length}, {"head_diameter", 0.15f * length}, {"color", colour(c)}};
}

json text(const Eigen::Vector3f& at, const std::string& text, float size, const Colour& c)
{
  return {{"pose", primitivePose(at)}, {"billboard", true},  {"font_size", size},
          {"scale_invariant", false},  {"color", colour(c)}, {"text", text}};
}

json sceneUpdate(const json& entities)
{
  return {{"deletions", json::array()}, {"entities", entities}};
}

const json& schema(const std::string& name)
{
  static const std::map<std::string, json> schemas = []
  {
    std::map<std::string, json> s;
    s["foxglove.PoseInFrame"] =
        object("foxglove.PoseInFrame", {{"timestamp", timeSchema()}, {"frame_id", string()}, {"pose", poseSchema()}});
    s["foxglove.FrameTransform"] =
        object("foxglove.FrameTransform",
               {{"timestamp", timeSchema()},
                {"parent_frame_id", string()},
                {"child_frame_id", string()},
                {"translation", vector3Schema("foxglove.Vector3")},
                {"rotation",
                 object("foxglove.Quaternion", {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}})}});
    s["foxglove.RawImage"] =
        object("foxglove.RawImage", {{"timestamp", timeSchema()},
                                     {"frame_id", string()},
                                     {"width", integer()},
                                     {"height", integer()},
                                     {"encoding", string()},
                                     {"step", integer()},
                                     {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}});
    s["foxglove.CompressedImage"] =
        object("foxglove.CompressedImage", {{"timestamp", timeSchema()},
                                            {"frame_id", string()},
                                            {"data", {{"type", "string"}, {"contentEncoding", "base64"}}},
                                            {"format", string()}});
    s["foxglove.Log"] = object("foxglove.Log", {{"timestamp", timeSchema()},
                                                {"level", integer()},
                                                {"message", string()},
                                                {"name", string()},
                                                {"file", string()},
                                                {"line", integer()}});
    s["foxglove.SceneUpdate"] = sceneUpdateSchema();
    return s;
  }();
  const auto found = schemas.find(name);
  if(found == schemas.end())
    throw McapError("no Foxglove schema " + name);
  return found->second;
}

void JsonMcap::write(const std::string& topic, const std::string& schemaName, const json& schemaJson, std::uint64_t ns,
                     const json& message)
{
  auto channel = channels.find(topic);
  if(channel == channels.end())
  {
    auto schema = schemas.find(schemaName);
    if(schema == schemas.end())
      schema = schemas.emplace(schemaName, writer.addSchema(schemaName, "jsonschema", schemaJson.dump())).first;
    channel = channels.emplace(topic, writer.addChannel(schema->second, topic, "json")).first;
  }
  writer.write(channel->second, ns, message.dump());
}

void JsonMcap::write(const std::string& topic, const std::string& foxgloveType, std::uint64_t ns, const json& message)
{
  write(topic, foxgloveType, schema(foxgloveType), ns, message);
}
} // namespace tessera::foxglove
