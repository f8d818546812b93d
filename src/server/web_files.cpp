// The website's static files (server/web_files.h).
#include "vakhum/server/web_files.h"

#include <cstdlib>
#include <string>
#include <system_error>

namespace vakhum::server {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view vendored[] = {"three", "uplot"};

bool plain_name(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.size() > 128) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

bool served_extension(const fs::path& file) {
  const std::string extension = file.extension().string();
  return extension == ".js" || extension == ".css" || extension == ".json" || extension == ".map";
}

/// `base`/`relative` (components checked), if it is a regular file inside `base` with links resolved.
std::optional<fs::path> inside(const fs::path& base, std::string_view relative) {
  fs::path file = base;
  std::size_t start = 0;
  while (start <= relative.size()) {
    std::size_t end = relative.find('/', start);
    if (end == std::string_view::npos) end = relative.size();
    const std::string_view component = relative.substr(start, end - start);
    if (!plain_name(component)) return std::nullopt;
    file /= std::string(component);
    start = end + 1;
  }
  if (!served_extension(file)) return std::nullopt;
  std::error_code error;
  const fs::path real = fs::canonical(file, error);
  if (error) return std::nullopt;
  const fs::path real_base = fs::canonical(base, error);
  if (error) return std::nullopt;
  const std::string prefix = real_base.string() + "/";
  if (real.string().compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  if (!fs::is_regular_file(real, error)) return std::nullopt;
  return real;
}

}  // namespace

fs::path web_folder() {
  const char* from_environment = std::getenv("VAKHUM_WEB");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return VAKHUM_WEB_DIR;
}

std::optional<fs::path> web_file(const fs::path& web, std::string_view url_path) {
  if (url_path.starts_with("/static/")) {
    url_path.remove_prefix(8);
    // Ours only: the stylesheet and the modules, not package.json nor node_modules.
    if (url_path == "style.css") return inside(web, url_path);
    if (url_path.starts_with("modules/") && url_path.find('/', 8) == std::string_view::npos) {
      return inside(web, url_path);
    }
    return std::nullopt;
  }
  if (url_path.starts_with("/vendor/")) {
    url_path.remove_prefix(8);
    const std::size_t slash = url_path.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const std::string_view package = url_path.substr(0, slash);
    for (std::string_view allowed : vendored) {
      if (package == allowed) return inside(web / "node_modules" / std::string(package), url_path.substr(slash + 1));
    }
  }
  return std::nullopt;
}

std::string_view web_content_type(const fs::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".js") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".json" || extension == ".map") return "application/json";
  return "application/octet-stream";
}

}  // namespace vakhum::server
