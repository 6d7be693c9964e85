// Enumerations in JSON (and so in MessagePack logs) by name, strictly: one declaration
// after the enum, at namespace scope in namespace tessera,
//   TESSERA_ENUM(GamePhase, {GamePhase::initial, "initial"}, {GamePhase::ready, "ready"}, ...)
// writes each value as its name and reads only those names: any other string, or a value
// that is no string, is a ValueError listing the names allowed, which the loader of the
// file turns into an error naming the file and the key. (nlohmann's
// NLOHMANN_JSON_SERIALIZE_ENUM would read it quietly as the first value.)
#pragma once

#include "Framework/ConfigError.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace tessera
{
template <typename E> struct EnumName
{
  E value;
  const char* name;
};

/** The names of an enumeration's values; specialized by TESSERA_ENUM. */
template <typename E> struct EnumNames;

template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires
{
  EnumNames<E>::names;
};

/** The name of `value`; a value without one (a cast integer) is a std::logic_error. */
template <NamedEnum E> const char* enumName(E value)
{
  for(const EnumName<E>& entry : EnumNames<E>::names)
    if(entry.value == value)
      return entry.name;
  throw std::logic_error(std::string(EnumNames<E>::type) + " " + std::to_string(static_cast<long long>(value)) +
                         " has no name");
}

/** The value named `name`, if there is one. */
template <NamedEnum E> std::optional<E> enumFromName(std::string_view name)
{
  for(const EnumName<E>& entry : EnumNames<E>::names)
    if(name == entry.name)
      return entry.value;
  return std::nullopt;
}

/** The names allowed, quoted and comma-separated, for messages: "\"yellow\", \"white\"". */
template <NamedEnum E> std::string enumNameList()
{
  std::string list;
  for(const EnumName<E>& entry : EnumNames<E>::names)
    list += (list.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
  return list;
}

/** The value a JSON string names; anything else is a ValueError that lists the names. */
template <NamedEnum E> E enumFromJson(const nlohmann::json& j)
{
  if(j.is_string())
    if(const std::optional<E> value = enumFromName<E>(j.get_ref<const std::string&>()))
      return *value;
  throw ValueError("", "expected one of " + enumNameList<E>() + ", got " + j.dump());
}
} // namespace tessera

#define TESSERA_ENUM(Type, ...)                                                                                        \
  template <> struct EnumNames<Type>                                                                                   \
  {                                                                                                                    \
    static constexpr const char* type = #Type;                                                                         \
    static constexpr EnumName<Type> names[] = {__VA_ARGS__};                                                           \
  };                                                                                                                   \
  inline void to_json(nlohmann::json& j, Type value)                                                                   \
  {                                                                                                                    \
    j = enumName(value);                                                                                               \
  }                                                                                                                    \
  inline void from_json(const nlohmann::json& j, Type& value)                                                          \
  {                                                                                                                    \
    value = enumFromJson<Type>(j);                                                                                     \
  }
