#pragma once
// One registry for every pluggable kind (controllers, disturbances, references, vessel models):
// factories by name, in the order they registered, with the parameters each declares.
//
// A kind is a factory struct with at least
//     std::string name, summary;  std::vector<ParameterSpec> parameters;  create
// and a Registry<Factory> whose KindLayout says how its parameter keys enter the config:
// - under a section of the factory's own name ([pt-ntsmc] alpha = ...): controllers, disturbances;
// - in one section shared by the kind, where a selector key picks the factory ([reference]
//   type = circle, radius = 5): references, vessel models. Each of a factory's keys then acts
//   only while the selector names that factory (ParameterSpec::used_when), and under any condition
//   of its own besides (vessel.uncertainty_scale acts only with vessel.uncertainty = eq56).
//
// The registration macros of every kind (USVTRACK_REGISTER_CONTROLLER, ..._DISTURBANCE,
// ..._REFERENCE, ..._VESSEL) expand to USVTRACK_REGISTER_FACTORY below: in-tree it adds the
// factory at static initialization; in a plugin (USVTRACK_BUILDING_PLUGIN) it only records the
// factory function in the plugin's private list, which the loader collects after the ABI check
// (core/plugin_abi.hpp).
#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/macros.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_code.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct KindLayout {
  std::string kind;             // singular, for messages: "controller", "disturbance"
  std::string shared_section;   // "" : each factory has its own section; else the kind's ("reference")
  std::string selector;         // in the shared section, the key that names the factory ("type")

  bool has_shared_section() const { return !shared_section.empty(); }
};

template <class Factory>
class Registry {
 public:
  explicit Registry(KindLayout layout) : layout_(std::move(layout)) {}

  // Defined once per kind, in that kind's registry source (one registry per process: the CLI
  // and the plugins share it through libusvtrack_simulation).
  static Registry& instance();

  const KindLayout& layout() const { return layout_; }

  // Throws ConfigError for a name that breaks the name rule (core/names.hpp), std::invalid_argument
  // for a name already registered or a factory without create. source says where a user's factory
  // comes from ("plugin '/opt/libpd.so'", "Python class 'laws.Pd'"): what it makes is then called
  // through the guard of core/user_code.hpp. Empty: the framework's own.
  void add(Factory factory, std::string source = {}) {
    check_name(layout_.kind + " name", factory.name);
    if (!factory.create)
      throw std::invalid_argument(layout_.kind + " '" + factory.name + "' has no create function");
    if (find(factory.name))
      throw std::invalid_argument("a " + layout_.kind + " named '" + factory.name + "' is already registered");
    sources_.push_back(std::move(source));
    factories_.push_back(std::move(factory));
  }

  const Factory* find(const std::string& name) const {
    auto it = std::find_if(factories_.begin(), factories_.end(), [&](const Factory& f) { return f.name == name; });
    return it == factories_.end() ? nullptr : &*it;
  }

  // Who registered a factory: its origin when a user brought it (a plugin, a Python class), nullopt
  // for the framework's own factories and for names not registered.
  std::optional<UserCodeOrigin> origin(const std::string& name) const {
    const Factory* factory = find(name);
    if (!factory) return std::nullopt;
    const std::string& source = sources_[static_cast<std::size_t>(factory - factories_.data())];
    if (source.empty()) return std::nullopt;
    return UserCodeOrigin{layout_.kind, name, source};
  }

  // The factory of a name the config gave, or a ConfigError naming it as `what` ("reference type")
  // and listing the registered names: the one message of every make_<kind>().
  const Factory& require(const std::string& name, const std::string& what) const {
    if (const Factory* factory = find(name)) return *factory;
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown " + what + " '" + printable(name) + "'; registered " + layout_.kind + "s: " + known);
  }

  // Sorted, for listings.
  std::vector<std::string> names() const {
    std::vector<std::string> out = names_in_registration_order();
    std::sort(out.begin(), out.end());
    return out;
  }
  // As registered: the choices of a selector key keep the order the kind's source gives them.
  std::vector<std::string> names_in_registration_order() const {
    std::vector<std::string> out;
    for (const auto& f : factories_) out.push_back(f.name);
    return out;
  }

  const std::vector<Factory>& all() const { return factories_; }

