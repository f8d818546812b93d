// The naming grammar of the VAKHUM database (guide chapter I, §1.2; §6.4 for
// "VAKHUM_subject006-025_walking3"), written out with what is known and what
// is guessed in docs/database-layout.md.
//
// A path is read component by component, root first, so that a deeper
// component overrides a shallower one. A component is cut into tokens
// (skeleton/bone_names.h name_tokens: lowercase words, split at separators
// and camel humps), each remembering the separator before it; then the
// rules below claim tokens in a fixed order, and what no rule claims in the
// last component is an unknown word.
#include "vakhum/database/name_facts.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <stdexcept>

#include "vakhum/skeleton/bone_names.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/model_resolution.h"

namespace vakhum {
namespace {

// Which reading of an ambiguous word applies ("up": CT dataset or stair
// direction; "l3", "_3_": FE level or nothing).
enum class Context { none, ct, fe, kinematics, landmarks };

// chapter I, §1.2: the DATA section folders and the context each gives.
struct SectionWords {
  std::string_view name;
  Context context;
};
constexpr std::array<SectionWords, 9> data_sections = {{
    {"vakhum_dicom", Context::ct},
    {"vakhum_landmarks", Context::landmarks},
    {"vakhum_stl", Context::none},
    {"vakhum_surf", Context::none},
    {"vakhum_vrml", Context::none},
    {"vakhum_fem", Context::fe},
    {"vakhum_pgd_invivo", Context::kinematics},
    {"vakhum_pgd_register", Context::kinematics},
    {"vakhum_simulation", Context::kinematics},
}};

// Extensions dropped from every component ("x.wrl.gz", "x.zip"). The FE
// formats of chapter IV (NEUTRAL, NASTRAN, ANSYS) are among them.
constexpr std::array<std::string_view, 46> extensions = {
    "pgd",  "wrl",   "vrml", "gz",  "zip",  "stl", "surf", "obj",  "ply", "x3d", "glb",  "gltf",
    "dcm",  "dicom", "ima",  "txt", "dat",  "csv", "tsv",  "pdf",  "doc", "rtf", "htm",  "html",
    "neu",  "nas",   "bdf",  "cdb", "ans",  "inp", "tif",  "tiff", "png", "jpg", "jpeg", "gif",
    "nrrd", "nii",   "tar",  "tgz", "json", "xml", "bin",  "mat",  "c3d", "bz2"};

// Separators remembered before a token.
constexpr char no_separator = '\0';  // before the first token of the component
constexpr char hump = '^';    // a camel-case hump: "RightFemur"
constexpr char glued = '+';   // split off by a rule: "subj006|walking", "025|jump"

struct Token {
  std::string text;  // lowercase letters and digits
  char before = no_separator;
  bool used = false;
  bool table2 = false;           // claimed by the Table 2 rule, still readable by the bone rule
  bool follows_subject = false;  // the first token after the subject (and registered) number
};

bool is_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool is_letters(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isalpha(c) != 0; });
}

std::optional<int> number_of(std::string_view digits) {
  if (!is_digits(digits) || digits.size() > 9) return std::nullopt;
  int value = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return value;
}

