// A robot's blackboard: it owns one instance of every representation in use, by name.
// Each robot (each Cycle) has its own; nothing is shared between blackboards.
#pragma once

#include "Framework/Representation.h"

#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <vector>

namespace tessera
{
/** A representation of any type, with what logs and debugging need to handle it by name. */
class AnyRepresentation
{
public:
  virtual ~AnyRepresentation() = default;
  virtual std::type_index type() const = 0;
  virtual nlohmann::json toJson() const = 0;
  virtual void fromJson(const nlohmann::json& json) = 0;
  virtual void* data() = 0;
};

template <typename T> class RepresentationHolder final : public AnyRepresentation
{
public:
  T value{};
  std::type_index type() const override { return typeid(T); }
  nlohmann::json toJson() const override { return value; }
  void fromJson(const nlohmann::json& json) override { value = json.get<T>(); }
  void* data() override { return &value; }
};

/** What the framework knows of a representation type without knowing the type. */
struct RepresentationType
{
  std::string name;
  std::type_index type;
  std::unique_ptr<AnyRepresentation> (*make)();
};

template <typename T> RepresentationType representationType()
{
  static_assert(IsRepresentation<T>, "declare the struct with TESSERA_REPRESENTATION");
  return {representationName<T>(), typeid(T),
          []() -> std::unique_ptr<AnyRepresentation> { return std::make_unique<RepresentationHolder<T>>(); }};
}

class Blackboard
{
public:
  /** The entry for `type`, created on first use; an entry of that name with another type is an error. */
  AnyRepresentation& add(const RepresentationType& type);

  bool contains(const std::string& name) const { return entries.count(name) != 0; }
  AnyRepresentation& entry(const std::string& name);
  const AnyRepresentation& entry(const std::string& name) const;
  std::vector<std::string> names() const;

  /** For writers (the platform, tests): the representation, created if missing. */
  template <typename T> T& provide() { return *static_cast<T*>(add(representationType<T>()).data()); }

  /** For readers: the representation, which must exist. */
  template <typename T> const T& get() const
  {
    const AnyRepresentation& e = entry(representationName<T>());
    checkType(representationName<T>(), e, typeid(T));
    return *static_cast<const T*>(const_cast<AnyRepresentation&>(e).data());
  }

private:
  static void checkType(const std::string& name, const AnyRepresentation& entry, std::type_index wanted);
  std::map<std::string, std::unique_ptr<AnyRepresentation>> entries;
};
} // namespace tessera
