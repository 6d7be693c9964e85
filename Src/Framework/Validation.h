// How a struct loaded from configuration checks itself, once, where it is loaded. Every
// parameter struct has a member `void validate() const` that throws a ValueError naming
// the key of a bad value (the helpers below do); the loader names the file. The framework
// calls it when it loads a module's parameters (Parameters<P>), Config::loadInto does for
// any struct, and the scene loader for the scene's parts: a struct without validate()
// does not compile there, so no new parameter struct can skip it.
#pragma once

#include "Framework/ConfigError.h"

#include <nlohmann/json.hpp>
#include <string>

namespace tessera
{
template <typename T>
concept Validated = requires(const T& value)
{
  value.validate();
};

/** A finite number. */
void checkFinite(const std::string& key, double value);
/** A finite number > 0 (a length, a time, a count of metres). */
void checkPositive(const std::string& key, double value);
/** A finite number >= 0. */
void checkNonNegative(const std::string& key, double value);
/** A finite number in [low, high]. */
void checkRange(const std::string& key, double value, double low, double high);
/** An integer >= least (a count: least 1; a number of pixels that may be none: 0). */
void checkAtLeast(const std::string& key, long long value, long long least);
/** An integer in [least, most]: a count whose memory or time must stay bounded. */
void checkCount(const std::string& key, long long value, long long least, long long most);
/** A finite number >= the value of another key (a maximum and its minimum). */
void checkNotBelow(const std::string& key, double value, const std::string& boundKey, double bound);
/** A finite number > the value of another key (a top and its bottom). */
void checkAbove(const std::string& key, double value, const std::string& boundKey, double bound);

/** Every number in `values` (a struct as JSON) is finite; a float read from 1e39 is not. */
void checkNumbersFinite(const nlohmann::json& values);
/** Every number in `values` is finite and >= 0 (a struct of lengths, speeds, times and gains). */
void checkNumbersNonNegative(const nlohmann::json& values);

/** What a loader does with a struct it has read: every number finite, then T::validate(). */
template <Validated T> void validateValue(const T& value)
{
  checkNumbersFinite(nlohmann::json(value));
  value.validate();
}

/** Validates a nested struct that lies under `key`. */
template <Validated T> void checkPart(const std::string& key, const T& part)
{
  try
  {
    part.validate();
  }
  catch(const ValueError& e)
  {
    throw e.within(key);
  }
}

/**
 * Validates `value`, loaded from `origin` (a file, or what else it came from) and lying
 * under `key` there ("" for the whole file): a bad value is a ConfigError naming both.
 */
template <Validated T> void validateLoaded(const T& value, const std::string& origin, const std::string& key = "")
{
  try
  {
    validateValue(value);
  }
  catch(const ValueError& e)
  {
    throw ConfigError(origin + ": " + (key.empty() ? e : e.within(key)).what());
  }
}
} // namespace tessera
