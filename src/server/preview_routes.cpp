// The 3D and CT previews of the website (docs/api.md): a mesh's or FE
// mesh's .glb (surface/mesh_glb.h, fe/fe_preview.h), a CT dataset's slice
// as PNG with bone contours (imaging/slice_preview.h) and the dataset's
// description (database/entry_dataset.h). The bytes go through the site's
// preview cache keyed by content and parameters; the objects a preview is
// made from (a CT dataset's Volume, an overlay's mesh) are kept in small
// caches of their own, since loading a dataset is the slow part: a slice
// of a loaded dataset is made in milliseconds, so uncached slices stay
// fast (the goal: p99 <= 100 ms at 16 connections).
#include <cmath>
#include <functional>
#include <future>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <variant>

#include "vakhum/database/entry_dataset.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/fe_preview.h"
#include "vakhum/imaging/slice_preview.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/server/routes.h"
#include "vakhum/surface/mesh_glb.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum::server {
namespace {

// At most `capacity` objects by key, least recently used out first; an
// object asked for by several requests at once is made once (the others
// wait for it); a failure reaches every waiting caller and is not kept.
template <class T>
class ObjectCache {
 public:
  using Object = std::shared_ptr<const T>;
  explicit ObjectCache(std::size_t capacity) : capacity_(capacity) {}

  /// The object of `key` if it is cached (waiting for it while it is made), else nullptr.
  Object find(const std::string& key) {
    std::shared_future<Object> future;
    {
      std::lock_guard lock(mutex_);
      const auto found = slots_.find(key);
      if (found == slots_.end()) return nullptr;
      ages_.splice(ages_.begin(), ages_, found->second.age);
      future = found->second.value;
    }
    return future.get();
  }

  Object get_or_make(const std::string& key, const std::function<Object()>& make) {
    std::promise<Object> promise;
    std::shared_future<Object> future;
    {
      std::lock_guard lock(mutex_);
      if (const auto found = slots_.find(key); found != slots_.end()) {
        ages_.splice(ages_.begin(), ages_, found->second.age);
        future = found->second.value;
      } else {
        ages_.push_front(key);
        slots_.emplace(key, Slot{promise.get_future().share(), ages_.begin()});
        while (slots_.size() > capacity_) {
          slots_.erase(ages_.back());
          ages_.pop_back();
        }
      }
    }
    if (future.valid()) return future.get();
    try {
      Object object = make();
      promise.set_value(object);
      return object;
    } catch (...) {
      promise.set_exception(std::current_exception());
      std::lock_guard lock(mutex_);
      if (const auto found = slots_.find(key); found != slots_.end()) {
        ages_.erase(found->second.age);
        slots_.erase(found);
      }
      throw;
    }
  }

