#include "loadable_module.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>


namespace fs = std::filesystem;

namespace vakhum {
namespace {

// The folder of the program or shared object that holds this code: the
// executable, a test, or the Python module. The loader names a shared
// object by the path it loaded; the program has no name of its own there
// (dladdr would give argv[0], "vakhum" when run from PATH), so it is
// /proc/self/exe.
fs::path caller_folder() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<const void*>(&caller_folder), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) == 0 ||
      map == nullptr) {
    return {};
  }
  std::error_code error;
  const fs::path caller = map->l_name[0] == '\0' ? fs::read_symlink("/proc/self/exe", error)
                                                   : fs::weakly_canonical(map->l_name, error);
  return error ? fs::path() : caller.parent_path();
}

// VAKHUM_MODULE_DIR; the build folder for a program inside it; beside an
// installed executable ($prefix/bin/../$libdir/vakhum, wherever the prefix was
// moved by `cmake --install --prefix`); the configured $libdir/vakhum.
fs::path module_folder(const char* file) {
  if (const char* folder = std::getenv("VAKHUM_MODULE_DIR"); folder != nullptr && *folder != '\0') return folder;
  const fs::path build = VAKHUM_BUILD_MODULE_DIR;
  const fs::path caller = caller_folder();
  const auto [mismatch, end] = std::mismatch(build.begin(), build.end(), caller.begin(), caller.end());
  if (mismatch == build.end()) return build;
  const fs::path beside = caller.parent_path() / VAKHUM_INSTALL_MODULE_SUBDIR;
  std::error_code error;
  if (fs::is_regular_file(beside / file, error)) return beside;
  return VAKHUM_INSTALL_MODULE_DIR;
}

}  // namespace

const void* load_module_table(const char* file, const char* entry, const char* what, const char* version,
                              std::uint32_t table_bytes) {
  static std::mutex mutex;
  static std::map<std::string, const void*> tables;  // by entry; modules stay loaded
  const std::lock_guard lock(mutex);
  if (const auto found = tables.find(entry); found != tables.end()) return found->second;

  const fs::path path = module_folder(file) / file;
  const std::string failure = std::string(what) + " needs the module " + path.string() + ", which ";
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw ModuleError(failure + "cannot be loaded: " + dlerror() +
                      " (VAKHUM_MODULE_DIR can name the folder that holds it; docs/building.md)");
  }
  using Entry = const void* (*)();
  const auto function = reinterpret_cast<Entry>(dlsym(handle, entry));
  if (function == nullptr) throw ModuleError(failure + "has no " + entry + ": not a vakhum module");
  const void* table = function();
  const auto* stamp = static_cast<const ModuleStamp*>(table);
  if (std::strcmp(stamp->version, version) != 0 || stamp->table_bytes != table_bytes) {
    throw ModuleError(failure + "was built for another vakhum (version " + stamp->version + ", a table of " +
                      std::to_string(stamp->table_bytes) + " bytes; this one: " + version + ", " +
                      std::to_string(table_bytes) + " bytes): install both from one build");
  }
  tables.emplace(entry, table);
  return table;
}

}  // namespace vakhum
