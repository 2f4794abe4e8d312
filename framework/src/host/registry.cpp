#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/registry.hpp>

#include "host/elf_probe.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

namespace graspbench {

namespace fs = std::filesystem;

struct LoadedLibrary {
  boost::dll::shared_library library;
};

namespace {
constexpr const char* kAbiSymbol = "graspbench_plugin_abi_version";
constexpr const char* kDescriptorSymbol = "graspbench_plugin_descriptor";
constexpr const char* kFilePrefix = "libgraspbench_";

/// "libgraspbench_cshape.so" -> "cshape"; "" when the file is not a plugin library.
std::string plugin_name_of(const fs::path& file) {
  const std::string base = file.filename().string();
  if (file.extension() != ".so" || base.rfind(kFilePrefix, 0) != 0) return "";
  return file.stem().string().substr(std::string(kFilePrefix).size());
}

std::vector<std::string> split_path_list(const char* text) {
  std::vector<std::string> out;
  if (!text) return out;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

std::vector<fs::path> Registry::default_search_path() {
  std::vector<fs::path> path;
  for (const auto& dir : split_path_list(std::getenv("GRASPBENCH_PLUGIN_PATH"))) path.emplace_back(dir);
  // This library's own folder tells build tree (build/lib -> build/plugins) from install
  // (prefix/lib -> prefix/lib/graspbench/plugins).
  const fs::path libdir = boost::dll::this_line_location().parent_path().string();
  path.push_back(libdir.parent_path() / "plugins");
  path.push_back(libdir / "graspbench" / "plugins");
  std::vector<fs::path> unique;
  for (auto& p : path) {
    std::error_code ec;
    fs::path normal = fs::weakly_canonical(p, ec);
    if (ec) normal = p;
    if (std::find(unique.begin(), unique.end(), normal) == unique.end()) unique.push_back(normal);
  }
  return unique;
}

Registry::Registry(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string name = plugin_name_of(file);
      if (!name.empty() && !files_.count(name)) files_[name] = file;  // earlier folders win
    }
  }
}

std::shared_ptr<LoadedLibrary> Registry::open(const fs::path& library) const {
  auto it = libraries_.find(library);
  if (it != libraries_.end()) return it->second;
  detail::check_elf_library(library);  // a truncated or foreign library must not reach dlopen
  auto loaded = std::make_shared<LoadedLibrary>();
  try {
    loaded->library.load(library.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw Error(library.string() + ": cannot be loaded as a plugin: " + e.what());
  }
  libraries_[library] = loaded;
  return loaded;
}

PluginInfo Registry::load(const fs::path& library) const {
  auto loaded = open(library);
  auto& lib = loaded->library;
  // The ABI symbol is read before any function of the library is called.
  if (!lib.has(kAbiSymbol)) {
    throw Error(library.string() + ": not a graspbench plugin (no symbol " + kAbiSymbol + ")");
  }
  const int abi = lib.get<const int>(kAbiSymbol);
  if (abi != GRASPBENCH_ABI_VERSION) {
    throw Error(library.string() + ": built for plugin ABI " + std::to_string(abi) + ", this graspbench has ABI " +
                std::to_string(GRASPBENCH_ABI_VERSION) + "; rebuild the plugin against this graspbench");
  }
  if (!lib.has(kDescriptorSymbol)) {
    throw Error(library.string() + ": no symbol " + kDescriptorSymbol + " (use GRASPBENCH_EXPORT_PLUGIN)");
  }
  PluginInfo info;
  info.library = library;
  try {
    const PluginDescriptor* descriptor = lib.get<const PluginDescriptor*()>(kDescriptorSymbol)();
    if (!descriptor) throw Error("null descriptor");
    info.descriptor = *descriptor;
  } catch (const std::exception& e) {
    throw Error(library.string() + ": reading the plugin descriptor failed: " + e.what());
  }
  const auto problems = check_descriptor(info.descriptor);
  if (!problems.empty()) {
    std::string text = library.string() + ": invalid plugin descriptor:";
    for (const auto& p : problems) text += "\n  - " + p;
    throw Error(text);
  }
  return info;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, file] : files_) out.push_back(name);
  return out;
}

std::optional<fs::path> Registry::library_of(const std::string& name) const {
  auto it = files_.find(name);
  if (it == files_.end()) return std::nullopt;
  return it->second;
}

