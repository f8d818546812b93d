// The catalog's reading of FE decks (guide chapter IV files in the DATA
// section's vakhum_fem): the figures of `vakhum fe info`, and the FE level
// of the name.
#include "vakhum/database/entry_content.h"

#include <gtest/gtest.h>

#include "../test_support/scratch.h"
#include "vakhum/io/input_file.h"

namespace vakhum {
namespace {

// The bundled example: 12 nodes, two 10 mm hexahedra, two MAT1 cards.
const std::filesystem::path example_bdf = std::filesystem::path(VAKHUM_SOURCE_DIR) / "data/example/vakhum_example-hexa.bdf";

TEST(EntryContent, an_fe_deck_has_its_counts_and_the_level_of_its_name) {
  NameFacts facts;
  facts.section = "vakhum_fem";
  facts.level = 3;
  const EntryContent content = read_entry_content(example_bdf, read_file(example_bdf), facts);
  EXPECT_EQ(content.kind, "fe");
  EXPECT_EQ(content.format, "nastran");
  EXPECT_EQ(content.problem, "");
  EXPECT_EQ(content.figures["nodes"], 12);
  EXPECT_EQ(content.figures["elements"], 2);
  EXPECT_EQ(content.figures["element_types"], nlohmann::json({{"hexa8", 2}}));
  EXPECT_EQ(content.figures["materials"], 2);
  EXPECT_EQ(content.figures["level"], 3);
}

TEST(EntryContent, a_landmark_table_whose_header_begins_with_n_is_not_an_ansys_deck) {
  // Table 6's header "N B Acronym X Y Z" begins as an APDL "N" command would.
  const ScratchDirectory scratch;
  const auto path = scratch.write("subj006_landmarks.txt", "N\tB\tAcronym\tX\tY\tZ\n1\t1\tRIC\t10.0\t20.0\t30.0\n");
  const EntryContent content = read_entry_content(path, read_file(path), NameFacts{});
  EXPECT_EQ(content.kind, "landmarks");
}

TEST(EntryContent, a_broken_deck_in_the_fe_section_is_an_fe_file_with_the_readers_problem) {
  const ScratchDirectory scratch;
  const auto path = scratch.write("femur_level2.bdf", "BEGIN BULK\nGRID,1,,0.,0.,0.\nCHEXA,1,1,1,2,3,4,5,6\n,7,8\nENDDATA\n");
  NameFacts facts;
  facts.section = "vakhum_fem";
  const EntryContent content = read_entry_content(path, read_file(path), facts);
  EXPECT_EQ(content.kind, "fe");
  EXPECT_EQ(content.format, "nastran");
  EXPECT_EQ(content.problem.rfind("unreadable: " + path.string() + ":3:", 0), 0u) << content.problem;
}

}  // namespace
}  // namespace vakhum
