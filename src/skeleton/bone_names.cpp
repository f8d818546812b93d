// Bone names (guide Table 2) and their Table 3 / PGD segments (§6.4).
#include "vakhum/skeleton/bone_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/registration_table.h"

namespace vakhum {
namespace {

// The segment part of each bone; side: whether the bone has one.
struct BoneWord {
  std::string_view word;
  std::string_view bone;
  std::string_view part;  // pelvis thigh patella shank foot
  bool sided;
};

constexpr std::array<BoneWord, 39> bone_words = {{
    {"iliac", "iliac", "pelvis", true},        {"ilium", "iliac", "pelvis", true},
    {"hip", "iliac", "pelvis", true},          {"pelvis", "pelvis", "pelvis", true},
    {"pelvic", "iliac", "pelvis", true},       {"innominate", "iliac", "pelvis", true},
    {"sacrum", "sacrum", "pelvis", false},     {"coccyx", "coccyx", "pelvis", false},
    {"l4", "L4", "pelvis", false},             {"l5", "L5", "pelvis", false},
    {"femur", "femur", "thigh", true},         {"femoral", "femur", "thigh", true},
    {"fabella", "fabella", "thigh", true},     {"fabela", "fabella", "thigh", true},
    {"patella", "patella", "patella", true},   {"tibia", "tibia", "shank", true},
    {"tibial", "tibia", "shank", true},        {"fibula", "fibula", "shank", true},
    {"talus", "talus", "foot", true},          {"calcaneus", "calcaneus", "foot", true},
    {"calcaneum", "calcaneus", "foot", true},  {"navicular", "navicular", "foot", true},
    {"cuboid", "cuboid", "foot", true},        {"cuneiform", "cuneiform", "foot", true},
    {"cuneiforms", "cuneiform", "foot", true}, {"metatarsal", "metatarsal", "foot", true},
    {"metatarsals", "metatarsal", "foot", true}, {"metatarsus", "metatarsal", "foot", true},
    {"phalanx", "phalanx", "foot", true},      {"phalanges", "phalanx", "foot", true},
    {"phalange", "phalanx", "foot", true},     {"sesamoid", "sesamoid", "foot", true},
    {"trigon", "trigon", "foot", true},        {"trigonum", "trigon", "foot", true},
    {"toe", "phalanx", "foot", true},          {"toes", "phalanx", "foot", true},
    {"ray", "ray", "foot", true},              {"forefoot", "forefoot", "foot", true},
    {"foot", "foot", "foot", true},
}};

BodySide side_word(std::string_view token) {
  if (token == "r" || token == "right" || token == "rt") return BodySide::right;
  if (token == "l" || token == "left" || token == "lt") return BodySide::left;
  return BodySide::none;
}

const BoneWord* find_word(std::string_view token) {
  for (const BoneWord& w : bone_words) {
    if (w.word == token) return &w;
  }
  // "metatarsal1", "cuneiform2": a bone word followed by its number (not l4/l5).
  const std::size_t digits = token.find_first_of("0123456789");
  if (digits != std::string_view::npos && digits > 2 &&
      token.find_first_not_of("0123456789", digits) == std::string_view::npos) {
    return find_word(token.substr(0, digits));
  }
  return nullptr;
}

// "rfemur", "femurr", "lefttibia": a side word glued to a bone word, before
// or after it. A token that is itself a bone word ("tibial") is never split.
const BoneWord* find_glued_side(std::string_view token, BodySide& side) {
  static constexpr std::array<std::string_view, 6> sides = {"right", "left", "rt", "lt", "r", "l"};
  for (const std::string_view s : sides) {
    if (token.size() <= s.size()) continue;
    if (token.starts_with(s)) {
      if (const BoneWord* w = find_word(token.substr(s.size()))) {
        side = side_word(s);
        return w;
      }
    }
    if (token.ends_with(s)) {
      if (const BoneWord* w = find_word(token.substr(0, token.size() - s.size()))) {
        side = side_word(s);
        return w;
      }
    }
  }
  return nullptr;
}

// What the words of a name say: its bone word, its side, and the first
// conflict found (empty when none). Both find_bone and recognise_bone read
// names through this one function.
struct BoneMatch {
  const BoneWord* found = nullptr;
  BodySide side = BodySide::none;
  std::string conflict;  // "both sides named", "bones of two segments (femur, tibia)"
};

BoneMatch match_bone(std::string_view name) {
  BoneMatch m;
  const auto take_side = [&](BodySide s) {
    if (m.side != BodySide::none && m.side != s && m.conflict.empty()) m.conflict = "both sides named";
    m.side = s;
  };
  for (const std::string& token : name_tokens(name)) {
    BodySide glued = BodySide::none;
    const BoneWord* w = nullptr;
    if (const BodySide s = side_word(token); s != BodySide::none) {
      take_side(s);
    } else if ((w = find_word(token)) == nullptr && (w = find_glued_side(token, glued)) != nullptr) {
      take_side(glued);
    }
    if (w == nullptr) continue;
    // "tibia_fibula_r": two bones of one segment is one model of that segment.
    if (m.found != nullptr && m.found->part != w->part && m.conflict.empty()) {
      m.conflict = "bones of two segments (" + std::string(m.found->word) + ", " + std::string(w->word) + ")";
    }
    if (m.found == nullptr) m.found = w;
  }
  return m;
}

const BoneWord& word_of(const BoneIdentity& bone) {
  for (const BoneWord& w : bone_words) {
    if (w.bone == bone.bone) return w;
  }
  throw std::invalid_argument("unknown bone '" + bone.bone + "'");
}

std::string_view part_of(const BoneIdentity& bone) { return word_of(bone).part; }

}  // namespace

std::vector<std::string> name_tokens(std::string_view name) {
  std::vector<std::string> tokens;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) tokens.push_back(std::move(current));
    current.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (std::isupper(c) && !current.empty()) {
      const auto previous = static_cast<unsigned char>(name[i - 1]);
      const bool next_lower = i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      // "rightFemur" | "RFemur" (an acronym followed by a word)
      if (std::islower(previous) || (std::isupper(previous) && next_lower)) flush();
    }
    current += static_cast<char>(std::tolower(c));
  }
  flush();
  return tokens;
}