 private:
  struct Slot {
    std::shared_future<Object> value;
    std::list<std::string>::iterator age;
  };
  const std::size_t capacity_;
  std::mutex mutex_;
  std::map<std::string, Slot> slots_;
  std::list<std::string> ages_;  // most recently used first
};

// A CT dataset loaded once: its entries, its Volume, and the key of its content.
struct LoadedDataset {
  EntryDataset dataset;
  Volume volume;
  std::string key;  ///< sha256 over the dataset's entries' paths and sha256s
};

// Two datasets in memory (a 1000 mm dataset of 512 x 512 slices is 500 MiB).
ObjectCache<LoadedDataset>& datasets() {
  static ObjectCache<LoadedDataset> cache(2);
  return cache;
}

// Overlay meshes by content (a full-resolution bone is some MiB).
ObjectCache<TriMesh>& overlay_meshes() {
  static ObjectCache<TriMesh> cache(32);
  return cache;
}

// Reads the entry's file with `read` (a reader taking a path), its bytes
// taken through the site (inside ROOT only, as indexed).
template <class Read>
auto read_entry(Site& site, const CatalogEntry& entry, Read read) {
  const auto file = site.file_bytes(entry);
  if (!file) throw InputError("entry " + std::to_string(entry.id) + " (" + entry.path + "): its file is missing");
  const std::filesystem::path path = site.root() / entry.path;
  const InputBytesScope scope(path, file->bytes);
  return read(path);
}

// A cached preview as the response's body, revalidated by its key's hash.
Response preview_response(PreviewCache::Bytes bytes, const std::string& content_type, const std::string& key) {
  Response response;
  response.content_type = content_type;
  response.owner = bytes;
  response.view = *bytes;
  response.etag = sha256_hex(key);
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

// The dataset of CT entry `entry`, loaded (or found loaded).
std::shared_ptr<const LoadedDataset> loaded_dataset(Site& site, const CatalogEntry& entry) {
  EntryDataset dataset = entry_dataset(site.catalog(), entry);
  std::string identity = site.root().string();
  for (const CatalogEntry& slice : dataset.slices) identity += '\n' + slice.path + ' ' + slice.sha256;
  const std::string key = sha256_hex(identity);
  return datasets().get_or_make(key, [&] {
    auto loaded = std::make_shared<LoadedDataset>();
    std::vector<std::string> problems;
    loaded->volume = load_entry_dataset(site.root(), dataset, problems);
    loaded->dataset = std::move(dataset);
    loaded->key = key;
    return std::shared_ptr<const LoadedDataset>(std::move(loaded));
  });
}

// The dataset of a CT entry, found without a catalog query when an entry
// of it was asked about before and it is still loaded (every slice request
// comes here).
std::shared_ptr<const LoadedDataset> dataset_of(Site& site, const CatalogEntry& entry) {
  static std::mutex mutex;
  static std::map<std::string, std::string> dataset_key;  // root, entry path and sha256 -> LoadedDataset::key
  const std::string entry_key = site.root().string() + '\n' + entry.path + ' ' + entry.sha256;
  std::string known;
  {
    std::lock_guard lock(mutex);
    if (const auto found = dataset_key.find(entry_key); found != dataset_key.end()) known = found->second;
  }
  if (!known.empty()) {
    if (auto loaded = datasets().find(known)) return loaded;
  }
  auto loaded = loaded_dataset(site, entry);
  std::lock_guard lock(mutex);
  dataset_key[entry_key] = loaded->key;
  return loaded;
}

double number_parameter(const std::string& name, const std::string& value) {
  double number = 0;
  if (!parse_number(value, number) || !std::isfinite(number)) {
    throw InputError("?" + name + "=" + value + ": expected a number (mm)");
  }
  return number;
}

// The CT entry of the captures, or the response saying why there is none.
std::variant<CatalogEntry, Response> ct_entry(Site& site, const Captures& captures) {
  auto entry = site.entry(captures[0]);
  if (!entry) return not_found("entry " + captures[0]);
  if (entry->kind != "ct") return error_response(404, "entry " + captures[0] + " is a " + entry->kind + " entry, not CT");
  return *entry;
}

}  // namespace

Response api_entry_preview_glb(Site& site, const Request& request, const Captures& captures) {
  const auto found = site.entry(captures[0]);
  if (!found) return not_found("entry " + captures[0]);
  const CatalogEntry& entry = *found;
  const std::string name = entry.path.substr(entry.path.find_last_of('/') + 1);
  if (entry.kind == "mesh") {
    if (request.parameter("color")) throw InputError("?color=: only FE meshes are coloured (by E or material)");
    const std::string key = entry.sha256 + "/preview.glb";
    auto bytes = site.previews().get_or_make(key, [&] {
      MeshGlbOptions options;
      options.name = name;
      return mesh_glb(read_entry(site, entry, [](const std::filesystem::path& p) { return read_mesh(p); }), options);
    });
    return preview_response(bytes, "model/gltf-binary", key);
  }
  if (entry.kind == "fe") {
    // By E where the mesh has materials (the catalog's figures say), else by material (one bone colour).
    const bool has_materials = entry.figures.value("materials", 0) > 0;
    const std::string colour = request.parameter("color").value_or(has_materials ? "E" : "material");
    if (colour != "E" && colour != "material") {
      throw InputError("?color=" + colour + ": expected E or material");
    }
    const std::string key = entry.sha256 + "/preview.glb?color=" + colour;
    auto bytes = site.previews().get_or_make(key, [&] {
      FePreviewOptions options;
      options.colouring = colour == "E" ? FeColouring::modulus : FeColouring::material;
      options.name = name;
      return fe_preview_glb(read_entry(site, entry, [](const std::filesystem::path& p) { return read_fe_mesh(p); }),
                            options);
    });
    return preview_response(bytes, "model/gltf-binary", key);
  }
  return error_response(404, "entry " + captures[0] + " is a " + entry.kind + " entry: no 3D preview (mesh and fe have one)");
}

Response api_ct_slice_png(Site& site, const Request& request, const Captures& captures) {
  auto found = ct_entry(site, captures);
  if (auto* refused = std::get_if<Response>(&found)) return *refused;
  const CatalogEntry& entry = std::get<CatalogEntry>(found);
  for (const auto& [key, value] : request.query) {
    if (key != "plane" && key != "at" && key != "window" && key != "overlay") {
      throw InputError("?" + key + "=: unknown parameter; expected plane, at, window or overlay");
    }
  }
  SlicePreviewOptions options;
  const std::string plane = request.parameter("plane").value_or("axial");
  options.plane = parse_plane_kind(plane);
  if (const auto at = request.parameter("at"); at && !at->empty()) options.at = number_parameter("at", *at);
  const std::string window = request.parameter("window").value_or("bone");
  options.window = parse_window(window);

  // The overlay: a mesh entry, in this dataset's CT frame (dataset.json lists them).
  std::shared_ptr<const CatalogEntry> overlay;
  if (const auto id = request.parameter("overlay"); id && !id->empty()) {
    overlay = site.entry(*id);
    if (!overlay) return not_found("overlay entry " + *id);
    if (overlay->kind != "mesh") throw InputError("?overlay=" + *id + ": entry " + *id + " is not a mesh");
  }

  const auto loaded = dataset_of(site, entry);
  const std::string at_text = options.at ? format_shortest(*options.at) : "centre";
  const std::string key = loaded->key + "/slice.png?plane=" + std::to_string(static_cast<int>(options.plane)) +
                          "&at=" + at_text + "&window=" + format_shortest(options.window.centre) + "," +
                          format_shortest(options.window.width) + "&overlay=" + (overlay ? overlay->sha256 : "");
  auto bytes = site.previews().get_or_make(key, [&] {
    std::vector<SliceOverlayMesh> overlays;
    std::shared_ptr<const TriMesh> mesh;
    if (overlay) {
      mesh = overlay_meshes().get_or_make(overlay->sha256, [&] {
        return std::make_shared<const TriMesh>(
            read_entry(site, *overlay, [](const std::filesystem::path& p) { return read_mesh(p); }));
      });
      overlays.push_back({overlay->path.substr(overlay->path.find_last_of('/') + 1), mesh.get()});
    }
    return slice_preview_png(loaded->volume, options, overlays);
  });
  return preview_response(bytes, "image/png", key);
}

Response api_ct_dataset_json(Site& site, const Request&, const Captures& captures) {
  auto found = ct_entry(site, captures);
  if (auto* refused = std::get_if<Response>(&found)) return *refused;
  const CatalogEntry& entry = std::get<CatalogEntry>(found);
  const auto loaded = dataset_of(site, entry);
  nlohmann::json description = entry_dataset_json(loaded->dataset, loaded->volume);
  description["id"] = entry.id;  // the entry asked about (the dataset may have been loaded through another)
  Response response = json_response(description.dump());
  response.etag = sha256_hex(response.body);
  return response;
}

}  // namespace vakhum::server
