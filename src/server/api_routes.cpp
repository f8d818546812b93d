// The JSON API over the catalog, and the downloads (docs/api.md).
#include <algorithm>
#include <charconv>
#include <set>

#include <nlohmann/json.hpp>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/io/zip_stream_writer.h"
#include "vakhum/server/http_semantics.h"
#include "vakhum/server/routes.h"

namespace vakhum::server {
namespace {

// A JSON body that clients may revalidate: its ETag is its sha256.
Response revalidated_json(const nlohmann::json& json) {
  Response response = json_response(json.dump());
  response.etag = sha256_hex(response.body);
  return response;
}

int integer_parameter(const std::string& name, const std::string& value) {
  int result = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (ec != std::errc() || end != value.data() + value.size()) {
    throw InputError("?" + name + "=" + value + ": expected an integer");
  }
  return result;
}

}  // namespace

// The catalog filter of /api/entries' query (routes.h); an unknown parameter
// is refused (a typo would otherwise list everything).
EntryFilter entry_filter(const Request& request) {
  EntryFilter f;
  const std::map<std::string, std::optional<std::string>*> texts = {
      {"section", &f.section}, {"subject", &f.subject},     {"registered_to", &f.registered_to},
      {"kind", &f.kind},       {"format", &f.format},       {"bone", &f.bone},
      {"side", &f.side},       {"resolution", &f.resolution}, {"task", &f.task},
      {"simulation", &f.simulation}};
  const std::map<std::string, std::optional<int>*> numbers = {
      {"level", &f.level}, {"dataset", &f.dataset}, {"sequence", &f.sequence}};
  for (const auto& [key, value] : request.query) {
    if (value.empty()) continue;
    if (const auto t = texts.find(key); t != texts.end()) {
      *t->second = value;
    } else if (const auto n = numbers.find(key); n != numbers.end()) {
      *n->second = integer_parameter(key, value);
    } else if (key == "smoothed") {
      if (value != "true" && value != "false" && value != "1" && value != "0") {
        throw InputError("?smoothed=" + value + ": expected true or false");
      }
      f.smoothed = value == "true" || value == "1";
    } else if (key == "q") {
      f.text = value;
    } else if (key != "limit" && key != "offset") {
      throw InputError("?" + key + "=: unknown parameter; expected subject, kind, bone, side, resolution, level, task, "
                       "section, format, registered_to, dataset, sequence, smoothed, simulation, q, limit or offset");
    }
  }
  return normalised_filter(std::move(f));
}

namespace {

// Content-Disposition's file name: the entry's own, in safe characters.
std::string attachment(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  for (char& c : name) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
    if (!safe) c = '_';
  }
  return "attachment; filename=\"" + name + "\"";
}

std::vector<std::int64_t> parse_ids(const std::string& list) {
  std::vector<std::int64_t> ids;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    start = comma + 1;
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), id);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || id <= 0) {
      throw InputError("?ids=: \"" + item + "\" is not an entry id; expected ids such as 12,15,40");
    }
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    if (ids.size() > 10000) throw InputError("?ids=: more than 10000 entries in one download");
  }
  return ids;
}

}  // namespace

Response api_subjects(Site& site, const Request&, const Captures&) {
  nlohmann::json subjects = nlohmann::json::array();
  for (const auto& [subject, count] : site.catalog().subjects()) {
    EntryFilter filter;
    filter.subject = subject;
    std::map<std::string, std::size_t> kinds;
    for (const CatalogEntry& e : site.catalog().entries(filter)) ++kinds[e.kind];
    subjects.push_back({{"subject", subject}, {"entries", count}, {"kinds", kinds}});
  }
  return revalidated_json(subjects);
}

Response api_entries(Site& site, const Request& request, const Captures&) {
  const EntryFilter filter = entry_filter(request);
  const std::vector<CatalogEntry> entries = site.catalog().entries(filter);
  const std::size_t offset = request.parameter("offset") ? integer_parameter("offset", *request.parameter("offset")) : 0;
  const std::size_t limit =
      request.parameter("limit") ? integer_parameter("limit", *request.parameter("limit")) : entries.size();
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = offset; i < entries.size() && i - offset < limit; ++i) list.push_back(entry_json(entries[i]));
  Response response = revalidated_json(list);
  response.headers.emplace_back("X-Total-Count", std::to_string(entries.size()));
  return response;
}

