// Foxglove's message types (https://docs.foxglove.dev/docs/visualization/message-schemas),
// JSON-encoded as Foxglove and Lichtblick read them from MCAP channels with "json" messages
// and "jsonschema" schemas, and a JsonMcap that opens such a channel the first time a topic
// is written. Field names as in the package @foxglove/schemas; poses in the plane lie at z.
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Libs/Mcap/McapWriter.h"

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera::foxglove
{
/** s -> ns, the log time of MCAP messages (negative times become 0). */
std::uint64_t nanoseconds(double seconds);
/** {"sec", "nsec"} */
nlohmann::json timestamp(std::uint64_t ns);
std::string base64(const std::uint8_t* data, std::size_t size);
/** To six decimals (metres to the micrometre): a float's noise digits would double a JSON file. */
double rounded(double value);

struct Colour
{
  float r = 1.f, g = 1.f, b = 1.f, a = 1.f;
};
nlohmann::json colour(const Colour& c);
/** foxglove.Pose: at `pose` in the plane, `z` above it, turned about z by its rotation. */
nlohmann::json pose(const Pose2f& pose, float z = 0.f);

nlohmann::json poseInFrame(std::uint64_t ns, const std::string& frame, const Pose2f& p, float z = 0.f);
/** foxglove.FrameTransform: `child` is at `p` (and `z` above it) in `parent`. */
nlohmann::json frameTransform(std::uint64_t ns, const std::string& parent, const std::string& child, const Pose2f& p,
                              float z = 0.f);
/** foxglove.RawImage; `encoding` as Foxglove names it, e.g. "yuyv"; `step` bytes a row. */
nlohmann::json rawImage(std::uint64_t ns, const std::string& frame, int width, int height, const std::string& encoding,
                        int step, const std::vector<std::uint8_t>& data);
/** foxglove.CompressedImage; `format` "jpeg" or "png", `data` the encoded file. */
nlohmann::json compressedImage(std::uint64_t ns, const std::string& frame, const std::string& format,
                               const std::vector<std::uint8_t>& data);
/** foxglove.Log; level 1 debug, 2 info, 3 warning, 4 error, 5 fatal. */
nlohmann::json log(std::uint64_t ns, int level, const std::string& message, const std::string& name);

/** A foxglove.SceneEntity with no primitives; add them to its arrays ("lines", "spheres", "arrows", "texts"). */
nlohmann::json sceneEntity(std::uint64_t ns, const std::string& frame, const std::string& id);
/** foxglove.LinePrimitive, LINE_LIST: segments points[0]-points[1], points[2]-points[3], ... */
nlohmann::json lineList(const std::vector<Eigen::Vector3f>& points, float thickness, const Colour& c);
nlohmann::json sphere(const Eigen::Vector3f& centre, float diameter, const Colour& c);
/** An arrow from `p` along its heading. */
nlohmann::json arrow(const Pose2f& p, float z, float length, const Colour& c);
nlohmann::json text(const Eigen::Vector3f& at, const std::string& text, float size, const Colour& c);
/** foxglove.SceneUpdate of `entities`, deleting nothing. */
nlohmann::json sceneUpdate(const nlohmann::json& entities);

/** The JSON schema of "foxglove.PoseInFrame", "foxglove.FrameTransform", "foxglove.RawImage",
 * "foxglove.CompressedImage", "foxglove.Log" or "foxglove.SceneUpdate". */
const nlohmann::json& schema(const std::string& name);

/** JSON channels on an McapWriter: a topic's channel (and its schema, shared by name) is added when first written. */
class JsonMcap
{
public:
  explicit JsonMcap(McapWriter& writer) : writer(writer) {}
  /** A message on `topic`, whose schema is `schemaName` with the JSON schema `schemaJson`. */
  void write(const std::string& topic, const std::string& schemaName, const nlohmann::json& schemaJson,
             std::uint64_t ns, const nlohmann::json& message);
  /** The same with one of Foxglove's types (see schema()). */
  void write(const std::string& topic, const std::string& foxgloveType, std::uint64_t ns,
             const nlohmann::json& message);

private:
  McapWriter& writer;
  std::map<std::string, std::uint16_t> schemas, channels;
};
} // namespace tessera::foxglove
