#include "vakhum/skeleton/bone_names.h"

#include <gtest/gtest.h>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

struct NamedBone {
  std::string file;
  std::string table3_segment;
  std::string pgd_segment;
};

class BoneName : public testing::TestWithParam<NamedBone> {};

TEST_P(BoneName, is_recognised_with_its_side_and_segments) {
  const NamedBone& c = GetParam();
  const std::string segment = table3_segment_of(recognise_bone(c.file));
  EXPECT_EQ(segment, c.table3_segment) << c.file;
  EXPECT_EQ(pgd_segment_of(segment), c.pgd_segment) << c.file;
}

INSTANTIATE_TEST_SUITE_P(
    UsualFileNames, BoneName,
    testing::Values(NamedBone{"femur_r.stl", "right_thigh", "RTH"}, NamedBone{"r_femur.wrl", "right_thigh", "RTH"},
                    NamedBone{"RightFemur.surf", "right_thigh", "RTH"}, NamedBone{"femur_right.obj", "right_thigh", "RTH"},
                    NamedBone{"FemurR.ply", "right_thigh", "RTH"}, NamedBone{"RFemur.stl", "right_thigh", "RTH"},
                    NamedBone{"tibia_l.stl", "left_shank", "LSH"}, NamedBone{"LeftTibia.wrl.gz", "left_shank", "LSH"},
                    NamedBone{"subj006_fibula_l_medium.stl", "left_shank", "LSH"},
                    NamedBone{"tibia_fibula_r.stl", "right_shank", "RSH"},
                    NamedBone{"iliac_bone_r.stl", "pelvis", "IPE"}, NamedBone{"LeftHipBone.stl", "pelvis", "IPE"},
                    NamedBone{"pelvis.stl", "pelvis", "IPE"}, NamedBone{"sacrum.wrl", "pelvis", "IPE"},
                    NamedBone{"coccyx.stl", "pelvis", "IPE"}, NamedBone{"L4.stl", "pelvis", "IPE"},
                    NamedBone{"l5_vertebra.stl", "pelvis", "IPE"}, NamedBone{"patella_r.stl", "right_patella", "RTH"},
                    NamedBone{"LeftPatella.stl", "left_patella", "LTH"}, NamedBone{"fabella_l.stl", "left_thigh", "LTH"},
                    NamedBone{"talus_r.stl", "right_foot", "RFO"}, NamedBone{"calcaneus_l.stl", "left_foot", "LFO"},
                    NamedBone{"navicular_r.stl", "right_foot", "RFO"}, NamedBone{"cuboid_r.stl", "right_foot", "RFO"},
                    NamedBone{"cuneiforms_r.stl", "right_foot", "RFO"}, NamedBone{"cuneiform2_l.stl", "left_foot", "LFO"},
                    NamedBone{"metatarsal1_r.stl", "right_foot", "RFO"}, NamedBone{"metatarsals_l.stl", "left_foot", "LFO"},
                    NamedBone{"proximal_phalanx_r.stl", "right_foot", "RFO"},
                    NamedBone{"phalanges_l.stl", "left_foot", "LFO"}, NamedBone{"sesamoid_r.stl", "right_foot", "RFO"},
                    NamedBone{"dir.with.dots/femur_r.stl", "right_thigh", "RTH"}));

TEST(BoneNames, midline_bones_have_no_side_and_iliac_bones_keep_theirs) {
  EXPECT_EQ(recognise_bone("sacrum.stl").side, BodySide::none);
  EXPECT_EQ(recognise_bone("L4.stl").bone, "L4");
  EXPECT_EQ(recognise_bone("iliac_l.stl").side, BodySide::left);
  EXPECT_EQ(recognise_bone("RightFemur.stl").bone, "femur");
}

TEST(BoneNames, name_tokens_split_at_separators_and_camel_case) {
  EXPECT_EQ(name_tokens("RightFemur"), (std::vector<std::string>{"right", "femur"}));
  EXPECT_EQ(name_tokens("RFemur_L4-x.stl"), (std::vector<std::string>{"r", "femur", "l4", "x", "stl"}));
}

class UnrecognisedBone : public testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(UnrecognisedBone, is_an_error_naming_the_file_and_listing_what_is_accepted) {
  const auto& [file, message] = GetParam();
  try {
    recognise_bone(file);
    FAIL() << file;
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind(file + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
    EXPECT_NE(what.find("accepted bone names: iliac"), std::string::npos) << what;
    EXPECT_NE(what.find("--assign FILE=SEGMENT"), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, UnrecognisedBone,
                         testing::Values(std::pair{"bone07.stl", "no bone recognised"},
                                         std::pair{"femur.stl", "no side (r/right or l/left) for the femur"},
                                         std::pair{"femur_r_l.stl", "both sides named"},
                                         std::pair{"femur_tibia_r.stl", "bones of two segments (femur, tibia)"}));

TEST(BoneNames, overrides_match_the_file_its_name_or_its_stem) {
  const BoneAssignment overrides =
      parse_bone_assignment({"bone07.stl=right_shank", "bone08=Left Foot", "a/b/femur_r.stl=l_thigh", ""});
  EXPECT_EQ(table3_segment_of_file("scan/bone07.stl", overrides), "right_shank");
  EXPECT_EQ(table3_segment_of_file("bone08.wrl", overrides), "left_foot");
  EXPECT_EQ(table3_segment_of_file("a/b/femur_r.stl", overrides), "left_thigh");
  EXPECT_EQ(table3_segment_of_file("c/femur_r.stl", overrides), "right_thigh");
  EXPECT_THROW(parse_bone_assignment({"bone07.stl"}), InputError);
  EXPECT_THROW(parse_bone_assignment({"bone07.stl=arm"}), InputError);
}

// The command line splits a comma-separated --assign (CLI11's delimiter);
// an entry is one file, whose name may hold a comma.
TEST(BoneNames, an_entry_is_one_file_even_with_a_comma_in_its_name) {
  const BoneAssignment overrides = parse_bone_assignment({"scan,2/bone07.stl=right_shank"});
  ASSERT_EQ(overrides.size(), 1u);
  EXPECT_EQ(table3_segment_of_file("scan,2/bone07.stl", overrides), "right_shank");
}

}  // namespace
}  // namespace vakhum