  // The factory's specs with their config keys ("pd.kp", or "reference.radius" acting only with
  // reference.type = circle).
  std::vector<ParameterSpec> parameter_specs(const Factory& factory) const {
    return keyed_parameter_specs(layout_, factory.name, factory.parameters);
  }
  // Those of every registered factory, in registration order.
  std::vector<ParameterSpec> all_parameter_specs() const {
    std::vector<ParameterSpec> out;
    for (const auto& f : factories_)
      for (auto& spec : parameter_specs(f)) out.push_back(std::move(spec));
    return out;
  }

  // The name of the section the factory's keys live in: its own name or the kind's section.
  std::string section_of(const std::string& name) const {
    return layout_.has_shared_section() ? layout_.shared_section : name;
  }

 private:
  KindLayout layout_;
  std::vector<Factory> factories_;
  std::vector<std::string> sources_;  // one per factory, in the same order
};

// The keys of one factory as the config knows them (see KindLayout).
std::vector<ParameterSpec> keyed_parameter_specs(const KindLayout& layout, const std::string& name,
                                                 const std::vector<ParameterSpec>& relative);

namespace detail {

// While one is alive, direct registrations (static initializers of a library being dlopen'ed
// that was compiled without USVTRACK_BUILDING_PLUGIN) are counted and dropped instead of
// reaching a registry: a library is only trusted after its ABI check.
class DirectRegistrationBarrier {
 public:
  DirectRegistrationBarrier();
  ~DirectRegistrationBarrier();
  DirectRegistrationBarrier(const DirectRegistrationBarrier&) = delete;
  DirectRegistrationBarrier& operator=(const DirectRegistrationBarrier&) = delete;
  int dropped() const;
};

// True when a barrier is alive; the registration is then counted as dropped.
bool drop_direct_registration();

template <class Factory>
bool register_factory(Factory (*make)()) {
  if (drop_direct_registration()) return false;
  Registry<Factory>::instance().add(make());
  return true;
}

}  // namespace detail

}  // namespace usv
USVTRACK_API_END

#if defined(USVTRACK_BUILDING_PLUGIN)

#include "usvtrack/core/plugin_abi.hpp"
#include "usvtrack/build_info.hpp"

namespace usv::plugin_detail {
// The plugin's own list of each kind, filled at dlopen time. Hidden, so that every plugin keeps
// its own.
template <class Factory>
[[gnu::visibility("hidden")]] inline std::vector<Factory (*)()>& recorded() {
  static std::vector<Factory (*)()> list;
  return list;
}
template <class Factory>
[[gnu::visibility("hidden")]] inline bool record(Factory (*make)()) {
  recorded<Factory>().push_back(make);
  return true;
}
template <class Factory>
[[gnu::visibility("hidden")]] inline void collect(std::vector<Factory>* out) {
  for (auto make : recorded<Factory>()) out->push_back(make());
}
}  // namespace usv::plugin_detail

// The entry points every plugin has (core/plugin_abi.hpp). Inline (every source of a plugin may
// include this header) and marked used, so they are emitted and exported without declarations.
extern "C" {
[[gnu::visibility("default"), gnu::used]] inline int usvtrack_plugin_abi_version() {
  return USVTRACK_PLUGIN_ABI_VERSION;
}
[[gnu::visibility("default"), gnu::used]] inline const char* usvtrack_plugin_framework_version() {
  return ::usv::build::version;
}
}

// The entry point of one kind, defined by that kind's registry header: it hands the loader the
// factories the plugin recorded of that kind.
#define USVTRACK_DEFINE_PLUGIN_ENTRY(entry_symbol, Factory)                                 \
  extern "C" [[gnu::visibility("default"), gnu::used]] inline void entry_symbol(            \
      std::vector<Factory>* out) {                                                          \
    ::usv::plugin_detail::collect<Factory>(out);                                            \
  }

#define USVTRACK_REGISTER_FACTORY(Factory, factory_function)                                \
  namespace {                                                                               \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_registered_, __LINE__) =             \
      ::usv::plugin_detail::record<Factory>(&factory_function);                             \
  }

#else

#define USVTRACK_DEFINE_PLUGIN_ENTRY(entry_symbol, Factory)

#define USVTRACK_REGISTER_FACTORY(Factory, factory_function)                                \
  namespace {                                                                               \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_registered_, __LINE__) =             \
      ::usv::detail::register_factory<Factory>(&factory_function);                          \
  }

#endif
