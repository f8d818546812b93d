#pragma once
// The website's static files: web/style.css and web/modules/*.js (ours,
// served as /static/...) and the npm packages of web/package-lock.json in
// web/node_modules (three and uplot, served as /vendor/three/...,
// /vendor/uplot/..., which the pages' import map names). Nothing is loaded
// from elsewhere: the site works offline.
//
// A URL path is mapped to a file by a whitelist, never joined blindly: each
// component must be a plain name ([A-Za-z0-9_.-], not starting with '.'),
// the extension one of .js, .css, .json, .map, and the file, its links
// resolved, must lie inside the served folder. Anything else is not found.

#include <filesystem>
#include <optional>
#include <string_view>

namespace vakhum::server {

/// The web/ folder: $VAKHUM_WEB when set, else the source tree's web/ that
/// the binary was built from. Not checked here (see web_file).
std::filesystem::path web_folder();

/// The file a "/static/..." or "/vendor/{three|uplot}/..." URL path names
/// under `web`, if it exists and the rules above allow it.
std::optional<std::filesystem::path> web_file(const std::filesystem::path& web, std::string_view url_path);

/// "text/javascript; charset=utf-8", "text/css; charset=utf-8", "application/json" ...
std::string_view web_content_type(const std::filesystem::path& file);

}  // namespace vakhum::server
