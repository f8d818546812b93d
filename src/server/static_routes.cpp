// The front end's files (web/ and the npm packages it imports), from the
// list the site made when it opened (site.h): no URL is a file-system path.
#include <memory>

#include "vakhum/server/routes.h"

namespace vakhum::server {

Response static_file(Site& site, const Request& request, const Captures&) {
  const auto file = site.web_file(request.path);
  if (!file) return not_found(request.path);
  Response response;
  response.content_type = content_type_of(file->path.filename().string());
  response.view = file->bytes;
  response.owner = file;
  response.compressible = is_compressible_type(response.content_type);
  // Revalidated on every load (the files change with the installation):
  // cheap with the ETag, and a browser never runs a stale module.
  response.etag = file->sha256;
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

}  // namespace vakhum::server