template <std::size_t N>
bool one_of(std::string_view word, const std::array<std::string_view, N>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// "025jump" -> digits "025", rest "jump". Nullopt unless it starts with a digit.
struct Glue {
  std::string digits;
  std::string rest;
};
std::optional<Glue> leading_number(std::string_view token) {
  const std::size_t end = std::min(token.find_first_not_of("0123456789"), token.size());
  if (end == 0) return std::nullopt;
  return Glue{std::string(token.substr(0, end)), std::string(token.substr(end))};
}

// "sequence2" with prefix "sequence" -> "2", ""; "subj006walking" with
// "subj" -> "006", "walking". Nullopt unless digits follow the prefix.
std::optional<Glue> after_prefix(std::string_view token, std::string_view prefix) {
  if (!token.starts_with(prefix)) return std::nullopt;
  return leading_number(token.substr(prefix.size()));
}

// "femur_r.wrl.gz" -> "femur_r"; an unknown last extension of 1 to 4
// characters starting with a letter is dropped too ("femur_r.xyz").
std::string_view without_extensions(std::string_view name) {
  while (true) {
    const std::size_t dot = name.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return name;
    if (!one_of(ascii_lower(name.substr(dot + 1)), extensions)) break;
    name = name.substr(0, dot);
  }
  const std::size_t dot = name.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return name;
  const std::string_view last = name.substr(dot + 1);
  const bool short_word = !last.empty() && last.size() <= 4 && std::isalpha(static_cast<unsigned char>(last[0])) &&
                          std::all_of(last.begin(), last.end(), [](unsigned char c) { return std::isalnum(c) != 0; });
  return short_word ? name.substr(0, dot) : name;
}

// A DICOM UID ("1.2.840.113619.2.55.3.604688119.969") or a numbered slice
// with dots: only digits and dots, at least one dot.
bool is_uid_stem(std::string_view stem) {
  return stem.find('.') != std::string_view::npos &&
         std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c) != 0 || c == '.'; });
}

// The tokens of a component stem, each with the separator before it.
std::vector<Token> tokens_of(std::string_view stem) {
  std::vector<Token> tokens;
  char separator = no_separator;
  std::size_t i = 0;
  while (i < stem.size()) {
    if (std::isalnum(static_cast<unsigned char>(stem[i])) == 0) {
      if (!tokens.empty()) separator = stem[i] == '\t' ? ' ' : stem[i];
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < stem.size() && std::isalnum(static_cast<unsigned char>(stem[end])) != 0) ++end;
    std::string_view piece = stem.substr(i, end - i);
    // "VAKHUMsubject006" reads as "vakhum" "subject006" (before the camel
    // humps, which would cut it as "VAKHU" "Msubject006").
    if (piece.size() > 6 && ascii_lower(piece.substr(0, 6)) == "vakhum") {
      tokens.push_back({"vakhum", separator});
      separator = glued;
      piece.remove_prefix(6);
    }
    bool first = true;
    for (std::string& word : name_tokens(piece)) {
      tokens.push_back({std::move(word), first ? separator : hump});
      first = false;
    }
    separator = no_separator;
    i = end;
  }
  return tokens;
}

// The side a word names, as the bone recogniser reads it: "r", "right",
// "rt" -> "right". Asked through a sided bone, so that the side words live
// in bone_names.cpp only.
std::optional<std::string> side_of_word(std::string_view word) {
  if (find_bone(word)) return std::nullopt;  // a bone word, perhaps with a glued side ("rfemur")
  const std::optional<BoneIdentity> probe = find_bone("femur_" + std::string(word));
  if (!probe || probe->side == BodySide::none) return std::nullopt;
  return std::string(probe->side == BodySide::right ? "right" : "left");
}

