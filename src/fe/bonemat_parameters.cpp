// BONEMAT parameter files: py_bonemat_abaqus's `key = value` file (Pegg &
// Gill 2016, J Biomech 49:3116, its example_parameters.txt) and our JSON.
#include "vakhum/fe/bonemat_parameters.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

const char* const known_keys[] = {
    "integration", "gapValue", "groupingDensity", "intSteps", "rhoQCTa",  "rhoQCTb",  "calibrationCorrect",
    "numCTparam",  "rhoThresh1", "rhoThresh2",    "rhoAsha1", "rhoAsha2", "rhoAsha3", "rhoAshb1",
    "rhoAshb2",    "rhoAshb3",   "numEparam",     "Ethresh1", "Ethresh2", "Ea1",      "Ea2",
    "Ea3",         "Eb1",        "Eb2",           "Eb3",      "Ec1",      "Ec2",      "Ec3",
    "minVal",      "poisson",    "ignore"};

// The `key = value` lines of a parameter file, each with its line number.
class ParameterLines {
 public:
  ParameterLines(const std::string& text, std::string file) : file_(std::move(file)) {
    std::size_t begin = 0, line = 0;
    while (begin < text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) end = text.size();
      ++line;
      std::string_view content = std::string_view(text).substr(begin, end - begin);
      begin = end + 1;
      content = content.substr(0, content.find('#'));
      content = trim(content);  // also drops a '\r'
      if (content.empty()) continue;
      const std::size_t equals = content.find('=');
      if (equals == std::string_view::npos) {
        throw ParseError(file_, line, "expected `key = value`, found '" + std::string(content) + "'");
      }
      const std::string key(trim(content.substr(0, equals)));
      const std::string value(trim(content.substr(equals + 1)));
      if (std::find(std::begin(known_keys), std::end(known_keys), key) == std::end(known_keys)) {
        throw ParseError(file_, line, "unknown key '" + key + "' (expected a py_bonemat_abaqus parameter: " +
                                          "integration, gapValue, groupingDensity, intSteps, rhoQCTa, ...)");
      }
      if (value.empty()) throw ParseError(file_, line, key + ": expected a value after '='");
      const auto [found, inserted] = entries_.try_emplace(key, Entry{value, line});
      if (!inserted) {
        throw ParseError(file_, line, key + ": already set on line " + std::to_string(found->second.line));
      }
    }
  }

  bool has(const std::string& key) const { return entries_.count(key) > 0; }
  std::size_t line(const std::string& key) const { return has(key) ? entries_.at(key).line : 0; }

  // Sets `value` from `key` if present.
  void number(const std::string& key, double& value) const {
    if (!has(key)) return;
    const Entry& entry = entries_.at(key);
    if (!parse_number(entry.value, value) || !std::isfinite(value)) {
      throw ParseError(file_, entry.line, key + ": expected a number, found '" + entry.value + "'");
    }
  }
  // Like number(), but the key must be there (`why` names what needs it).
  void required_number(const std::string& key, double& value, const std::string& why, std::size_t why_line) const {
    if (!has(key)) throw ParseError(file_, why_line, why + " needs " + key);
    number(key, value);
  }
  // The index in `words` (compared without case) of the value of `key`, or nullopt if absent.
  std::optional<std::size_t> word(const std::string& key, const std::vector<std::string>& words) const {
    if (!has(key)) return std::nullopt;
    const Entry& entry = entries_.at(key);
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (ascii_lower(entry.value) == ascii_lower(words[i])) return i;
    }
    std::string list;
    for (const auto& w : words) list += (list.empty() ? "" : " or ") + w;
    throw ParseError(file_, entry.line, key + ": expected " + list + ", found '" + entry.value + "'");
  }
  const std::string& value(const std::string& key) const { return entries_.at(key).value; }
  const std::string& file() const { return file_; }

 private:
  struct Entry {
    std::string value;
    std::size_t line = 0;
  };
  std::string file_;
  std::map<std::string, Entry> entries_;
};