std::string accepted_bone_names() {
  std::string list;
  for (const BoneWord& w : bone_words) {
    if (!list.empty()) list += ' ';
    list += w.word;
  }
  return list + "; with a side word r/right/rt or l/left/lt for every bone but sacrum, coccyx, L4, L5";
}

std::optional<BoneIdentity> find_bone(std::string_view name) {
  const BoneMatch m = match_bone(name);
  if (m.found == nullptr || !m.conflict.empty()) return std::nullopt;
  return BoneIdentity{std::string(m.found->bone), m.found->sided ? m.side : BodySide::none};
}

BoneIdentity recognise_bone(const std::filesystem::path& file) {
  std::string stem = file.filename().string();
  stem = stem.substr(0, stem.find('.'));  // "femur_r.wrl.gz" -> "femur_r"
  const auto fail = [&](const std::string& what) {
    throw InputError(file.string() + ": " + what + " in the name '" + stem + "'; accepted bone names: " +
                     accepted_bone_names() + " (or give the segment with --assign FILE=SEGMENT)");
  };
  const std::optional<BoneIdentity> bone = find_bone(stem);
  if (!bone) {
    const BoneMatch m = match_bone(stem);  // why find_bone found none
    fail(m.conflict.empty() ? "no bone recognised" : m.conflict);
  }
  // The pelvis segment takes both iliac bones: their side is kept but not needed.
  const BoneWord& word = word_of(*bone);
  if (word.sided && word.part != "pelvis" && bone->side == BodySide::none) {
    fail("no side (r/right or l/left) for the " + bone->bone);
  }
  return *bone;
}

std::string table3_segment_of(const BoneIdentity& bone) {
  const std::string_view part = part_of(bone);
  if (part == "pelvis") return "pelvis";
  if (bone.side == BodySide::none) throw InputError("the " + bone.bone + " needs a side");
  return std::string(bone.side == BodySide::right ? "right_" : "left_") + std::string(part);
}

std::string pgd_segment_of(std::string_view table3_segment) {
  const std::string key = table3_segment_key(table3_segment);
  if (key == "pelvis") return "IPE";
  if (key.empty()) throw InputError("'" + std::string(table3_segment) + "' is not a Table 3 segment");
  const char side = key.front() == 'r' ? 'R' : 'L';
  const std::string part = key.substr(key.find('_') + 1);
  if (part == "thigh" || part == "patella") return std::string{side} + "TH";  // posed_bone.h
  if (part == "shank") return std::string{side} + "SH";
  return std::string{side} + "FO";
}

BoneAssignment parse_bone_assignment(const std::vector<std::string>& entries) {
  BoneAssignment result;
  for (const std::string& entry : entries) {
    if (entry.empty()) continue;
    const std::size_t equals = entry.rfind('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
      throw InputError("--assign '" + entry + "': expected FILE=SEGMENT, e.g. bone07.stl=right_shank");
    }
    const std::string segment = table3_segment_key(entry.substr(equals + 1));
    if (segment.empty()) {
      std::string list;
      for (const auto s : table3_segments) {
        list += ' ';
        list += s;
      }
      throw InputError("--assign '" + entry + "': '" + entry.substr(equals + 1) +
                       "' is not a Table 3 segment; expected one of" + list);
    }
    result[entry.substr(0, equals)] = segment;
  }
  return result;
}

std::string table3_segment_of_file(const std::filesystem::path& file, const BoneAssignment& overrides) {
  std::string stem = file.filename().string();
  stem = stem.substr(0, stem.find('.'));
  for (const std::string& key : {file.string(), file.filename().string(), stem}) {
    if (const auto it = overrides.find(key); it != overrides.end()) return it->second;
  }
  return table3_segment_of(recognise_bone(file));
}

}  // namespace vakhum
