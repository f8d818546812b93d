// The previews of trials, landmarks and the skeleton (docs/api.md): each
// one a library call (database/trial_preview.h, landmarks_preview.h,
// skeleton_preview.h; docs/trial-previews.md), cached by the sha256 of
// every file it reads and its parameters.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>

#include "vakhum/database/landmarks_preview.h"
#include "vakhum/database/skeleton_preview.h"
#include "vakhum/database/trial_preview.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/server/routes.h"
#include "vakhum/skeleton/registration_table.h"

namespace vakhum::server {
namespace {

// Refuses a parameter the call does not take (a typo would be ignored).
void check_parameters(const Request& request, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : request.query) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string expected;
    for (std::string_view k : known) expected += (expected.empty() ? "" : ", ") + std::string(k);
    throw InputError("?" + key + "=: unknown parameter; expected " + (expected.empty() ? "none" : expected));
  }
}

bool flag_parameter(const Request& request, const std::string& name) {
  const std::optional<std::string> value = request.parameter(name);
  if (!value || value->empty() || *value == "0" || *value == "false") return false;
  if (*value == "1" || *value == "true") return true;
  throw InputError("?" + name + "=" + *value + ": expected 0 or 1");
}

// ?smooth=HZ: a cut-off >= 0 (0 or absent: the kinematics as they are).
double smooth_parameter(const Request& request) {
  const std::optional<std::string> value = request.parameter("smooth");
  if (!value || value->empty()) return 0.0;
  double hz = 0.0;
  const auto [end, ec] = std::from_chars(value->data(), value->data() + value->size(), hz);
  if (ec != std::errc() || end != value->data() + value->size() || !std::isfinite(hz) || hz < 0.0) {
    throw InputError("?smooth=" + *value + ": expected a cut-off frequency in Hz, such as 6 (0: no smoothing)");
  }
  return hz;
}

// The entry `id` if it is of `kind`.
std::shared_ptr<const CatalogEntry> entry_of_kind(Site& site, const std::string& id, const std::string& kind) {
  auto entry = site.entry(id);
  return entry && entry->kind == kind ? entry : nullptr;
}

// The cache key of a preview: what it is, the sha256 of every entry it
// reads, and its parameters in one spelling.
std::string preview_key(const std::string& preview, const std::vector<const CatalogEntry*>& inputs,
                        const std::string& parameters) {
  std::string shas;
  for (const CatalogEntry* e : inputs) shas += e->sha256;
  return preview + " " + (inputs.size() == 1 ? shas : sha256_hex(shas)) + " " + parameters;
}

// The cached bytes as a response that clients revalidate by its key.
Response preview_response(Site& site, const std::string& key, const std::string& content_type,
                          const std::function<std::string()>& make) {
  const PreviewCache::Bytes bytes = site.previews().get_or_make(key, make);
  Response response;
  response.content_type = content_type;
  response.owner = bytes;
  response.view = *bytes;
  response.etag = sha256_hex(key);
  response.compressible = is_compressible_type(content_type);
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

// What a preview's inputs lack is a 404 with the library's message.
template <class Find>
auto inputs_or_404(Find find, std::optional<Response>& missing) -> decltype(find()) {
  try {
    return find();
  } catch (const InputError& e) {
    missing = error_response(404, e.what());
    return {};
  }
}

}  // namespace

Response api_pgd_animation(Site& site, const Request& request, const Captures& captures) {
  check_parameters(request, {"bones", "smooth"});
  const bool bones = flag_parameter(request, "bones");
  const double smooth_hz = smooth_parameter(request);
  const auto trial = entry_of_kind(site, captures[0], "pgd");
  if (!trial) return not_found("PGD entry " + captures[0]);
  std::optional<Response> missing;
  const TrialPreviewInputs inputs =
      inputs_or_404([&] { return trial_preview_inputs(site.catalog(), site.root(), *trial, bones); }, missing);
  if (missing) return *missing;
  std::vector<const CatalogEntry*> read = {&inputs.trial};
  if (inputs.registration) read.push_back(&*inputs.registration);
  for (const CatalogEntry& b : inputs.bones) read.push_back(&b);
  const std::string key = preview_key("animation.glb", read,
                                      "bones=" + std::string(bones ? "1" : "0") + " smooth=" + format_shortest(smooth_hz));
  return preview_response(site, key, "model/gltf-binary",
                          [&] { return trial_animation_glb(site.root(), inputs, smooth_hz); });
}

Response api_pgd_angles(Site& site, const Request& request, const Captures& captures) {
  check_parameters(request, {});
  const auto trial = entry_of_kind(site, captures[0], "pgd");
  if (!trial) return not_found("PGD entry " + captures[0]);
  return preview_response(site, preview_key("angles.json", {trial.get()}, ""), "application/json",
                          [&] { return trial_angles_json(site.root(), *trial) + "\n"; });
}

Response api_entry_landmarks(Site& site, const Request& request, const Captures& captures) {
  check_parameters(request, {});
  const auto entry = entry_of_kind(site, captures[0], "landmarks");
  if (!entry) return not_found("landmarks entry " + captures[0]);
  const LandmarksPreviewInputs inputs = landmarks_preview_inputs(site.catalog(), *entry);
  std::vector<const CatalogEntry*> read = {&inputs.landmarks};  // and the meshes it lists
  for (const CatalogEntry& m : inputs.meshes) read.push_back(&m);
  return preview_response(site, preview_key("landmarks.json", read, ""), "application/json",
                          [&] { return landmarks_preview_json(site.root(), inputs) + "\n"; });
}

Response api_subject_skeleton(Site& site, const Request& request, const Captures& captures) {
  check_parameters(request, {"resolution"});
  const std::string resolution = request.parameter("resolution").value_or("");
  std::vector<std::string> order = {"small", "medium", "full"};
  if (!resolution.empty()) {
    if (std::find(order.begin(), order.end(), resolution) == order.end()) {
      throw InputError("?resolution=" + resolution + ": expected small, medium or full");
    }
    std::erase(order, resolution);
    order.insert(order.begin(), resolution);
  }
  const std::string subject = subject_key(captures[0]);
  if (!site.catalog().subjects().contains(subject)) return not_found("subject " + captures[0]);
  std::optional<Response> missing;
  const SkeletonPreviewInputs inputs =
      inputs_or_404([&] { return skeleton_preview_inputs(site.catalog(), subject, order); }, missing);
  if (missing) return *missing;
  std::vector<const CatalogEntry*> read;
  if (inputs.alignment) read.push_back(&*inputs.alignment);
  for (const CatalogEntry& b : inputs.bones) read.push_back(&b);
  return preview_response(site, preview_key("skeleton.glb", read, "resolution=" + order.front()), "model/gltf-binary",
                          [&] { return skeleton_glb(site.root(), inputs); });
}

}  // namespace vakhum::server
