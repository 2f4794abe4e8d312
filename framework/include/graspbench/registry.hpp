#pragma once
/// \file registry.hpp
/// Finds plugin libraries, checks their ABI, reads their descriptors and creates plugin objects.
///
/// A plugin library is a file named libgraspbench_<name>.so in a search folder. Its ABI version
/// symbol is read before any of its functions is called; objects it creates keep it loaded.

#include <graspbench/plugin.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace graspbench {

struct LoadedLibrary;  // the Boost.DLL handle, kept private

/// A plugin library that was read successfully.
struct PluginInfo {
  PluginDescriptor descriptor;
  std::filesystem::path library;
};

class Registry {
 public:
  /// $GRASPBENCH_PLUGIN_PATH (colon-separated) first, then the build tree's plugins/ folder next
  /// to the framework library, then the install prefix's lib/graspbench/plugins.
  static std::vector<std::filesystem::path> default_search_path();

  explicit Registry(std::vector<std::filesystem::path> search_path = default_search_path());

  /// Reads one library: checks the ABI symbol, then reads the descriptor. Throws Error naming
  /// the file on a missing symbol, an ABI mismatch, or an invalid descriptor.
  PluginInfo load(const std::filesystem::path& library) const;

  /// Names of all plugin libraries found (from their file names; nothing is loaded), sorted.
  std::vector<std::string> names() const;
  /// The library file of plugin `name`, if found.
  std::optional<std::filesystem::path> library_of(const std::string& name) const;
  /// Loads and returns plugin `name`; throws Error (with the closest names) when unknown.
  const PluginInfo& info(const std::string& name) const;
  /// Loads plugin `name` of kind `kind`; when no such plugin exists, throws Error suggesting
  /// only plugins of that kind and naming every folder searched (GRASPBENCH_PLUGIN_PATH first).
  const PluginInfo& info(const std::string& name, PluginKind kind) const;
  /// Loads every plugin found; libraries that fail are returned in `failures` (path, reason).
  std::vector<PluginInfo> load_all(std::vector<std::pair<std::filesystem::path, std::string>>* failures) const;

  /// Creates plugin `name` from already-validated parameters. Throws Error when the plugin is of
  /// another kind than `Interface`, or when its factory throws.
  template <class Interface>
  std::shared_ptr<Interface> create(const std::string& name, const ParamSet& params) const {
    std::shared_ptr<Plugin> object = create_plugin(name, params);
    auto typed = std::dynamic_pointer_cast<Interface>(object);
    if (!typed) throw_wrong_interface(name);
    return typed;
  }
  std::shared_ptr<Plugin> create_plugin(const std::string& name, const ParamSet& params) const;

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

 private:
  [[noreturn]] void throw_wrong_interface(const std::string& name) const;
  std::string unknown_plugin_text(const std::string& name, const std::string& what,
                                  const std::vector<std::string>& candidates) const;
  std::shared_ptr<LoadedLibrary> open(const std::filesystem::path& library) const;

  std::vector<std::filesystem::path> search_path_;
  std::map<std::string, std::filesystem::path> files_;  // name -> first library found
  mutable std::map<std::string, PluginInfo> infos_;
  mutable std::map<std::filesystem::path, std::shared_ptr<LoadedLibrary>> libraries_;
};

/// Checks a descriptor's own consistency (name, summary, factory, each default within its
/// declaration); returns the problems found.
std::vector<std::string> check_descriptor(const PluginDescriptor& descriptor);

}  // namespace graspbench
