// The module base and the declarations a module makes once, as members in its header:
//   Requires<CameraMatrix> cameraMatrix{this};   read this frame; its provider runs first
//   Uses<RobotPose> robotPose{this};             read, possibly last frame's value; no ordering
//   Provides<BackgroundTiles> tiles{this};       written by update()
//   Parameters<TileProjectorParameters> parameters{this};  from tileProjector.json, validated
// and, in its source file, MAKE_MODULE(TileProjector) inside namespace tessera. Nothing
// else needs editing to add a module but a line in a modules.json.
#pragma once

#include "Framework/Blackboard.h"
#include "Framework/Config.h"
#include "Framework/Validation.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{
enum class DependencyKind
{
  requires_,
  uses,
  provides
};

struct Dependency
{
  DependencyKind kind;
  RepresentationType type;
  std::function<void(AnyRepresentation&)> bind; // points the member at its blackboard entry
};

struct ParameterSlot
{
  nlohmann::json defaults;
  std::function<void(const nlohmann::json&)> assign;
};

class Module
{
public:
  Module() = default;
  Module(const Module&) = delete; // the declarations point into the module
  Module& operator=(const Module&) = delete;
  virtual ~Module() = default;

  /** One frame: read what is required and used, write what is provided. */
  virtual void update() = 0;
  /** Once, after the parameters are loaded and before the first update(). */
  virtual void initialize() {}

  const std::vector<Dependency>& dependencies() const { return dependencies_; }
  const std::optional<ParameterSlot>& parameterSlot() const { return parameters_; }

  /** The configuration the module was created with (valid from initialize() on). */
  const Config& config() const { return *config_; }

private:
  template <typename T, DependencyKind kind> friend class Input;
  template <typename T> friend class Provides;
  template <Validated P> friend class Parameters;
  friend class Cycle;

  void declare(DependencyKind kind, RepresentationType type, std::function<void(AnyRepresentation&)> bind)
  {
    dependencies_.push_back({kind, std::move(type), std::move(bind)});
  }

  std::vector<Dependency> dependencies_;
  std::optional<ParameterSlot> parameters_;
  const Config* config_ = nullptr;
};

/** What Requires and Uses have in common: a read-only view of a representation on the blackboard. */
template <typename T, DependencyKind kind> class Input
{
public:
  explicit Input(Module* module)
  {
    module->declare(kind, representationType<T>(),
                    [this](AnyRepresentation& entry) { value = static_cast<const T*>(entry.data()); });
  }
  const T& operator*() const { return *value; }
  const T* operator->() const { return value; }

private:
  const T* value = nullptr;
};

/** Read this frame: the provider runs before the module. */
template <typename T> using Requires = Input<T, DependencyKind::requires_>;
/** Read, possibly last frame's value: no ordering (for feedback loops). */
template <typename T> using Uses = Input<T, DependencyKind::uses>;

template <typename T> class Provides
{
public:
  explicit Provides(Module* module)
  {
    module->declare(DependencyKind::provides, representationType<T>(),
                    [this](AnyRepresentation& entry) { value = static_cast<T*>(entry.data()); });
  }
  T& operator*() const { return *value; }
  T* operator->() const { return value; }

private:
  T* value = nullptr;
};

/**
 * A module's parameters: read from the file once, before initialize(), and validated there
 * (P::validate(), see Validation.h); a bad value is an error naming the file and the key.
 */
template <Validated P> class Parameters
{
public:
  explicit Parameters(Module* module)
  {
    module->parameters_ = ParameterSlot{nlohmann::json(P{}), [this](const nlohmann::json& j)
                                        {
                                          P loaded = j.get<P>();
                                          validateValue(loaded);
                                          value = std::move(loaded);
                                        }};
  }
  const P& operator*() const { return value; }
  const P* operator->() const { return &value; }

private:
  P value{};
};

/**
 * The module types linked into the program, by name. Filled by MAKE_MODULE before main()
 * and only read afterwards: it holds types, never per-robot state.
 */
class ModuleRegistry
{
public:
  using Factory = std::unique_ptr<Module> (*)();

  static ModuleRegistry& instance();

  bool add(const std::string& name, Factory factory);
  bool contains(const std::string& name) const { return factories.count(name) != 0; }
  std::unique_ptr<Module> create(const std::string& name) const;
  std::vector<std::string> names() const;

private:
  std::map<std::string, Factory> factories;
};
} // namespace tessera

/** Registers a module type under its class name; use in the module's source, inside namespace tessera. */
#define MAKE_MODULE(Type)                                                                                              \
  namespace                                                                                                            \
  {                                                                                                                    \
  [[maybe_unused]] const bool registered##Type = ::tessera::ModuleRegistry::instance().add(                            \
      #Type, []() -> std::unique_ptr<::tessera::Module> { return std::make_unique<Type>(); });                         \
  }
