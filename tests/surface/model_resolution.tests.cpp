#include "vakhum/surface/model_resolution.h"
#include "vakhum/io/parse_error.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "../test_support/guide_data.h"

namespace vakhum {
namespace {

TEST(Table2, has_its_26_rows_with_the_printed_counts_of_the_first_and_the_last) {
  const auto table = table2_bone_resolutions();
  ASSERT_EQ(table.size(), 26u);
  EXPECT_EQ(table.front().bone, "L4, L5");
  EXPECT_EQ(table.front().full_above, 40000u);
  EXPECT_EQ(table.front().medium, 8000u);
  EXPECT_FALSE(table.front().small.has_value());
  EXPECT_EQ(table.back().bone, "Surgical pin");
  EXPECT_EQ(table.back().medium, 8000u);
  EXPECT_FALSE(table.back().small.has_value());
}

TEST(Table2, every_row_has_the_counts_typed_in_from_the_guide) {
  const std::vector<test::Table2Row> typed = test::table2_rows();  // tests/data/table2.tsv
  const auto table = table2_bone_resolutions();
  ASSERT_EQ(table.size(), typed.size());
  for (std::size_t i = 0; i < typed.size(); ++i) {
    EXPECT_EQ(table[i].bone, typed[i].bone) << "row " << i + 1;
    EXPECT_EQ(table[i].full_above, typed[i].full_above) << typed[i].bone;
    EXPECT_EQ(table[i].medium.value_or(0), typed[i].medium) << typed[i].bone;
    EXPECT_EQ(table[i].small.value_or(0), typed[i].small) << typed[i].bone;
  }
}

struct Spelling {
  const char* name;
  const char* row;  // as Table 2 prints it
  std::size_t medium;
  std::size_t small;  // 0: NA
};

class BoneSpelling : public testing::TestWithParam<Spelling> {};

TEST_P(BoneSpelling, names_its_table_2_row_and_its_medium_and_small_counts) {
  const Spelling& s = GetParam();
  const BoneResolutions& row = find_bone_resolutions(s.name);
  EXPECT_EQ(row.bone, s.row);
  EXPECT_EQ(model_resolution_facets(s.name, ModelResolution::medium), s.medium);
  if (s.small == 0) {
    EXPECT_THROW(model_resolution_facets(s.name, ModelResolution::small), InputError);
  } else {
    EXPECT_EQ(model_resolution_facets(s.name, ModelResolution::small), s.small);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table2, BoneSpelling,
    testing::Values(Spelling{"femur", "Femur", 85000, 3000}, Spelling{"FEMUR", "Femur", 85000, 3000},
                    Spelling{"femur_r", "Femur", 85000, 3000}, Spelling{"Left femur", "Femur", 85000, 3000},
                    Spelling{"tibia", "Tibia", 70000, 3000}, Spelling{"tibia_l", "Tibia", 70000, 3000},
                    Spelling{"Fibula", "Fibula", 30000, 2000}, Spelling{"patella_r", "Patella", 5000, 1000},
                    Spelling{"talus", "Talus", 8000, 1500}, Spelling{"calcaneus", "Calcaneus", 8000, 1500},
                    Spelling{"navicular", "Navicular", 4000, 700}, Spelling{"cuboid", "Cuboid", 4000, 700},
                    Spelling{"cuneiform 2", "Cuneiforms (1 to 3)", 4000, 700},
                    Spelling{"Metatarsal_5", "Metatarsal bones (1 to 5)", 4000, 700},
                    Spelling{"Iliac bone", "Iliac bone", 85000, 3000}, Spelling{"pelvis", "Iliac bone", 85000, 3000},
                    Spelling{"hip bone", "Iliac bone", 85000, 3000}, Spelling{"sacrum", "Sacrum", 30000, 0},
                    Spelling{"coccyx", "Coccyx", 2000, 0}, Spelling{"L4", "L4, L5", 8000, 0},
                    Spelling{"l5", "L4, L5", 8000, 0}, Spelling{"fabella", "Fabela", 500, 0},
                    Spelling{"Fabela", "Fabela", 500, 0},
                    Spelling{"Proximal phalanx (a)", "Proximal phalanx (a)", 3000, 500},
                    Spelling{"proximal_phalanx_b", "Proximal phalanx (b)", 1000, 300},
                    Spelling{"middle phalanx", "Medium phalanx", 600, 300},
                    Spelling{"distal phalanx", "Distal phalanx", 300, 100},
                    Spelling{"sesamoid", "Sesamoid bone", 550, 100}, Spelling{"trigone", "Trigon bone", 550, 100},
                    Spelling{"Trigon bone", "Trigon bone", 550, 100}, Spelling{"foot", "Foot", 15000, 2000},
                    Spelling{"full digital ray", "Full digital ray", 4000, 700},
                    Spelling{"prosthetic hip cup", "Prosthetic hip cup", 8000, 500},
                    Spelling{"femoral component", "Prosthetic femoral component", 8000, 1500},
                    Spelling{"surgical pin", "Surgical pin", 8000, 0}));

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ModelResolution, an_na_entry_says_which_bone_and_resolution_table_2_lacks) {
  EXPECT_EQ(message_of([] { model_resolution_facets("sacrum", ModelResolution::small); }),
            "Table 2 gives no small model of Sacrum (NA)");
}

TEST(ModelResolution, an_unknown_bone_is_named_with_the_rows_to_choose_from) {
  const std::string message = message_of([] { find_bone_resolutions("humerus"); });
  EXPECT_NE(message.find("bone \"humerus\" is not in Table 2"), std::string::npos) << message;
  EXPECT_NE(message.find("Femur; Fabela"), std::string::npos) << message;
}

TEST(ModelResolution, a_bare_phalanx_is_ambiguous_between_four_rows) {
  const std::string message = message_of([] { find_bone_resolutions("phalanges"); });
  EXPECT_NE(message.find("ambiguous"), std::string::npos) << message;
  EXPECT_NE(message.find("Distal phalanx"), std::string::npos) << message;
}

TEST(ModelResolution, resolutions_are_read_in_any_case_and_nothing_else_is) {
  EXPECT_EQ(parse_model_resolution("medium"), ModelResolution::medium);
  EXPECT_EQ(parse_model_resolution("Small"), ModelResolution::small);
  EXPECT_EQ(to_string(ModelResolution::small), "small");
  EXPECT_EQ(message_of([] { parse_model_resolution("full"); }), "resolution \"full\": expected medium or small (Table 2)");
}

}  // namespace
}  // namespace vakhum
