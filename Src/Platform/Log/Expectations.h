// Regression expectations: what chosen modules provided in each frame of a replayed log,
// stored as reviewable JSON, and the comparison that says which frame, representation and
// field differ and by how much.
//   {"log": ..., "tolerance": 1e-4, "representations": [names],
//    "frames": [{"frame": n, "<name>": value, ...}, ...]}
#pragma once

#include "Framework/Blackboard.h"

#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
/**
 * Differences between `expected` and `actual` below `path`: numbers may differ by
 * `tolerance` (absolute), everything else must be equal. At most `limit` are listed.
 */
std::vector<std::string> compareJson(const nlohmann::json& expected, const nlohmann::json& actual, double tolerance,
                                     const std::string& path, std::size_t limit = 20);

class Expectations
{
public:
  /** New expectations for these representations. */
  Expectations(std::vector<std::string> representations, double tolerance, std::string log);
  /** Stored expectations; a malformed file is an error naming it. */
  static Expectations load(const std::filesystem::path& file);

  /** Adds what the blackboard holds now as the expectation of `frame`. */
  void add(std::int64_t frame, const Blackboard& blackboard);
  /** Differences of the blackboard from the expectation of the `position`-th frame, prefixed by frame and name. */
  std::vector<std::string> check(std::size_t position, std::int64_t frame, const Blackboard& blackboard) const;

  std::size_t frameCount() const { return json["frames"].size(); }
  /** Written atomically: a temporary file, then a rename. */
  void save(const std::filesystem::path& file) const;

private:
  Expectations() = default;
  nlohmann::json json;
};

/**
 * A replay checked against stored expectations, reported as replay --expect and tessera
 * --replay --expect report it: the differences as "DIFFERS ..." lines (the first 50), then
 * one line "PASSED" or "FAILED" with the frames and the count of differences.
 */
class ExpectationCheck
{
public:
  /** Loads the expectations; a malformed file is an error naming it. */
  explicit ExpectationCheck(const std::string& file) : expected(Expectations::load(file)), file(file) {}

  /** Checks what the blackboard holds against the `position`-th frame's expectation. */
  void check(std::size_t position, std::int64_t frame, const Blackboard& blackboard, std::ostream& out);
  /** After `played` frames (other than the expectations hold is a difference too): the last line; true if all agreed.
   */
  bool finish(std::size_t played, std::ostream& out);

private:
  Expectations expected;
  std::string file;
  std::size_t differences = 0;
};
} // namespace tessera
