#pragma once
// The website's routes (docs/api.md): the JSON API under /api/, the pages,
// and the front end's static files. One table maps a path pattern to its
// handler; "{}" in a pattern matches one path segment, passed to the
// handler in order ("/api/entries/{}/file" gives the id).
#include <string>
#include <vector>

#include "vakhum/server/http_exchange.h"
#include "vakhum/server/site.h"

namespace vakhum::server {

using Captures = std::vector<std::string>;
using RouteHandler = Response (*)(Site&, const Request&, const Captures&);

/// The response to a request (GET or HEAD). Library errors become JSON
/// errors: InputError 400 (or 404 when a handler says so), ParseError 422.
Response handle_request(Site& site, const Request& request);

/// 404 with a JSON error naming what was not found.
Response not_found(const std::string& what);
/// A JSON body (compressible, not cached by clients: the catalog may change).
Response json_response(const std::string& json);

/// The catalog filter of a query with /api/entries' parameters (docs/api.md;
/// the pages' listings take the same). Throws InputError for an unknown
/// parameter or a value that names nothing.
EntryFilter entry_filter(const Request& request);

// The handlers, each group in its own file.
Response api_subjects(Site&, const Request&, const Captures&);         // api_routes.cpp
Response api_entries(Site&, const Request&, const Captures&);
Response api_entry(Site&, const Request&, const Captures&);
Response api_entry_file(Site&, const Request&, const Captures&);
Response api_download_zip(Site&, const Request&, const Captures&);
Response static_file(Site&, const Request&, const Captures&);         // static_routes.cpp
Response api_entry_preview_glb(Site&, const Request&, const Captures&);  // preview_routes.cpp
Response api_ct_slice_png(Site&, const Request&, const Captures&);
Response api_ct_dataset_json(Site&, const Request&, const Captures&);
Response api_pgd_animation(Site&, const Request&, const Captures&);   // trial_routes.cpp
Response api_pgd_angles(Site&, const Request&, const Captures&);
Response api_entry_landmarks(Site&, const Request&, const Captures&);
Response api_subject_skeleton(Site&, const Request&, const Captures&);
Response page_home(Site&, const Request&, const Captures&);           // page_routes.cpp
Response page_subject(Site&, const Request&, const Captures&);
Response page_search(Site&, const Request&, const Captures&);
Response page_entry(Site&, const Request&, const Captures&);
Response page_doc(Site&, const Request&, const Captures&);

}  // namespace vakhum::server