// numCTparam / numEparam: "single" or "triple", 1 or 3 intervals.
std::size_t interval_count(const ParameterLines& lines, const std::string& key) {
  const auto choice = lines.word(key, {"single", "triple"});
  return choice && *choice == 1 ? 3 : 1;
}

}  // namespace

BonematParameterFile parse_bonemat_parameters(const std::string& text, const std::string& file) {
  const ParameterLines lines(text, file);
  BonematParameterFile result;
  BonematOptions& o = result.options;

  if (const auto method = lines.word("integration", {"None", "HU", "E"})) {
    o.method = *method == 0 ? BonematMethod::v1_hu_average
               : *method == 1 ? BonematMethod::v2_hu_integration
                              : BonematMethod::v3_modulus_integration;
  }
  lines.number("gapValue", o.gap);
  if (o.gap < 0) throw ParseError(file, lines.line("gapValue"), "gapValue: expected a gap >= 0 MPa");
  if (const auto grouping = lines.word("groupingDensity", {"mean", "max"})) {
    o.grouping = *grouping == 0 ? GroupDensity::mean : GroupDensity::max;
  }
  if (lines.has("intSteps")) {
    double steps = 0;
    lines.number("intSteps", steps);
    if (steps < 1 || steps > 100 || steps != std::floor(steps)) {
      throw ParseError(file, lines.line("intSteps"),
                       "intSteps: expected an integer from 1 to 100, found '" + lines.value("intSteps") + "'");
    }
    o.steps = static_cast<std::size_t>(steps);
  }
  lines.number("poisson", o.poisson_ratio);
  if (!(o.poisson_ratio > -1 && o.poisson_ratio < 0.5)) {
    throw ParseError(file, lines.line("poisson"), "poisson: expected a Poisson's ratio in (-1, 0.5)");
  }
  BoneDensityRelations& r = o.relations;
  lines.number("minVal", o.min_modulus);
  if (!(o.min_modulus > 0)) throw ParseError(file, lines.line("minVal"), "minVal: expected a modulus > 0 MPa");

  // Calibration: both coefficients or neither.
  if (lines.has("rhoQCTa") || lines.has("rhoQCTb")) {
    const std::size_t at = std::max(lines.line("rhoQCTa"), lines.line("rhoQCTb"));
    lines.required_number("rhoQCTa", r.calibration.a, "the calibration rhoQCT = a + b HU", at);
    lines.required_number("rhoQCTb", r.calibration.b, "the calibration rhoQCT = a + b HU", at);
  }

  // Ash correction: only when calibrationCorrect = True.
  if (const auto correct = lines.word("calibrationCorrect", {"False", "True"}); correct && *correct == 1) {
    const std::size_t at = lines.line("calibrationCorrect");
    if (!lines.has("numCTparam")) throw ParseError(file, at, "calibrationCorrect = True needs numCTparam");
    r.ash_correction = true;
    auto& c = r.correction;
    c.intervals = interval_count(lines, "numCTparam");
    const std::string why = "numCTparam = " + lines.value("numCTparam");
    const std::size_t why_line = lines.line("numCTparam");
    for (std::size_t i = 0; i < c.intervals; ++i) {
      const std::string n = std::to_string(i + 1);
      lines.required_number("rhoAsha" + n, c.relations[i].a, why, why_line);
      lines.required_number("rhoAshb" + n, c.relations[i].b, why, why_line);
    }
    if (c.intervals == 3) {
      lines.required_number("rhoThresh1", c.threshold1, why, why_line);
      lines.required_number("rhoThresh2", c.threshold2, why, why_line);
      if (c.threshold1 > c.threshold2) {
        throw ParseError(file, lines.line("rhoThresh2"), "rhoThresh2: expected rhoThresh1 <= rhoThresh2");
      }
    }
  }

  // Elasticity: the file's set replaces the default when it names any of it.
  const bool elasticity_given = lines.has("numEparam") || lines.has("Ea1") || lines.has("Eb1") || lines.has("Ec1");
  if (elasticity_given) {
    auto& e = r.elasticity;
    e.intervals = interval_count(lines, "numEparam");
    const std::string why = lines.has("numEparam") ? "numEparam = " + lines.value("numEparam") : "E = a + b rho^c";
    const std::size_t why_line = lines.has("numEparam")
                                     ? lines.line("numEparam")
                                     : std::max({lines.line("Ea1"), lines.line("Eb1"), lines.line("Ec1")});
    for (std::size_t i = 0; i < e.intervals; ++i) {
      const std::string n = std::to_string(i + 1);
      lines.required_number("Ea" + n, e.relations[i].a, why, why_line);
      lines.required_number("Eb" + n, e.relations[i].b, why, why_line);
      lines.required_number("Ec" + n, e.relations[i].c, why, why_line);
    }
    if (e.intervals == 3) {
      lines.required_number("Ethresh1", e.threshold1, why, why_line);
      lines.required_number("Ethresh2", e.threshold2, why, why_line);
      if (e.threshold1 > e.threshold2) {
        throw ParseError(file, lines.line("Ethresh2"), "Ethresh2: expected Ethresh1 <= Ethresh2");
      }
    }
  }

  if (lines.has("ignore")) {
    const std::string& names = lines.value("ignore");
    std::size_t begin = 0;
    while (begin <= names.size()) {
      const std::size_t end = std::min(names.find(';', begin), names.size());
      const std::string_view name = trim(std::string_view(names).substr(begin, end - begin));
      if (!name.empty()) result.ignored_parts.emplace_back(name);
      begin = end + 1;
    }
  }
  return result;
}

