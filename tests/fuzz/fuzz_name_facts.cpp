// libFuzzer harness: name_facts, the facts coded in VAKHUM file and folder
// names (database/name_facts.h). It never throws; the facts it gives must be
// those its header documents. The input is "KIND\nPATH": its first line
// is the kind (any text: "pgd", "CT", ...), the rest the path; an input
// without a line break is a path with no kind.
#include "vakhum/database/name_facts.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "fuzz_support.h"

namespace {

template <std::size_t N>
void expect_one_of(const std::optional<std::string>& fact, const std::array<std::string_view, N>& allowed,
                   const char* what) {
  if (fact && std::find(allowed.begin(), allowed.end(), *fact) == allowed.end()) {
    vakhum::fuzz::fail(std::string("name_facts: ") + what + " '" + *fact + "' is not a documented value");
  }
}

void expect_range(const std::optional<int>& fact, int low, int high, const char* what) {
  if (fact && (*fact < low || *fact > high)) {
    vakhum::fuzz::fail(std::string("name_facts: ") + what + " " + std::to_string(*fact) + " out of " +
                       std::to_string(low) + ".." + std::to_string(high));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::string_view input = fuzz::as_text(data, size);
  const std::size_t end_of_kind = input.find('\n');
  const std::string_view kind = end_of_kind == std::string_view::npos ? std::string_view{} : input.substr(0, end_of_kind);
  const std::string_view path = end_of_kind == std::string_view::npos ? input : input.substr(end_of_kind + 1);
  const vakhum::NameFacts facts = vakhum::name_facts(path, kind);

  expect_one_of(facts.side, std::array<std::string_view, 2>{"right", "left"}, "side");
  expect_one_of(facts.resolution, std::array<std::string_view, 3>{"full", "medium", "small"}, "resolution");
  expect_one_of(facts.direction, std::array<std::string_view, 2>{"up", "down"}, "direction");
  expect_one_of(facts.simulation, std::array<std::string_view, 2>{"seg", "bon"}, "simulation");
  expect_one_of(facts.role, std::array<std::string_view, 3>{"alignment", "landmarks", "registration"}, "role");
  expect_range(facts.level, 1, 6, "level");
  expect_range(facts.dataset, 1, 2, "dataset");
  if (facts.direction && facts.task != "stair_climbing") {
    fuzz::fail("name_facts: a direction for the task '" + facts.task.value_or("") + "'");
  }
  if (facts.subject && facts.subject->rfind("subject", 0) != 0) {
    fuzz::fail("name_facts: subject '" + *facts.subject + "' is not normalised");
  }
  for (const std::string& word : facts.unknown_words) {
    if (word == "vakhum" || std::any_of(word.begin(), word.end(), [](unsigned char c) { return std::isupper(c); })) {
      fuzz::fail("name_facts: unknown word '" + word + "' (never 'vakhum', always lowercase)");
    }
  }
  return 0;
}
