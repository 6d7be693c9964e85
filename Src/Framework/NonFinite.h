// Finds NaN and infinite numbers in representations. No representation holds one on
// purpose (an unknown value has a flag of its own), so one that does carries a fault
// forward: a NaN joint angle in a log, a division by zero in a module. Used by replay on
// what a log feeds and by the match's soak check on every blackboard.
#pragma once

#include "Framework/Blackboard.h"

#include <string>

namespace tessera
{
/**
 * The path of the first NaN or infinite number in `value` ("angles[3]", "pose.rotation"),
 * "(the value itself)" if `value` is one, or "" if every number is finite. Binary blobs hold
 * no numbers and are skipped without being read.
 */
std::string nonFinitePath(const nlohmann::json& value);

/** "<Representation>.<path>" of the first non-finite number on `blackboard`, or "". */
std::string nonFiniteOnBlackboard(const Blackboard& blackboard);
} // namespace tessera