namespace {

// Reads our JSON; `where` is the member path for messages ("elasticity.relations[1]").
class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ParseError(file_, 0, where + ": " + what);
  }
  void only(const nlohmann::json& object, const std::string& where, std::initializer_list<const char*> keys) const {
    if (!object.is_object()) fail(where, "expected an object");
    for (const auto& item : object.items()) {
      if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return item.key() == k; }) == keys.end()) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(where.empty() ? item.key() : where + "." + item.key(), "unknown member (expected one of " + list + ")");
      }
    }
  }
  void number(const nlohmann::json& object, const char* key, const std::string& where, double& value) const {
    if (!object.contains(key)) return;
    const auto& v = object.at(key);
    if (!v.is_number()) fail(where + key, "expected a number, found " + v.dump());
    value = v.get<double>();
    if (!std::isfinite(value)) fail(where + key, "expected a finite number");
  }
  std::string word(const nlohmann::json& object, const char* key, std::initializer_list<const char*> words) const {
    const auto& v = object.at(key);
    if (v.is_string()) {
      for (const char* w : words) {
        if (v.get<std::string>() == w) return w;
      }
    }
    std::string list;
    for (const char* w : words) list += (list.empty() ? "\"" : "\" or \"") + std::string(w);
    fail(key, "expected " + list + "\", found " + v.dump());
  }
  // The "thresholds" and "relations" of an interval set.
  template <typename Relation>
  void intervals(const nlohmann::json& object, const std::string& where, IntervalRelations<Relation>& set) const {
    only(object, where, {"thresholds", "relations"});
    if (!object.contains("relations") || !object.at("relations").is_array() ||
        (object.at("relations").size() != 1 && object.at("relations").size() != 3)) {
      fail(where + ".relations", "expected an array of 1 or 3 relations");
    }
    const auto& relations = object.at("relations");
    set.intervals = relations.size();
    for (std::size_t i = 0; i < set.intervals; ++i) {
      const std::string at = where + ".relations[" + std::to_string(i) + "]";
      if constexpr (std::is_same_v<Relation, PowerRelation>) {
        only(relations[i], at, {"a", "b", "c"});
        set.relations[i] = PowerRelation{0, 1, 1};
        number(relations[i], "c", at + ".", set.relations[i].c);
      } else {
        only(relations[i], at, {"a", "b"});
        set.relations[i] = LinearRelation{0, 1};
      }
      number(relations[i], "a", at + ".", set.relations[i].a);
      number(relations[i], "b", at + ".", set.relations[i].b);
    }
    const bool has_thresholds = object.contains("thresholds");
    if (set.intervals == 3) {
      const auto& t = has_thresholds ? object.at("thresholds") : nlohmann::json();
      if (!t.is_array() || t.size() != 2 || !t[0].is_number() || !t[1].is_number() ||
          t[0].get<double>() > t[1].get<double>()) {
        fail(where + ".thresholds", "three relations need two ascending thresholds [t1, t2]");
      }
      set.threshold1 = t[0].get<double>();
      set.threshold2 = t[1].get<double>();
    } else if (has_thresholds) {
      fail(where + ".thresholds", "one relation takes no thresholds");
    }
  }

 private:
  std::string file_;
};

}  // namespace