// The Table 2 row of a bone name, or nullopt (find_bone_resolutions throws
// for an unknown or an ambiguous name).
std::optional<std::string> table2_row(std::string_view name) {
  try {
    return std::string(find_bone_resolutions(name).bone);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// One component of the path, read into `facts` by the rules in order.
class ComponentReader {
 public:
  ComponentReader(std::vector<Token> tokens, Context context, NameFacts& facts)
      : tokens_(std::move(tokens)), context_(context), facts_(facts) {}

  void read() {
    if (read_document()) return;
    for (Token& t : tokens_) {
      if (t.text == "vakhum") t.used = true;
    }
    read_subject();
    read_numbered_keywords();
    if (context_ == Context::fe) read_fe_level();
    read_table2_bone();
    read_bone_and_side();
    read_markers();
    read_resolution();
    read_task();
    read_up_down();
    if (context_ == Context::landmarks) read_role();
    if (context_ == Context::kinematics) read_verbatim_task();
  }

  // Whether this component carries a seg or bon marker.
  bool simulation_marker() const { return simulation_marker_; }

  // The words no rule claimed, in order.
  std::vector<std::string> unused_words() const {
    std::vector<std::string> words;
    for (const Token& t : tokens_) {
      // "vakhum" is the database's prefix wherever it is glued ("subj6vakhum_femur_r"), never a fact.
      if (!t.used && t.text != "vakhum") words.push_back(t.text);
    }
    return words;
  }

 private:
  Token* at(std::size_t i) { return i < tokens_.size() && !tokens_[i].used ? &tokens_[i] : nullptr; }

  // The token after i when it is a number set apart by a separator
  // ("sequence_2", "walk-2", "subject 006"), else nullptr.
  Token* separated_number(std::size_t i) {
    Token* next = at(i + 1);
    if (next == nullptr || !is_digits(next->text) || next->before == glued || next->before == hump) return nullptr;
    return next;
  }

  void insert_rest(std::size_t i, std::string rest) {
    if (!rest.empty())
      tokens_.insert(tokens_.begin() + static_cast<std::ptrdiff_t>(i) + 1, Token{std::move(rest), glued});
  }

  // chapter I, the DOC section: "VAKHUM-0-How-To-Use", "VAKHUM-4-PGD_File_Structure".
  bool read_document() {
    if (tokens_.size() < 3 || tokens_[0].text != "vakhum" || tokens_[1].before != '-' || tokens_[2].before != '-')
      return false;
    const std::optional<int> n = number_of(tokens_[1].text);
    if (!n || tokens_[1].text.size() > 2) return false;
    facts_.document = *n;
    for (Token& t : tokens_) t.used = true;  // the rest is the title
    return true;
  }

  // chapter I, vakhum_pgd_register: "vakhum_subj006-025jump" is subject006
  // registered to subject025 for a jump; §6.4: "VAKHUM_subject006-025_walking3".
  void read_subject() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used) continue;
      std::optional<Glue> glue = after_prefix(t.text, "subject");
      if (!glue) glue = after_prefix(t.text, "subj");
      std::size_t last = i;
      if (glue) {
        t.used = true;
        insert_rest(i, glue->rest);
      } else if (t.text == "subject" || t.text == "subj") {
        Token* number = separated_number(i);  // "subject_006"
        if (number == nullptr) continue;
        glue = Glue{number->text, ""};
        t.used = number->used = true;
        last = i + 1;
      } else {
        continue;
      }
      facts_.subject = subject_key("subject" + glue->digits);
      // "-025", "-025jump": the subject registered to.
      if (Token* other = at(last + 1); other != nullptr && other->before == '-') {
        if (const std::optional<Glue> to = leading_number(other->text)) {
          facts_.registered_to = subject_key("subject" + to->digits);
          other->used = true;
          last = last + 1;
          insert_rest(last, to->rest);
        }
      }
      // "subj006-025jump": the rest glued to the number is a token of its own.
      if (last + 1 < tokens_.size()) tokens_[last + 1].follows_subject = true;
      return;  // one subject per component
    }
  }

  // "dataset1", "sequence_2", "seq2", "level3", "lev3", "refinement3",
  // "trial2", "rep2"; also "dataset_up" / "dataset_low".
  void read_numbered_keywords() {
    static constexpr std::array<std::string_view, 9> keywords = {"dataset",    "sequence", "seq",        "level", "lev",
                                                                 "refinement", "trial",    "repetition", "rep"};
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used) continue;
      for (const std::string_view keyword : keywords) {
        std::optional<Glue> glue = after_prefix(t.text, keyword);
        Token* number = nullptr;
        if (!glue && t.text == keyword) {
          number = separated_number(i);
          if (number != nullptr) glue = Glue{number->text, ""};
        }
        if (!glue && t.text == "dataset") {
          if (Token* word = at(i + 1); word != nullptr && word->before != glued) {
            if (const std::optional<int> d = dataset_word(word->text)) {
              facts_.dataset = *d;
              t.used = word->used = true;
            }
          }
          break;
        }
        if (!glue) continue;
        if (!set_numbered(keyword, number_of(glue->digits))) break;
        t.used = true;
        if (number != nullptr) number->used = true;
        insert_rest(i, glue->rest);
        break;
      }
    }
  }

  bool set_numbered(std::string_view keyword, std::optional<int> value) {
    if (!value) return false;
    if (keyword == "dataset") {
      if (*value != 1 && *value != 2) return false;  // chapter II, Table 1: dataset1 (up), dataset2 (low)
      facts_.dataset = *value;
    } else if (keyword == "sequence" || keyword == "seq") {
      if (*value < 1) return false;
      facts_.sequence = *value;
    } else if (keyword == "trial" || keyword == "repetition" || keyword == "rep") {
      if (*value < 1) return false;
      facts_.trial = *value;
    } else {
      if (*value < 1 || *value > 6) return false;  // chapter IV: levels 1 to 6
      facts_.level = *value;
    }
    return true;
  }

  // chapter II, Table 1: "dataset1 (up)", "dataset2 (low)".
  static std::optional<int> dataset_word(std::string_view word) {
    if (word == "up" || word == "upper") return 1;
    if (word == "low" || word == "lower") return 2;
    return std::nullopt;
  }

  // chapter IV, in the FE section or kind only: "l3", or a lone "3" between
  // separators. "l4"/"l5" are the vertebrae unless another bone is named
  // ("femur_l4": level 4 of a femur, no side).
  void read_fe_level() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used) continue;
      std::optional<int> n;
      if (t.text.size() == 2 && t.text[0] == 'l') {
        n = number_of(t.text.substr(1));
        if (n && (*n == 4 || *n == 5) && !other_bone_named(i)) n.reset();
      } else if (t.before != glued && t.before != hump) {
        n = number_of(t.text);
      }
      if (!n || *n < 1 || *n > 6) continue;
      facts_.level = *n;
      t.used = true;
      return;
    }
  }

  bool other_bone_named(std::size_t except) {
    for (std::size_t j = 0; j < tokens_.size(); ++j) {
      if (j != except && !tokens_[j].used && find_bone(tokens_[j].text)) return true;
    }
    return false;
  }

  // Table 2 row names of several words ("medium phalanx", "full digital
  // ray", "surgical pin", "iliac bone"), claimed before the resolution words
  // so that "medium_phalanx_r_full" is a full-resolution medium phalanx.
  void read_table2_bone() {
    const auto plain = [&](std::size_t j) {
      return j < tokens_.size() && !tokens_[j].used && is_letters(tokens_[j].text) && !side_of_word(tokens_[j].text);
    };
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (!plain(i)) continue;
      for (std::size_t length = 4; length >= 1; --length) {
        std::string name;
        bool ok = true;
        for (std::size_t j = i; j < i + length && ok; ++j) {
          ok = plain(j);
          if (ok) name += (name.empty() ? "" : " ") + tokens_[j].text;
        }
        if (!ok) continue;
        const std::optional<std::string> row = table2_row(name);
        if (!row) continue;  // "medium" or "bone" alone names no row
        table2_before_ = facts_.table2_bone;
        facts_.table2_bone = row;
        for (std::size_t j = i; j < i + length; ++j) tokens_[j].table2 = tokens_[j].used = true;
        return;  // one Table 2 row per component
      }
    }
  }

  // The bone and the side, read by skeleton/bone_names.h (find_bone).
  void read_bone_and_side() {
    std::vector<Token*> bones;
    std::vector<Token*> sides;
    std::string words;
    for (Token& t : tokens_) {
      if (t.used && !t.table2) continue;
      if (find_bone(t.text)) {
        bones.push_back(&t);
      } else if (side_of_word(t.text)) {
        sides.push_back(&t);
      } else {
        continue;
      }
      words += (words.empty() ? "" : "_") + t.text;
    }
    if (!bones.empty()) {
      const std::optional<BoneIdentity> bone = find_bone(words);
      if (!bone) {
        // Two bones of two segments, or two sides: no bone, and every bone
        // word, Table 2's included, is left as an unknown word.
        if (std::any_of(tokens_.begin(), tokens_.end(), [](const Token& t) { return t.table2; }))
          facts_.table2_bone = table2_before_;
        for (Token& t : tokens_) {
          if (t.table2) t.table2 = t.used = false;
        }
        return;
      }
      facts_.bone = bone->bone;
      if (!facts_.table2_bone) facts_.table2_bone = table2_row(bone->bone);
      for (Token* t : bones) t->used = true;
      if (bone->side == BodySide::none) return;  // sacrum, coccyx, L4, L5, or no side named
      facts_.side = bone->side == BodySide::right ? "right" : "left";
      for (Token* t : sides) t->used = true;
      return;
    }
    // A side alone (chapter I, vakhum_landmarks: "two separate files are
    // given for the right and left lower limbs").
    if (sides.empty()) return;
    const std::optional<std::string> side = side_of_word(sides.front()->text);
    for (const Token* t : sides) {
      if (side_of_word(t->text) != side) return;
    }
    facts_.side = side;
    for (Token* t : sides) t->used = true;
  }

  // chapter I: vakhum_pgd_register's raw and smoothed folders ("the
  // directory names are self-explanatory"), vakhum_simulation's "...seg",
  // "...bon", "...sm", and its HANIMsimulation sub-directory.
  void read_markers() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used) continue;
      const std::string& w = t.text;
      if (w == "raw" || w == "nonsmoothed" || w == "unsmoothed" || w == "notsmoothed") {
        facts_.smoothed = false;
      } else if (w == "smoothed" || w == "smooth" || w == "sm") {
        facts_.smoothed = true;
      } else if ((w == "non" || w == "not" || w == "un") && at(i + 1) != nullptr &&
                 (tokens_[i + 1].text == "smoothed" || tokens_[i + 1].text == "smooth")) {
        facts_.smoothed = false;  // "non-smoothed", "not_smoothed"
        tokens_[i + 1].used = true;
      } else if (w == "seg" || w == "bon") {
        facts_.simulation = w;
        simulation_marker_ = true;
      } else if (w == "hanim" && at(i + 1) != nullptr && tokens_[i + 1].text == "simulation") {
        tokens_[i + 1].used = true;  // "HANIM_simulation"
      } else if (w != "hanimsimulation") {
        continue;
      }
      t.used = true;
    }
  }

  // §3.3: full, medium, small; "resolution"/"res" next to one of them.
  void read_resolution() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used || (t.text != "full" && t.text != "medium" && t.text != "small")) continue;
      facts_.resolution = t.text;
      t.used = true;
      for (const std::size_t j : {i + 1, i - 1}) {
        if (Token* r = at(j); r != nullptr && (r->text == "resolution" || r->text == "res")) r->used = true;
      }
      return;
    }
  }

  // chapter I, vakhum_pgd_invivo: "walking, cycling, stair climbing, and so
  // on"; the jump of "vakhum_subj006-025jump"; the trial of "walking3" (§6.4).
  void read_task() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (tokens_[i].used) continue;
      std::size_t last = i;
      std::optional<std::string> direction;
      const std::optional<std::string> task = task_of(i, last, direction);
      if (!task) continue;
      // The trial: glued to the last word ("walking3", "sit_to_stand3") or
      // a number after it ("walk_2").
      const std::string_view digits = trailing_digits(tokens_[last].text);
      std::optional<int> trial;
      if (!digits.empty() && !(trial = number_of(digits))) continue;
      facts_.task = task;
      // A direction belongs to its stair-climbing word: a later task word
      // ("stairs_up/subject006_walking3.pgd": the file's walking) drops it.
      if (*task != "stair_climbing") facts_.direction.reset();
      if (direction) facts_.direction = direction;
      for (std::size_t j = i; j <= last; ++j) tokens_[j].used = true;
      if (digits.empty()) {
        if (Token* number = separated_number(last)) {
          trial = number_of(number->text);
          number->used = trial.has_value();
        }
      }
      if (trial && *trial >= 1) facts_.trial = trial;
      return;  // one task per component
    }
  }

  static std::string_view trailing_digits(std::string_view text) {
    const std::size_t end = text.find_last_not_of("0123456789");
    return end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  }

  // The unused word at j without its trailing digits ("walking3" -> "walking"); "" when none.
  std::string_view word_at(std::size_t j) const {
    if (j >= tokens_.size() || tokens_[j].used) return {};
    const std::string_view text = tokens_[j].text;
    return text.substr(0, text.size() - trailing_digits(text).size());
  }

  // The task named from token i on; `last` is moved to the last token of a
  // task of several words ("sit_to_stand", "stair_climbing").
  std::optional<std::string> task_of(std::size_t i, std::size_t& last, std::optional<std::string>& direction) const {
    const std::string_view word = word_at(i);
    const auto next_is = [&](std::size_t j, std::initializer_list<std::string_view> words) {
      const std::string_view w = word_at(j);
      return !w.empty() && std::find(words.begin(), words.end(), w) != words.end();
    };
    if (word == "walking" || word == "walk" || word == "walks") return "walking";
    if (word == "jump" || word == "jumps" || word == "jumping") return "jump";
    if (word == "cycling") return "cycling";
    if (word == "sittostand" || word == "sitstand" || word == "sts") return "sit_to_stand";
    if (word == "sit" && tokens_[i].text == word && next_is(i + 1, {"to"}) && tokens_[i + 1].text == "to" &&
        next_is(i + 2, {"stand"})) {
      last = i + 2;
      return "sit_to_stand";
    }
    if (word == "sit" && tokens_[i].text == word && next_is(i + 1, {"stand"})) {
      last = i + 1;
      return "sit_to_stand";
    }
    if (word == "upstairs" || word == "stairup" || word == "stairsup") direction = "up";
    if (word == "downstairs" || word == "stairdown" || word == "stairsdown") direction = "down";
    if (direction) return "stair_climbing";
    if (word == "stair" || word == "stairs") {
      if (tokens_[i].text == word && next_is(i + 1, {"climbing", "climb"})) last = i + 1;
      return "stair_climbing";
    }
    if (word == "stairclimbing" || word == "stairsclimbing" || word == "stairclimb" || word == "climbing")
      return "stair_climbing";
    return std::nullopt;
  }

  // "up"/"down" are a stair direction in a stair-climbing or kinematics
  // name; "up"/"upper"/"low"/"lower" a CT dataset in a CT context.
  void read_up_down() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      Token& t = tokens_[i];
      if (t.used) continue;
      if (context_ == Context::ct) {
        if (const std::optional<int> d = dataset_word(t.text)) {
          facts_.dataset = *d;
          t.used = true;
        }
        continue;
      }
      if (t.text != "up" && t.text != "down") continue;
      const bool stairs = facts_.task == "stair_climbing";
      if (!stairs && !(context_ == Context::kinematics && !facts_.task)) continue;
      facts_.task = "stair_climbing";
      facts_.direction = t.text;
      t.used = true;
      if (Token* number = separated_number(i)) {  // "stairs_up_2"
        facts_.trial = number_of(number->text);
        number->used = facts_.trial.has_value();
      }
    }
  }

  // chapter I, vakhum_landmarks: "...alignment", "...landmarks"; and the
  // registration data of §6.4.
  void read_role() {
    for (Token& t : tokens_) {
      if (t.used) continue;
      if (t.text == "alignment") {
        facts_.role = "alignment";
      } else if (t.text == "landmarks" || t.text == "landmark") {
        facts_.role = "landmarks";
      } else if (t.text == "registration") {
        facts_.role = "registration";
      } else {
        continue;
      }
      t.used = true;
      return;
    }
  }

  // chapter I: "filenames are self-explanatory". The word right after the
  // subject ("subj006-025running", "subject006_running2") is its task,
  // verbatim, when no known task word was found.
  void read_verbatim_task() {
    if (facts_.task) return;
    const auto it = std::find_if(tokens_.begin(), tokens_.end(), [](const Token& t) { return t.follows_subject; });
    if (it == tokens_.end() || it->used) return;
    Token* t = &*it;
    const std::size_t digits = std::min(t->text.find_first_of("0123456789"), t->text.size());
    const std::string word = t->text.substr(0, digits);
    if (word.size() < 3 || !is_letters(word)) return;
    std::optional<int> trial;
    if (digits < t->text.size()) {
      trial = number_of(t->text.substr(digits));
      if (!trial) return;
    }
    facts_.task = word;
    if (trial && *trial >= 1) facts_.trial = trial;
    t->used = true;
  }

  std::vector<Token> tokens_;
  Context context_;
  NameFacts& facts_;
  std::optional<std::string> table2_before_;  // the Table 2 row before this component's
  bool simulation_marker_ = false;
};

