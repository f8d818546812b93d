// vakhum serve: the repository website of a VAKHUM tree (guide chapter I),
// a thin layer over server/ (docs/api.md).
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/io/parallel.h"
#include "vakhum/server/http_server.h"
#include "vakhum/server/routes.h"
#include "vakhum/server/site.h"

namespace vakhum::cli {
namespace {

namespace fs = std::filesystem;

struct ServeOptions {
  std::string root;
  std::string catalog;
  server::ServerOptions server;
  bool no_index = false;
  double request_timeout_s = 10.0;
};

void serve(ServeOptions o, const Globals& globals) {
  o.server.limits.request_timeout = std::chrono::milliseconds(static_cast<long>(o.request_timeout_s * 1000.0));
  o.server.threads = default_thread_count();  // the global --threads, VAKHUM_THREADS or one per core
  const fs::path root = o.root.empty() ? default_synthetic_subject(globals) : fs::path(o.root);
  // The catalog is brought up to date first (incremental: only files that
  // changed since the last index are read again).
  if (!o.no_index) {
    if (o.catalog.empty()) check_output(default_catalog_path(root), {.create_parents = true});
    const IndexSummary summary =
        index_repository(root, {o.catalog, o.server.threads, progress_reporter(globals, "serve: indexing")});
    note(globals, "catalog of " + root.string() + ": " + std::to_string(summary.entries) + " entries (" +
                      std::to_string(summary.read) + " read now)");
  }
  server::SiteOptions site_options;
  site_options.root = root;
  site_options.catalog = o.catalog;
  site_options.preview_slots = o.server.threads;
  server::Site site(site_options);
  server::run_http_server(
      o.server, [&site](const server::Request& request) { return server::handle_request(site, request); },
      [&](std::uint16_t port) {
        const std::string host = o.server.host.find(':') != std::string::npos ? "[" + o.server.host + "]" : o.server.host;
        std::printf("vakhum: serving %s at http://%s:%u/\n", root.c_str(), host.c_str(), port);
        std::fflush(stdout);
      });
}

}  // namespace

void add_serve_command(CLI::App& app, const Globals& globals, Action& run) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* serve_app = app.add_subcommand(
      "serve",
      "The repository website of a VAKHUM tree: browse, search, preview and download (guide chapter I).\n"
      "Read-only (GET and HEAD); binds to loopback unless --host says otherwise.\n"
      "Without ROOT it serves the synthetic subject of `vakhum demo` (written first if missing).\n"
      "The JSON API is in docs/api.md.\n"
      "Example: vakhum serve DATA_ROOT --port 8080   (then open http://127.0.0.1:8080/)");
  serve_app->add_option("root", o->root, "The tree: a folder with DOC/ and DATA/ (default: the synthetic subject)")
      ->check(CLI::ExistingDirectory);
  serve_app->add_option("--host", o->server.host, "Address to listen on (default 127.0.0.1; 0.0.0.0 for all)");
  serve_app->add_option("--port", o->server.port, "TCP port (default 8080; 0 picks a free one)");
  serve_app->add_option("--catalog", o->catalog,
                        "The catalog: an SQLite file (default ROOT/.vakhum/catalog.sqlite), or a PostgreSQL URL\n"
                        "(postgresql://user@host/db) or libpq connection string, which several `vakhum serve`\n"
                        "processes may share (docs/deployment.md)");
  serve_app->add_option("--request-timeout", o->request_timeout_s,
                        "Seconds a client has to send a whole request head, and a keep-alive connection may idle "
                        "(default 10)")
      ->check(positive_number);
  serve_app->add_option("--max-connections", o->server.limits.max_connections,
                        "Connections served at once; one more is answered 503 (default 2048)")
      ->check(CLI::PositiveNumber);
  serve_app->add_flag("--no-index", o->no_index,
                      "Serve the catalog as it is, without bringing it up to date first");
  serve_app->callback([o, &globals, &run] { run = [o, &globals] { serve(*o, globals); }; });
}

}  // namespace vakhum::cli