Response api_entry(Site& site, const Request&, const Captures& captures) {
  const auto record = site.entry_record(captures[0]);
  if (!record) return not_found("entry " + captures[0]);
  Response response;
  response.content_type = "application/json";
  response.compressible = true;
  response.headers.emplace_back("Cache-Control", "no-cache");
  response.owner = record;
  response.view = record->json;
  response.etag = record->json_sha256;
  return response;
}

Response api_entry_file(Site& site, const Request& request, const Captures& captures) {
  const auto entry = site.entry(captures[0]);
  if (!entry) return not_found("entry " + captures[0]);
  std::optional<Site::FileBytes> file;
  try {
    // A revalidation that the catalog's sha256 answers needs no bytes (an
    // archive member would be inflated for nothing): the 304 follows.
    const std::string if_none_match = request.header("if-none-match");
    file = site.file_bytes(*entry, if_none_match.empty() || !etag_matches(if_none_match, entry->sha256));
  } catch (const InputError& e) {
    return error_response(409, e.what());
  }
  if (!file) return not_found("entry " + captures[0] + "'s file");
  Response response;
  response.content_type = content_type_of(entry->path);
  response.owner = file->owner;
  response.view = file->bytes;
  response.etag = entry->sha256;
  response.compressible = is_compressible_type(response.content_type);
  response.headers.emplace_back("Content-Disposition", attachment(entry->path));
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

// A subset of the tree as one zip, streamed member by member: each member's
// bytes are read only when its turn comes, and nothing is written to disk.
Response api_download_zip(Site& site, const Request& request, const Captures&) {
  const auto ids = request.parameter("ids");
  if (!ids || ids->empty()) throw InputError("?ids=: expected the ids of the entries to download, such as 12,15,40");
  std::vector<CatalogEntry> entries;
  std::vector<ZipStreamWriter::Member> members;
  for (std::int64_t id : parse_ids(*ids)) {
    auto entry = site.catalog().entry(id);
    if (!entry) return not_found("entry " + std::to_string(id));
    members.push_back({entry->path, entry->bytes});
    entries.push_back(std::move(*entry));
  }
  struct State {
    State(Site& s, std::vector<CatalogEntry> e, std::vector<ZipStreamWriter::Member> m)
        : site(s), entries(std::move(e)), zip(std::move(m)) {}
    Site& site;
    std::vector<CatalogEntry> entries;
    ZipStreamWriter zip;
    std::size_t member = 0;
    int phase = 0;  // 0 local header, 1 data, 2 descriptor; member == size: central directory, then the end
    std::string piece;
    std::optional<Site::FileBytes> file;
    std::size_t sent = 0;
  };
  auto state = std::make_shared<State>(site, std::move(entries), std::move(members));
  auto stream = std::make_shared<BodyStream>();
  stream->length = state->zip.archive_bytes();
  stream->next = [state]() -> std::string_view {
    constexpr std::size_t piece_bytes = std::size_t{4} << 20;
    State& s = *state;
    if (s.member == s.entries.size()) {
      if (s.phase == 3) return {};
      s.phase = 3;
      s.piece = s.zip.central_directory();
      return s.piece;
    }
    switch (s.phase) {
      case 0:
        s.phase = 1;
        s.file = s.site.file_bytes(s.entries[s.member]);
        if (!s.file) throw InputError(s.entries[s.member].path + ": no longer a file inside the tree");
        s.sent = 0;
        s.piece = s.zip.local_header(s.member);
        return s.piece;
      case 1: {
        if (s.sent < s.file->bytes.size()) {
          const std::string_view part = s.file->bytes.substr(s.sent, piece_bytes);
          s.sent += part.size();
          s.zip.add_data(s.member, part);
          return part;
        }
        s.phase = 0;
        s.file.reset();
        s.piece = s.zip.data_descriptor(s.member++);
        return s.piece;
      }
    }
    return {};
  };
  Response response;
  response.content_type = "application/zip";
  response.stream = stream;
  response.headers.emplace_back("Content-Disposition", "attachment; filename=\"vakhum_subset.zip\"");
  response.headers.emplace_back("Cache-Control", "no-store");
  return response;
}

}  // namespace vakhum::server
