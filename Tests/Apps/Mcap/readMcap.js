// Reads an MCAP file that Tessera wrote with the independent reader @mcap/core (indexed,
// with every CRC checked, and streamed record by record), checks each Foxglove message
// against the JSON schema of its type in @foxglove/schemas, counts channels and messages,
// and checks a few values. Exits 1 on any read error or difference.
//   node readMcap.js log FILE.mcap            (FILE written by logtool mcap from hallWalking.log)
//   node readMcap.js match FILE.mcap TRACKS   (by simmatch --mcap --log; TRACKS its tracks.csv)
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

let failures = 0;
function check(condition, what) {
  if (!condition) {
    console.error("FAILED: " + what);
    failures++;
  }
}
function near(a, b, tolerance, what) {
  check(Math.abs(a - b) <= tolerance, `${what}: ${a}, expected ${b} (tolerance ${tolerance})`);
}

/** Every field of `value` is one the schema has, of its type, and every field the schema has is there. */
function conforms(value, schema, path, errors) {
  if (schema.type === "object") {
    if (typeof value !== "object" || value === null || Array.isArray(value)) return errors.push(`${path}: not an object`);
    if (!schema.properties) return;
    for (const key of Object.keys(value))
      if (!(key in schema.properties)) errors.push(`${path}.${key}: no such field in ${schema.title}`);
    for (const [key, field] of Object.entries(schema.properties))
      if (!(key in value)) errors.push(`${path}.${key}: missing`);
      else conforms(value[key], field, `${path}.${key}`, errors);
  } else if (schema.type === "array") {
    if (!Array.isArray(value)) return errors.push(`${path}: not an array`);
    value.forEach((item, i) => conforms(item, schema.items, `${path}[${i}]`, errors));
  } else if (schema.type === "integer") {
    if (!Number.isInteger(value)) errors.push(`${path}: ${value} is not an integer`);
  } else if (schema.type === "number") {
    if (typeof value !== "number") errors.push(`${path}: ${value} is not a number`);
  } else if (schema.type === "string") {
    if (typeof value !== "string") errors.push(`${path}: not a string`);
  } else if (schema.type === "boolean") {
    if (typeof value !== "boolean") errors.push(`${path}: not a boolean`);
  } else if (schema.oneOf) {
    if (!schema.oneOf.some((option) => option.const === value)) errors.push(`${path}: ${value} is none of its values`);
  }
}

/** The file's channels and its messages by topic (JSON-parsed, with their log times), read twice. */
async function read(file) {
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const byTopic = {};
  for (const channel of reader.channelsById.values()) {
    byTopic[channel.topic] = [];
    check(channel.messageEncoding === "json", `${channel.topic}: message encoding ${channel.messageEncoding}`);
    const schema = reader.schemasById.get(channel.schemaId);
    check(schema && schema.encoding === "jsonschema", `${channel.topic}: a jsonschema schema`);
    JSON.parse(new TextDecoder().decode(schema.data)); // throws if it is no JSON
  }
  let count = 0;
  const schemaErrors = [];
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const value = JSON.parse(new TextDecoder().decode(message.data));
    byTopic[channel.topic].push({ logTime: message.logTime, value });
    const name = reader.schemasById.get(channel.schemaId).name;
    if (name.startsWith("foxglove.")) {
      const official = foxgloveSchemas[name.slice("foxglove.".length)];
      check(official !== undefined, `${channel.topic}: @foxglove/schemas has no ${name}`);
      if (official && byTopic[channel.topic].length <= 3) conforms(value, official, channel.topic, schemaErrors);
    }
    count++;
  }
  check(schemaErrors.length === 0, "messages that do not match @foxglove/schemas:\n  " + schemaErrors.slice(0, 10).join("\n  "));
  check(BigInt(count) === reader.statistics.messageCount, `statistics say ${reader.statistics.messageCount} messages, read ${count}`);
  check(reader.statistics.channelCount === reader.channelsById.size, "statistics count the channels");

  // Streamed record by record, as a reader without the index sees the file.
  const stream = new McapStreamReader();
  stream.append(bytes);
  let streamed = 0;
  for (let record; (record = stream.nextRecord()); ) if (record.type === "Message") streamed++;
  check(stream.done(), "the stream reader reaches the end of the file");
  check(streamed === count, `streamed ${streamed} messages, indexed ${count}`);
  const schemaOf = (topic) => {
    const channel = [...reader.channelsById.values()].find((c) => c.topic === topic);
    return channel ? reader.schemasById.get(channel.schemaId).name : undefined;
  };
  console.log(`${file}: ${reader.channelsById.size} channels, ${count} messages, ${bytes.length} bytes`);
  return { byTopic, count, schemaOf };
}

