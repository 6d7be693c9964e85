// How a plain struct becomes a representation: one declaration next to the struct,
//   TESSERA_REPRESENTATION(CameraMatrix, pose, isValid)
// gives it JSON/MessagePack serialization (missing keys keep their defaults; a bad value
// found while reading, e.g. an unknown enum name, is a ValueError naming its key path)
// and the name the blackboard, the module graph, the config and the logs know it by.
#pragma once

#include "Framework/ConfigError.h"
#include "Framework/EigenJson.h"
#include "Framework/EnumNames.h"
#include "Framework/JsonIntegers.h"

#include <nlohmann/json.hpp>

namespace tessera
{
/**
 * Reads `key` of `j` into `field` (`fallback` where it is missing); a ValueError inside names
 * the key. An integer field takes only a whole number that fits (JsonIntegers.h).
 */
template <typename T> void readKey(const nlohmann::json& j, const char* key, T& field, const T& fallback)
{
  try
  {
    if constexpr(std::integral<T> && !std::same_as<T, bool>)
      if(j.is_object() && j.contains(key))
      {
        field = integerFromJson<T>(j.at(key));
        return;
      }
    field = j.value(key, fallback);
  }
  catch(const ValueError& e)
  {
    throw e.within(key);
  }
}

/** The name of a representation type; specialized by TESSERA_REPRESENTATION. */
template <typename T> struct RepresentationName;

template <typename T>
concept IsRepresentation = requires
{
  RepresentationName<T>::value;
};

template <typename T> constexpr const char* representationName()
{
  return RepresentationName<T>::value;
}
} // namespace tessera

/** Names a representation whose to_json/from_json are written by hand (e.g. Image). */
#define TESSERA_REPRESENTATION_NAME(Type)                                                                              \
  template <> struct RepresentationName<Type>                                                                          \
  {                                                                                                                    \
    static constexpr const char* value = #Type;                                                                        \
  };

#define TESSERA_JSON_FROM_KEY(field)                                                                                   \
  ::tessera::readKey(nlohmann_json_j, #field, nlohmann_json_t.field, nlohmann_json_default_obj.field);

/**
 * A parameter struct (or a nested piece of a representation): JSON with defaults, no name.
 * As nlohmann's NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT, but errors name the key.
 */
#define TESSERA_SERIALIZE(Type, ...)                                                                                   \
  inline void to_json(nlohmann::json& nlohmann_json_j, const Type& nlohmann_json_t)                                    \
  {                                                                                                                    \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))                                           \
  }                                                                                                                    \
  inline void from_json(const nlohmann::json& nlohmann_json_j, Type& nlohmann_json_t)                                  \
  {                                                                                                                    \
    const Type nlohmann_json_default_obj{};                                                                            \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(TESSERA_JSON_FROM_KEY, __VA_ARGS__))                                      \
  }

/** Must be used at namespace scope, in namespace tessera, right after the struct. */
#define TESSERA_REPRESENTATION(Type, ...)                                                                              \
  TESSERA_SERIALIZE(Type, __VA_ARGS__)                                                                                 \
  TESSERA_REPRESENTATION_NAME(Type)