BonematOptions parse_bonemat_json(const std::string& text, const std::string& file) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    const std::size_t byte = std::min<std::size_t>(error.byte, text.size());
    const auto line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(byte), '\n'));
    throw ParseError(file, line + 1, "not valid JSON: " + std::string(error.what()));
  }
  const JsonReader reader(file);
  reader.only(root, "", {"method", "steps", "gap", "grouping", "max_materials", "poisson", "min_modulus",
                         "calibration", "ash_correction", "elasticity"});
  BonematOptions o;
  if (root.contains("method")) {
    const std::string m = reader.word(root, "method", {"v1", "v2", "v3"});
    o.method = m == "v1" ? BonematMethod::v1_hu_average
               : m == "v2" ? BonematMethod::v2_hu_integration
                           : BonematMethod::v3_modulus_integration;
  }
  if (root.contains("grouping")) {
    o.grouping = reader.word(root, "grouping", {"mean", "max"}) == "max" ? GroupDensity::max : GroupDensity::mean;
  }
  const auto count = [&](const char* key, std::size_t low, std::size_t& value) {
    if (!root.contains(key)) return;
    const auto& v = root.at(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < static_cast<std::int64_t>(low)) {
      reader.fail(key, "expected an integer >= " + std::to_string(low) + ", found " + v.dump());
    }
    value = v.get<std::size_t>();
  };
  count("steps", 1, o.steps);
  count("max_materials", 0, o.max_materials);
  reader.number(root, "gap", "", o.gap);
  if (o.gap < 0) reader.fail("gap", "expected a gap >= 0 MPa");
  reader.number(root, "poisson", "", o.poisson_ratio);
  if (!(o.poisson_ratio > -1 && o.poisson_ratio < 0.5)) reader.fail("poisson", "expected a value in (-1, 0.5)");
  reader.number(root, "min_modulus", "", o.min_modulus);
  if (!(o.min_modulus > 0)) reader.fail("min_modulus", "expected a modulus > 0 MPa");
  if (root.contains("calibration")) {
    const auto& c = root.at("calibration");
    reader.only(c, "calibration", {"a", "b"});
    reader.number(c, "a", "calibration.", o.relations.calibration.a);
    reader.number(c, "b", "calibration.", o.relations.calibration.b);
  }
  if (root.contains("ash_correction")) {
    o.relations.ash_correction = true;
    reader.intervals(root.at("ash_correction"), "ash_correction", o.relations.correction);
  }
  if (root.contains("elasticity")) reader.intervals(root.at("elasticity"), "elasticity", o.relations.elasticity);
  return o;
}

BonematParameterFile read_bonemat_parameters(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  if (lower_extension(path) == ".json") return {parse_bonemat_json(text, path.string()), {}};
  return parse_bonemat_parameters(text, path.string());
}

}  // namespace vakhum