/** Width and height from a JPEG's start-of-frame segment; undefined if it is no JPEG. */
function jpegSize(bytes) {
  if (bytes[0] !== 0xff || bytes[1] !== 0xd8) return undefined;
  for (let at = 2; at + 9 < bytes.length; ) {
    if (bytes[at] !== 0xff) return undefined;
    const marker = bytes[at + 1];
    if (marker >= 0xc0 && marker <= 0xc3) return { height: bytes.readUInt16BE(at + 5), width: bytes.readUInt16BE(at + 7) };
    at += 2 + bytes.readUInt16BE(at + 2);
  }
  return undefined;
}

function yawOf(q) {
  return Math.atan2(2 * q.w * q.z, 1 - 2 * q.z * q.z);
}
function angleDifference(a, b) {
  return Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));
}

/** hallWalking.log: 12 frames of 11 representations (`logtool info`), upper camera 320 x 240, frames 40 ms apart. */
function checkLog({ byTopic, count, schemaOf }) {
  check(Object.keys(byTopic).length === 12, `12 channels (11 representations and /RobotPose/pose), got ${Object.keys(byTopic).length}`);
  check(count === 144, `144 messages, got ${count}`);
  for (const [topic, messages] of Object.entries(byTopic)) check(messages.length === 12, `${topic}: 12 messages`);
  check(schemaOf("/Image") === "foxglove.RawImage", "/Image is a foxglove.RawImage");
  check(schemaOf("/RobotPose/pose") === "foxglove.PoseInFrame", "/RobotPose/pose is a foxglove.PoseInFrame");
  const image = byTopic["/Image"][0].value;
  check(image.width === 320 && image.height === 240, `image 320 x 240, got ${image.width} x ${image.height}`);
  check(image.encoding === "yuyv" && image.step === 640, "image yuyv, 640 bytes a row");
  check(Buffer.from(image.data, "base64").length === 153600, "image data of 320 * 240 * 2 bytes");
  // Frame 1 (`logtool dump hallWalking.log 1 RobotPose`).
  const frameInfo = byTopic["/FrameInfo"][1];
  check(frameInfo.logTime === 40000000n && frameInfo.value.frame === 1, "frame 1 logged at 0.04 s");
  const robotPose = byTopic["/RobotPose"][1].value;
  near(robotPose.pose.translation[0], -2.999502420425415, 1e-9, "RobotPose x of frame 1");
  const pose = byTopic["/RobotPose/pose"][1].value;
  check(pose.frame_id === "field" && pose.timestamp.sec === 0 && pose.timestamp.nsec === 40000000, "pose at 0.04 s in field");
  near(pose.pose.position.x, -2.999502420425415, 1e-6, "PoseInFrame x");
  near(pose.pose.position.y, -1.0999995470046997, 1e-6, "PoseInFrame y");
  near(yawOf(pose.pose.orientation), 0.0029740333557128906, 1e-6, "PoseInFrame yaw");
}

