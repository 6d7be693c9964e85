// Reading one JSON object of a scene file (Scene.cpp): typed access by key, errors naming the
// file and the key's whole path, unknown keys rejected with the closest known name.
#pragma once

#include "Framework/Config.h"
#include "Framework/ConfigError.h"
#include "Framework/JsonIntegers.h"
#include "Framework/Validation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <concepts>
#include <set>
#include <string>
#include <vector>

namespace tessera
{
/** One JSON object of the scene: typed access by key, errors naming file and key path, unknown keys rejected. */
class SceneReader
{
public:
  SceneReader(const nlohmann::json& j, std::string file, std::string path)
      : j(j), file(std::move(file)), path(std::move(path))
  {
    if(!j.is_object())
      fail("", "expected an object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const
  {
    throw ConfigError(file + ": key '" + keyPath(key) + "': " + message);
  }
  /** A bad value found below `key` (e.g. an unknown enum name), named by its whole key path. */
  [[noreturn]] void fail(const std::string& key, const ValueError& e) const
  {
    const ValueError inside = e.within(key);
    fail(inside.key(), inside.problem());
  }
  std::string keyPath(const std::string& key) const
  {
    return path.empty() ? key : key.empty() ? path : path + "." + key;
  }
  bool has(const std::string& key)
  {
    known.insert(key);
    return j.contains(key);
  }

  template <typename T> T get(const std::string& key, T fallback)
  {
    if(!has(key))
      return fallback;
    try
    {
      // Integers must fit and numbers be finite: a float read from 1e39 is infinite.
      if constexpr(std::integral<T> && !std::same_as<T, bool>)
        return integerFromJson<T>(j.at(key));
      else if constexpr(std::floating_point<T>)
      {
        const T value = j.at(key).get<T>();
        if(!std::isfinite(value))
          fail(key, "must be a finite number, got " + j.at(key).dump());
        return value;
      }
      else
        return j.at(key).get<T>();
    }
    catch(const nlohmann::json::exception&)
    {
      fail(key, "expected " + std::string(typeName<T>()) + ", got " + j.at(key).dump());
    }
    catch(const ValueError& e)
    {
      fail(key, e);
    }
  }
  template <typename T> T require(const std::string& key)
  {
    if(!has(key))
      fail(key, "missing");
    return get<T>(key, T{});
  }
  SceneReader child(const std::string& key)
  {
    has(key);
    static const nlohmann::json empty = nlohmann::json::object();
    return SceneReader(j.contains(key) ? j.at(key) : empty, file, keyPath(key));
  }
  const nlohmann::json& raw(const std::string& key)
  {
    has(key);
    return j.at(key);
  }
  /** Strictly merges the object under `key` over `value`'s current contents and validates the result. */
  template <Validated T> void into(const std::string& key, T& value)
  {
    if(!has(key))
    {
      validateLoaded(value, file, keyPath(key));
      return;
    }
    try
    {
      value = mergeStrict(nlohmann::json(value), j.at(key), file + ": key '" + keyPath(key) + "'").template get<T>();
    }
    catch(const nlohmann::json::exception& e)
    {
      fail(key, e.what());
    }
    catch(const ValueError& e)
    {
      fail(key, e);
    }
    validateLoaded(value, file, keyPath(key));
  }
  /** Calls `read` with a SceneReader of each element of the array under `key` (if there is one). */
  template <typename Read> void eachElement(const std::string& key, const std::string& shape, Read&& read)
  {
    if(!has(key))
      return;
    const nlohmann::json& list = j.at(key);
    if(!list.is_array())
      fail(key, "expected an array of " + shape);
    for(std::size_t i = 0; i < list.size(); ++i)
    {
      SceneReader element(list[i], file, keyPath(key + "[" + std::to_string(i) + "]"));
      read(element);
      element.finish();
    }
  }
  void finish() const
  {
    for(const auto& [key, value] : j.items())
      if(!known.count(key))
      {
        std::vector<std::string> candidates(known.begin(), known.end());
        const std::string guess = closestName(key, candidates);
        fail(key, "unknown key" + (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"));
      }
  }

private:
  template <typename T> static const char* typeName()
  {
    if constexpr(std::is_same_v<T, std::string>)
      return "a string";
    else if constexpr(std::is_same_v<T, bool>)
      return "true or false";
    else if constexpr(std::is_integral_v<T>)
      return "an integer";
    else if constexpr(std::is_floating_point_v<T>)
      return "a number";
    else
      return "a value of another shape";
  }

  const nlohmann::json& j;
  std::string file, path;
  std::set<std::string> known;
};
} // namespace tessera
