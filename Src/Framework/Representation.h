// How a plain struct becomes a representation: one declaration next to the struct,
//   TESSERA_REPRESENTATION(CameraMatrix, pose, isValid)
// gives it JSON/MessagePack serialization (missing keys keep their defaults) and the
// name the blackboard, the module graph, the config and the logs know it by.
#pragma once

#include "Framework/EigenJson.h"

#include <nlohmann/json.hpp>

namespace tessera
{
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

/** Must be used at namespace scope, in namespace tessera, right after the struct. */
#define TESSERA_REPRESENTATION(Type, ...)                                                                              \
  NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Type, __VA_ARGS__)                                                   \
  TESSERA_REPRESENTATION_NAME(Type)

/** A parameter struct (or a nested piece of a representation): JSON with defaults, no name. */
#define TESSERA_SERIALIZE(Type, ...) NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Type, __VA_ARGS__)