Context context_of_kind(std::string_view kind, bool& known) {
  const std::string k = ascii_lower(kind);
  known = true;
  if (k == "ct" || k == "dicom") return Context::ct;
  if (k == "fe" || k == "fem") return Context::fe;
  if (k == "pgd" || k == "kinematics" || k == "simulation" || k == "animation") return Context::kinematics;
  if (k == "landmarks" || k == "landmark" || k == "alignment" || k == "registration") return Context::landmarks;
  if (k == "mesh" || k == "surface" || k == "document" || k == "doc") return Context::none;
  known = false;
  return Context::none;
}

// "vakhum_stl", "VAKHUM-STL" -> the section; "" when none.
std::string_view section_of(std::string_view stem) {
  std::string key = ascii_lower(stem);
  std::replace(key.begin(), key.end(), '-', '_');
  std::replace(key.begin(), key.end(), ' ', '_');
  if (key == "doc") return "doc";
  for (const SectionWords& s : data_sections) {
    if (s.name == key) return s.name;
  }
  return {};
}

Context context_of_section(std::string_view section) {
  for (const SectionWords& s : data_sections) {
    if (s.name == section) return s.context;
  }
  return Context::none;
}

}  // namespace

NameFacts name_facts(std::string_view path, std::string_view kind) {
  // 1. The components, without empty ones, "." and "..", and without their extensions.
  std::vector<std::string_view> stems;
  std::string normalised(path);
  std::replace(normalised.begin(), normalised.end(), '\\', '/');
  const std::string_view all = normalised;
  for (std::size_t begin = 0; begin <= all.size();) {
    const std::size_t end = std::min(all.find('/', begin), all.size());
    const std::string_view component = all.substr(begin, end - begin);
    if (!component.empty() && component != "." && component != "..") stems.push_back(without_extensions(component));
    begin = end + 1;
  }

  // 2. The context: the kind's when it names one, else the deepest section's,
  //    else that of a HANIMsimulation folder (chapter I, vakhum_simulation).
  bool known_kind = false;
  Context context = context_of_kind(kind, known_kind);
  if (!known_kind) {
    for (const std::string_view stem : stems) {
      const std::string_view section = section_of(stem);
      if (!section.empty()) context = context_of_section(section);
      if (section.empty() && context == Context::none && ascii_lower(stem) == "hanimsimulation")
        context = Context::kinematics;
    }
  }

  // 3. Each component, root first: a deeper one overrides a shallower one.
  NameFacts facts;
  bool simulation_marker = false;
  for (std::size_t c = 0; c < stems.size(); ++c) {
    const bool last = c + 1 == stems.size();
    const std::string_view stem = stems[c];
    if (is_uid_stem(stem)) continue;  // a DICOM UID names nothing of the database
    if (const std::string_view section = section_of(stem); !section.empty()) {
      facts.section = std::string(section);
      // chapter I, vakhum_pgd_invivo: "note that data are not smoothed".
      if (section == "vakhum_pgd_invivo") facts.smoothed = false;
      continue;
    }
    if (ascii_lower(stem) == "data") continue;  // chapter I: the DATA section's root
    ComponentReader reader(tokens_of(stem), context, facts);
    reader.read();
    simulation_marker = simulation_marker || reader.simulation_marker();
    if (last) facts.unknown_words = reader.unused_words();
  }

  // 4. A simulation named by its markers without "sm" was not smoothed
  //    (chapter I, vakhum_simulation; guessed, docs/database-layout.md).
  if (simulation_marker && !facts.smoothed) facts.smoothed = false;
  return facts;
}

}  // namespace vakhum
