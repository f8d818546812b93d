// What the previews of a subject read (database/subject_inputs.h).
#include "vakhum/database/subject_inputs.h"

#include <algorithm>
#include <map>

#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/registration_table.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;

// The catalog's entries of one kind, of `subject` when given, without problem.
std::vector<CatalogEntry> usable_entries(const Catalog& catalog, std::string_view kind,
                                         std::optional<std::string_view> subject) {
  EntryFilter filter;
  filter.kind = std::string(kind);
  if (subject) filter.subject = std::string(*subject);
  std::vector<CatalogEntry> entries = catalog.entries(normalised_filter(filter));
  std::erase_if(entries, [](const CatalogEntry& e) { return !e.problem.empty(); });
  return entries;
}

// Where `value` stands in `order`; past the end when absent.
std::size_t rank(const std::vector<std::string>& order, const std::optional<std::string>& value) {
  if (!value) return order.size();
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), *value) - order.begin());
}

}  // namespace

fs::path entry_input(const fs::path& root, const CatalogEntry& entry) { return root / entry.path; }

std::optional<std::string> trial_morphology(const CatalogEntry& trial) {
  return trial.facts.registered_to ? trial.facts.registered_to : trial.facts.subject;
}

std::optional<BoneIdentity> entry_bone(const CatalogEntry& mesh) {
  if (!mesh.facts.bone) return std::nullopt;
  BoneIdentity bone{*mesh.facts.bone, BodySide::none};
  if (mesh.facts.side) bone.side = *mesh.facts.side == "right" ? BodySide::right : BodySide::left;
  try {
    table3_segment_of(bone);  // a sided bone without its side has no Table 3 segment
  } catch (const InputError&) {
    return std::nullopt;
  }
  return bone;
}

std::vector<CatalogEntry> subject_bone_meshes(const Catalog& catalog, std::string_view subject,
                                              const std::vector<std::string>& resolutions) {
  static const std::vector<std::string> formats = {"stl", "ply", "obj", "surf", "vrml"};
  std::map<std::string, CatalogEntry> chosen;  // by model
  for (CatalogEntry& e : usable_entries(catalog, "mesh", subject)) {
    if (!entry_bone(e)) continue;
    std::string model = *e.facts.bone + "|" + e.facts.table2_bone.value_or("") + "|" + e.facts.side.value_or("");
    for (const std::string& word : e.facts.unknown_words) model += "|" + word;
    const auto better = [&](const CatalogEntry& a, const CatalogEntry& b) {
      const auto key = [&](const CatalogEntry& x) {
        return std::pair{rank(resolutions, x.facts.resolution), rank(formats, std::optional<std::string>(x.format))};
      };
      return key(a) < key(b);
    };
    const auto it = chosen.find(model);
    if (it == chosen.end()) {
      chosen.emplace(model, std::move(e));
    } else if (better(e, it->second)) {
      it->second = std::move(e);
    }
  }
  std::vector<CatalogEntry> meshes;
  for (auto& [model, entry] : chosen) meshes.push_back(std::move(entry));
  std::sort(meshes.begin(), meshes.end(), [](const CatalogEntry& a, const CatalogEntry& b) { return a.path < b.path; });
  return meshes;
}

std::optional<CatalogEntry> subject_registration(const Catalog& catalog, const fs::path& root,
                                                 std::string_view subject) {
  const std::string key = subject_key(subject);
  std::vector<CatalogEntry> candidates = usable_entries(catalog, "registration", subject);
  for (CatalogEntry& e : usable_entries(catalog, "registration", std::nullopt)) {
    if (e.facts.subject != std::optional<std::string>(key)) candidates.push_back(std::move(e));
  }
  for (CatalogEntry& e : candidates) {
    try {
      const std::vector<std::string> subjects = table_subjects(read_registration_table(entry_input(root, e)));
      if (std::find(subjects.begin(), subjects.end(), key) != subjects.end()) return std::move(e);
    } catch (const std::exception&) {
      // A table that no longer reads is not the one.
    }
  }
  return std::nullopt;
}

std::optional<CatalogEntry> subject_alignment(const Catalog& catalog, std::string_view subject) {
  std::vector<CatalogEntry> entries = usable_entries(catalog, "alignment", subject);
  if (entries.empty()) return std::nullopt;
  return std::move(entries.front());
}

}  // namespace vakhum
