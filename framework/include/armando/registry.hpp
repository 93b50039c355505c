// Run-time selection of models by category and config name.
//
// A model is one class deriving from a category's interface (Eos, Kernel, Term, ...), with
//   - a constructor  Model(const Params&, const ModelContext&)
//   - a static       std::vector<ParamSpec> parameters()
// and one registration line beside it, in its plugin library:
//
//   ARMANDO_REGISTER(ShockEos, "shock", "Mie-Grueneisen EOS on the shock Hugoniot");
//
// Each plugin library also carries, once, ARMANDO_PLUGIN_LIBRARY(); the loader calls the
// entry point it defines. The framework never names a concrete model.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "armando/params.hpp"
#include "armando/version.hpp"

namespace armando {

// What a model may know about where it is built.
struct ModelContext {
  int dim = 3;                     // spatial dimension of the case
  std::filesystem::path case_dir;  // folder of the case file (relative paths start here)
  std::string owner;               // config path of the model, e.g. "materials.mercury"
  const class Registry* registry = nullptr;
  std::vector<std::string> materials;  // the case's material names, in index order (may be empty)
  std::vector<double> specific_heats;  // their specific heats [J/(kg K)], 0 where unknown
  std::vector<std::string> strengths;  // their strength models, "" for a fluid
};

class Registry {
 public:
  struct Entry {
    std::string category;
    std::string name;
    std::string doc;
    std::string library;  // file the model came from
    std::vector<ParamSpec> params;
    std::function<std::shared_ptr<void>(const Params&, const ModelContext&)> make;
  };

  // The categories the framework knows, in display order.
  static const std::vector<std::string>& categories();

  // Add a model (called through a plugin's entry point). A second model with the same
  // category and name is an InputError naming both library files.
  void add(Entry e);

  template <class Model>
  void add_model(const std::string& name, const std::string& doc) {
    using Base = typename Model::Base;
    Entry e;
    e.category = Base::category;
    e.name = name;
    e.doc = doc;
    e.library = current_library_;
    e.params = Model::parameters();
    e.make = [](const Params& p, const ModelContext& c) -> std::shared_ptr<void> {
      std::shared_ptr<Base> b = std::make_shared<Model>(p, c);
      return b;
    };
    add(std::move(e));
  }

  // Look up; an unknown name is an InputError listing the category's names and the nearest.
  // `where` prefixes the message (e.g. "case.yaml:14:5").
  const Entry& find(const std::string& category, const std::string& name,
                    const std::string& where = "") const;
  bool has(const std::string& category, const std::string& name) const;
  std::vector<std::string> names(const std::string& category) const;
  std::vector<const Entry*> all() const;

  template <class Base>
  std::shared_ptr<Base> create(const std::string& name, const Params& p,
                               const ModelContext& ctx) const {
    const Entry& e = find(Base::category, name);
    return std::static_pointer_cast<Base>(e.make(p, ctx));
  }

  // Set by the loader while a library registers, so entries know their origin.
  void set_current_library(std::string lib) { current_library_ = std::move(lib); }

  // The libraries (real paths) whose models are registered here, so that each is loaded
  // once whichever route names it (`plugins:`, a default folder, ARMANDO_PLUGIN_PATH).
  bool has_library(const std::filesystem::path& real_path) const {
    for (const auto& l : libraries_)
      if (l == real_path) return true;
    return false;
  }
  void add_library(std::filesystem::path real_path) { libraries_.push_back(std::move(real_path)); }

 private:
  std::map<std::string, std::map<std::string, Entry>> entries_;
  std::string current_library_ = "(built in)";
  std::vector<std::filesystem::path> libraries_;
};

namespace detail {
using RegistrationFn = void (*)(Registry&);
// One list per shared library: hidden visibility keeps each library's copy its own.
[[gnu::visibility("hidden")]] inline std::vector<RegistrationFn>& library_registrations() {
  static std::vector<RegistrationFn> list;
  return list;
}
struct Registrar {
  explicit Registrar(RegistrationFn f) { library_registrations().push_back(f); }
};
}  // namespace detail

}  // namespace armando

#define ARMANDO_CAT_(a, b) a##b
#define ARMANDO_CAT(a, b) ARMANDO_CAT_(a, b)

// Register `Class` under its category (from Class::Base) as config name NAME.
#define ARMANDO_REGISTER(Class, NAME, DOC)                                      \
  namespace {                                                                   \
  const ::armando::detail::Registrar ARMANDO_CAT(armando_registrar_, __LINE__){ \
      [](::armando::Registry& r) { r.add_model<Class>(NAME, DOC); }};           \
  }

// Once per plugin library: the entry points the loader looks for.
#define ARMANDO_PLUGIN_LIBRARY()                                               \
  extern "C" [[gnu::visibility("default")]] int armando_plugin_abi_version() { \
    return ::armando::abi_version;                                             \
  }                                                                            \
  extern "C" [[gnu::visibility("default")]] void armando_plugin_register(      \
      ::armando::Registry& registry) {                                         \
    for (auto f : ::armando::detail::library_registrations()) f(registry);     \
  }