std::string Registry::unknown_plugin_text(const std::string& name, const std::string& what,
                                          const std::vector<std::string>& candidates) const {
  std::string text = "unknown " + what + " '" + name + "'";
  auto close = closest_matches(name, candidates, 3);
  if (!close.empty()) {
    std::string list;
    for (const auto& c : close) list += (list.empty() ? "" : ", ") + c;
    text += "; closest known: " + list;
  }
  const char* env = std::getenv("GRASPBENCH_PLUGIN_PATH");
  text += " (searched: GRASPBENCH_PLUGIN_PATH=" + std::string(env && *env ? env : "<unset>") + ", then";
  for (const auto& dir : search_path_) text += " " + dir.string();
  return text + ")";
}

const PluginInfo& Registry::info(const std::string& name, PluginKind kind) const {
  if (library_of(name)) return info(name);
  std::vector<std::string> same_kind;
  for (const auto& candidate : names()) {
    try {
      if (info(candidate).descriptor.kind == kind) same_kind.push_back(candidate);
    } catch (const Error&) {
      // a broken library is no suggestion
    }
  }
  throw Error(unknown_plugin_text(name, std::string(to_string(kind)) + " plugin", same_kind));
}

const PluginInfo& Registry::info(const std::string& name) const {
  auto cached = infos_.find(name);
  if (cached != infos_.end()) return cached->second;
  auto file = library_of(name);
  if (!file) {
    throw Error(unknown_plugin_text(name, "plugin", names()));
  }
  PluginInfo loaded = load(*file);
  if (loaded.descriptor.name != name) {
    throw Error(file->string() + ": file name says plugin '" + name + "' but its descriptor says '" +
                loaded.descriptor.name + "'");
  }
  return infos_.emplace(name, std::move(loaded)).first->second;
}

std::vector<PluginInfo> Registry::load_all(std::vector<std::pair<fs::path, std::string>>* failures) const {
  std::vector<PluginInfo> out;
  for (const auto& name : names()) {
    try {
      out.push_back(info(name));
    } catch (const Error& e) {
      if (failures) failures->emplace_back(*library_of(name), e.what());
    }
  }
  return out;
}

std::shared_ptr<Plugin> Registry::create_plugin(const std::string& name, const ParamSet& params) const {
  const PluginInfo& plugin = info(name);
  auto library = open(plugin.library);
  for (const auto& spec : plugin.descriptor.params) {
    if (!params.contains(spec.name)) throw Error("plugin '" + name + "': parameter '" + spec.name + "' missing");
  }
  Plugin* raw = nullptr;
  try {
    raw = plugin.descriptor.create(params);
  } catch (const std::exception& e) {
    throw Error("plugin '" + name + "' could not be created: " + e.what());
  }
  if (!raw) throw Error("plugin '" + name + "': factory returned null");
  // The deleter holds the library, so the code of the object's destructor stays mapped.
  return std::shared_ptr<Plugin>(raw, [library](Plugin* p) { delete p; });
}

void Registry::throw_wrong_interface(const std::string& name) const {
  throw Error("plugin '" + name + "' is a " + to_string(info(name).descriptor.kind) +
              ", which does not fit this pipeline stage");
}

std::vector<std::string> check_descriptor(const PluginDescriptor& d) {
  std::vector<std::string> problems;
  if (d.name.empty()) problems.push_back("empty name");
  for (char c : d.name) {
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_')) {
      problems.push_back("name '" + d.name + "' must be snake_case (a-z, 0-9, _)");
      break;
    }
  }
  if (d.abi_version != GRASPBENCH_ABI_VERSION) problems.push_back("descriptor ABI version differs from the symbol");
  if (d.summary.empty()) problems.push_back("empty summary");
  if (d.summary.find('\n') != std::string::npos) problems.push_back("summary must be one line");
  if (!d.create) problems.push_back("no factory function");
  std::set<std::string> seen;
  for (const auto& spec : d.params) {
    if (spec.name.empty()) problems.push_back("a parameter has an empty name");
    if (!seen.insert(spec.name).second) problems.push_back("parameter '" + spec.name + "' declared twice");
    if (spec.doc.empty()) problems.push_back("parameter '" + spec.name + "' has no doc");
    const std::string bad = check_param_value(spec, spec.default_value);
    if (!bad.empty()) problems.push_back("default of '" + spec.name + "' (" + to_string(spec.default_value) + ") " + bad);
    if (spec.min && spec.max && *spec.min > *spec.max) problems.push_back("parameter '" + spec.name + "': min > max");
  }
  return problems;
}

}  // namespace graspbench
