// The website's route table (see routes.h; every call in docs/api.md).
#include "vakhum/server/routes.h"

#include <iostream>

#include "vakhum/io/parse_error.h"

namespace vakhum::server {
namespace {

struct Route {
  const char* pattern;
  RouteHandler handler;
};

// "{}" matches one non-empty segment.
const Route routes[] = {
    {"/api/subjects", api_subjects},
    {"/api/entries", api_entries},
    {"/api/entries/{}", api_entry},
    {"/api/entries/{}/file", api_entry_file},
    {"/api/download.zip", api_download_zip},
    {"/api/entries/{}/preview.glb", api_entry_preview_glb},
    {"/api/ct/{}/slice.png", api_ct_slice_png},
    {"/api/ct/{}/dataset.json", api_ct_dataset_json},
    {"/api/pgd/{}/animation.glb", api_pgd_animation},
    {"/api/pgd/{}/angles.json", api_pgd_angles},
    {"/api/entries/{}/landmarks.json", api_entry_landmarks},
    {"/api/subjects/{}/skeleton.glb", api_subject_skeleton},
    {"/", page_home},
    {"/subjects/{}", page_subject},
    {"/search", page_search},
    {"/entries/{}", page_entry},
    {"/docs/{}", page_doc},
};

bool match(std::string_view pattern, std::string_view path, Captures& captures) {
  captures.clear();
  while (!pattern.empty() || !path.empty()) {
    if (pattern.empty() || path.empty() || pattern.front() != '/' || path.front() != '/') return false;
    pattern.remove_prefix(1);
    path.remove_prefix(1);
    const std::string_view p = pattern.substr(0, pattern.find('/'));
    const std::string_view s = path.substr(0, path.find('/'));
    if (p == "{}") {
      if (s.empty()) return false;
      captures.emplace_back(s);
    } else if (p != s) {
      return false;
    }
    pattern.remove_prefix(p.size());
    path.remove_prefix(s.size());
  }
  return true;
}

}  // namespace

Response not_found(const std::string& what) { return error_response(404, "not found: " + what); }

Response json_response(const std::string& json) {
  Response response;
  response.content_type = "application/json";
  response.body = json;
  response.body += '\n';
  response.compressible = true;
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

Response handle_request(Site& site, const Request& request) {
  try {
    Captures captures;
    for (const Route& route : routes) {
      if (match(route.pattern, request.path, captures)) return route.handler(site, request, captures);
    }
    if (request.path.starts_with("/static/") || request.path.starts_with("/vendor/")) {
      return static_file(site, request, {});
    }
    return not_found(request.path);
  } catch (const PreviewBusy& e) {
    Response busy = error_response(503, e.what());
    busy.headers.emplace_back("Retry-After", "5");
    return busy;
  } catch (const ParseError& e) {
    return error_response(422, e.what());
  } catch (const CatalogUnavailable& e) {
    return error_response(503, e.what());  // the catalog's server is down: a load balancer asks another replica
  } catch (const InputError& e) {
    return error_response(400, e.what());
  }
}

}  // namespace vakhum::server
