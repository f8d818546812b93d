// The catalog's interface and what its two backends share (see catalog.h,
// catalog_rows.h): the location's backend, entry JSON, filters.
#include "vakhum/database/catalog.h"

#include <cctype>

#include "catalog_rows.h"
#include "postgres_module.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/bone_names.h"

namespace vakhum {
namespace catalog_rows {

nlohmann::json facts_json(const NameFacts& f) {
  nlohmann::json out = nlohmann::json::object();
  const auto put = [&](const char* key, const auto& value) {
    if (value) out[key] = *value;
  };
  put("section", f.section), put("subject", f.subject), put("registered_to", f.registered_to);
  put("task", f.task), put("direction", f.direction), put("trial", f.trial), put("bone", f.bone);
  put("table2_bone", f.table2_bone), put("side", f.side), put("resolution", f.resolution), put("level", f.level);
  put("dataset", f.dataset), put("sequence", f.sequence), put("smoothed", f.smoothed);
  put("simulation", f.simulation), put("role", f.role), put("document", f.document);
  if (!f.unknown_words.empty()) out["unknown_words"] = f.unknown_words;
  return out;
}

NameFacts facts_from_json(const nlohmann::json& in) {
  NameFacts f;
  const auto get = [&](const char* key, auto& value) {
    if (in.contains(key)) value = in[key].get<typename std::decay_t<decltype(value)>::value_type>();
  };
  get("section", f.section), get("subject", f.subject), get("registered_to", f.registered_to);
  get("task", f.task), get("direction", f.direction), get("trial", f.trial), get("bone", f.bone);
  get("table2_bone", f.table2_bone), get("side", f.side), get("resolution", f.resolution), get("level", f.level);
  get("dataset", f.dataset), get("sequence", f.sequence), get("smoothed", f.smoothed);
  get("simulation", f.simulation), get("role", f.role), get("document", f.document);
  if (in.contains("unknown_words")) f.unknown_words = in["unknown_words"].get<std::vector<std::string>>();
  return f;
}

std::string search_words(const CatalogEntry& e) {
  std::string words = e.kind + " " + e.format;
  const nlohmann::json facts = facts_json(e.facts);
  for (const auto& [key, value] : facts.items()) {
    if (value.is_string()) words += " " + value.get<std::string>();
    if (key == "task" && value == "stair_climbing") words += " stair stairs climbing";
    if (key == "task" && value == "sit_to_stand") words += " sit stand";
  }
  return words;
}

const std::vector<Column>& written_columns() {
  static const std::vector<Column> columns = {
      {"path", false},       {"archive", false},    {"section", false},  {"kind", false},
      {"format", false},     {"subject", false},    {"registered_to", false}, {"bone", false},
      {"side", false},       {"resolution", false}, {"level", true},     {"dataset", true},
      {"sequence", true},    {"task", false},       {"direction", false}, {"trial", true},
      {"smoothed", true},    {"simulation", false}, {"role", false},     {"facts", false},
      {"bytes", true},       {"sha256", false},     {"mtime_ns", true},  {"crc", true},
      {"figures", false},    {"problem", false}};
  return columns;
}

namespace {

template <typename T>
Value value_of(const std::optional<T>& value) {
  if (!value) return std::monostate();
  if constexpr (std::is_same_v<T, std::string>) {
    return *value;
  } else {
    return static_cast<std::int64_t>(*value);
  }
}

Value text_or_null(const std::string& text) { return text.empty() ? Value() : Value(text); }

}  // namespace

std::vector<Value> entry_values(const CatalogEntry& e) {
  const NameFacts& f = e.facts;
  return {e.path,
          text_or_null(e.archive),
          value_of(f.section),
          e.kind,
          text_or_null(e.format),
          value_of(f.subject),
          value_of(f.registered_to),
          value_of(f.bone),
          value_of(f.side),
          value_of(f.resolution),
          value_of(f.level),
          value_of(f.dataset),
          value_of(f.sequence),
          value_of(f.task),
          value_of(f.direction),
          value_of(f.trial),
          value_of(f.smoothed),
          value_of(f.simulation),
          value_of(f.role),
          facts_json(f).dump(),
          static_cast<std::int64_t>(e.bytes),
          e.sha256,
          e.mtime_ns,
          static_cast<std::int64_t>(e.crc),
          e.figures.dump(),
          e.problem};
}

std::vector<Condition> filter_conditions(const EntryFilter& filter) {
  const std::vector<Condition> all = {
      {"section", value_of(filter.section)},       {"subject", value_of(filter.subject)},
      {"registered_to", value_of(filter.registered_to)}, {"kind", value_of(filter.kind)},
      {"format", value_of(filter.format)},         {"bone", value_of(filter.bone)},
      {"side", value_of(filter.side)},             {"resolution", value_of(filter.resolution)},
      {"task", value_of(filter.task)},             {"simulation", value_of(filter.simulation)},
      {"level", value_of(filter.level)},           {"dataset", value_of(filter.dataset)},
      {"sequence", value_of(filter.sequence)},     {"smoothed", value_of(filter.smoothed)}};
  std::vector<Condition> out;
  for (const Condition& c : all) {
    if (!std::holds_alternative<std::monostate>(c.value)) out.push_back(c);
  }
  return out;
}

}  // namespace catalog_rows

std::filesystem::path default_catalog_path(const std::filesystem::path& root) {
  return root / ".vakhum" / "catalog.sqlite";
}

bool is_postgres_location(const std::string& location) {
  if (location.starts_with("postgresql://") || location.starts_with("postgres://")) return true;
  // libpq's connection keywords (the PostgreSQL manual, §34.1.2); a file
  // path rarely starts with one of them followed by '='.
  static const char* const keywords[] = {
      "host",     "hostaddr", "port",     "dbname",         "user",    "password", "passfile", "service",
      "options",  "sslmode",  "connect_timeout", "application_name", "target_session_attrs"};
  std::size_t start = 0;
  while (start < location.size() && std::isspace(static_cast<unsigned char>(location[start]))) ++start;
  for (const char* keyword : keywords) {
    const std::string_view k(keyword);
    if (location.compare(start, k.size(), k) != 0) continue;
    std::size_t after = start + k.size();
    while (after < location.size() && std::isspace(static_cast<unsigned char>(location[after]))) ++after;
    if (after < location.size() && location[after] == '=') return true;
  }
  return false;
}

std::unique_ptr<Catalog> open_catalog(const std::string& location, bool read_only) {
  if (is_postgres_location(location)) {
    using catalog_rows::PostgresModule;
    return module_table<PostgresModule>(catalog_rows::postgres_module_file, catalog_rows::postgres_module_entry,
                                        "The PostgreSQL catalog", VAKHUM_VERSION)
        .open_postgres_catalog(location, read_only);
  }
  return catalog_rows::open_sqlite_catalog(location, read_only);
}

nlohmann::json entry_json(const CatalogEntry& e) {
  nlohmann::json out = {{"id", e.id}, {"path", e.path}, {"archive", nullptr}, {"kind", e.kind}, {"format", nullptr}};
  if (!e.archive.empty()) out["archive"] = e.archive;
  if (!e.format.empty()) out["format"] = e.format;
  for (const char* key : {"section", "subject", "registered_to", "bone", "side", "resolution", "level", "dataset",
                          "sequence", "task", "direction", "trial", "smoothed", "simulation", "role"}) {
    out[key] = nullptr;
  }
  const nlohmann::json facts = catalog_rows::facts_json(e.facts);
  for (const auto& [key, value] : facts.items()) out[key] = value;
  out["bytes"] = e.bytes;
  out["sha256"] = e.sha256;
  out["figures"] = e.figures;
  out["problem"] = e.problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(e.problem);
  return out;
}

EntryFilter normalised_filter(EntryFilter filter) {
  const auto fact = [](const std::optional<std::string>& value, auto member, const char* what) {
    if (!value) return value;
    const NameFacts facts = name_facts(*value);
    const auto& found = facts.*member;
    if (!found) throw InputError("--" + std::string(what) + " '" + *value + "' names no " + what);
    return found;
  };
  filter.subject = fact(filter.subject, &NameFacts::subject, "subject");
  filter.registered_to = fact(filter.registered_to, &NameFacts::subject, "subject");
  if (filter.side) {
    const std::string side = ascii_lower(*filter.side);
    if (side == "r" || side == "right") filter.side = "right";
    else if (side == "l" || side == "left") filter.side = "left";
    else throw InputError("--side '" + *filter.side + "': expected right, left, r or l");
  }
  if (filter.bone) {
    const auto bone = find_bone(*filter.bone);
    if (!bone) throw InputError("--bone '" + *filter.bone + "' names no bone (" + accepted_bone_names() + ")");
    // A side in the bone's name ("femur_r", "LeftTibia") filters by it too.
    if (bone->side != BodySide::none) {
      const std::string side = bone->side == BodySide::right ? "right" : "left";
      if (filter.side && *filter.side != side) {
        throw InputError("--bone '" + *filter.bone + "' names the " + side + " side, --side the " + *filter.side);
      }
      filter.side = side;
    }
    filter.bone = bone->bone;
  }
  if (filter.task) {
    const NameFacts facts = name_facts(*filter.task, "pgd");
    if (facts.task) filter.task = facts.task;
  }
  for (std::optional<std::string>* word : {&filter.section, &filter.kind, &filter.format, &filter.resolution,
                                           &filter.simulation}) {
    if (*word) **word = ascii_lower(**word);
  }
  return filter;
}

}  // namespace vakhum