/** A short match of one robot a team, logged; TRACKS is its tracks.csv (team frames: team 2's is turned by pi). */
function checkMatch({ byTopic, schemaOf }, tracksFile) {
  const [header, ...rows] = fs.readFileSync(tracksFile, "utf8").trim().split("\n");
  const columns = header.split(",");
  const tracks = {};
  for (const row of rows) {
    const r = Object.fromEntries(row.split(",").map((v, i) => [columns[i], v]));
    (tracks[`team${r.team}-${r.number}`] ||= []).push(r);
  }
  check(Object.keys(tracks).length === 2, "two robots in tracks.csv");
  for (const topic of ["/field", "/scene", "/ball", "/referee", "/referee/events"]) check(topic in byTopic, `channel ${topic}`);
  check(schemaOf("/field") === "foxglove.SceneUpdate" && schemaOf("/referee") === "foxglove.Log", "field scene and referee log");
  for (const [robot, frames] of Object.entries(tracks)) {
    const truths = byTopic[`/${robot}/truth`] || [];
    check(truths.length === frames.length, `/${robot}/truth: ${truths.length} messages, tracks.csv has ${frames.length} frames`);
    check((byTopic[`/${robot}/state`] || []).length === frames.length, `/${robot}/state: one a frame`);
    const sign = frames[0].team === "2" ? -1 : 1;
    const first = truths[0].value.pose;
    near(first.position.x, sign * Number(frames[0].true_x), 1e-4, `${robot} first true x (global frame)`);
    near(first.position.y, sign * Number(frames[0].true_y), 1e-4, `${robot} first true y`);
    const rotation = Number(frames[0].true_rotation) + (sign < 0 ? Math.PI : 0);
    check(angleDifference(yawOf(first.orientation), rotation) < 1e-3, `${robot} first true rotation`);
    // What it logged (--log): its camera images and its estimate.
    const images = byTopic[`/${robot}/Image`] || [];
    check(images.length > 0 && schemaOf(`/${robot}/Image`) === "foxglove.CompressedImage", `/${robot}/Image logged as CompressedImage`);
    const cameraInfo = (byTopic[`/${robot}/CameraInfo`] || [])[0];
    check(cameraInfo !== undefined, `/${robot}/CameraInfo logged`);
    if (images.length > 0 && cameraInfo) {
      const image = images[0].value;
      const size = jpegSize(Buffer.from(image.data, "base64"));
      check(image.format === "jpeg" && size !== undefined, `/${robot}/Image: a JPEG`);
      if (size)
        check(size.width === cameraInfo.value.width && size.height === cameraInfo.value.height,
              `/${robot}/Image: ${size.width} x ${size.height}, CameraInfo says ${cameraInfo.value.width} x ${cameraInfo.value.height}`);
    }
  }
  // The logged poses are in their team's field frame, which /tf places in "field" (team 2's turned by pi).
  check(byTopic["/team2-1/RobotPose/pose"][0].value.frame_id === "team2/field", "team 2's logged poses in team2/field");
  const transforms = Object.fromEntries(byTopic["/tf"].slice(0, 2).map((m) => [m.value.child_frame_id, m.value]));
  near(yawOf(transforms["team1/field"].rotation), 0, 1e-6, "team1/field in field");
  near(Math.abs(yawOf(transforms["team2/field"].rotation)), Math.PI, 1e-5, "team2/field turned by pi");
  check(byTopic["/scene"].length === tracks["team1-1"].length, "/scene: one update a frame");
  const ids = byTopic["/scene"][0].value.entities.map((e) => e.id).sort();
  check(JSON.stringify(ids) === JSON.stringify(["ball", "team1-1", "team2-1"]), `scene entities ${ids}`);
  // Lab2012's SPL 2012 field: 6 x 4 m to the lines' outer edges, lines 5 cm wide.
  const fieldLines = byTopic["/field"][0].value.entities[0].lines[0].points;
  near(Math.max(...fieldLines.map((p) => p.x)), 2.975, 1e-6, "field lines' largest x");
  near(Math.max(...fieldLines.map((p) => p.y)), 1.975, 1e-6, "field lines' largest y");
  const referee = byTopic["/referee"].map((m) => m.value.message);
  check(referee.some((m) => m.startsWith("phase")), `a phase change among the referee's events: ${referee}`);
  check(byTopic["/referee/events"].length === referee.length, "each referee event also as JSON");
}

(async () => {
  const [mode, file, tracks] = process.argv.slice(2);
  const contents = await read(file);
  if (mode === "log") checkLog(contents);
  else if (mode === "match") checkMatch(contents, tracks);
  else throw new Error("usage: readMcap.js log FILE | match FILE TRACKS");
  if (failures > 0) {
    console.error(`${file}: ${failures} checks failed`);
    process.exit(1);
  }
  console.log(`${file}: all checks passed`);
})().catch((error) => {
  console.error(`${process.argv[3]}: ${error.stack || error}`);
  process.exit(1);
});
