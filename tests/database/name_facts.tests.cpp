#include "vakhum/database/name_facts.h"

#include <gtest/gtest.h>

#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "vakhum/skeleton/bone_names.h"

namespace vakhum {
namespace {

// The facts as "field=value" words in the order of the header, the unknown
// words as [a][b]: "section=vakhum_stl bone=femur side=right unknown_words=[x]".
template <typename T>
void print_field(std::ostream& out, const char* name, const std::optional<T>& value) {
  if (value) out << (out.tellp() > 0 ? " " : "") << name << '=' << std::boolalpha << *value;
}

std::string describe(const NameFacts& f) {
  std::ostringstream out;
  print_field(out, "section", f.section);
  print_field(out, "subject", f.subject);
  print_field(out, "registered_to", f.registered_to);
  print_field(out, "task", f.task);
  print_field(out, "direction", f.direction);
  print_field(out, "trial", f.trial);
  print_field(out, "bone", f.bone);
  print_field(out, "table2_bone", f.table2_bone);
  print_field(out, "side", f.side);
  print_field(out, "resolution", f.resolution);
  print_field(out, "level", f.level);
  print_field(out, "dataset", f.dataset);
  print_field(out, "sequence", f.sequence);
  print_field(out, "smoothed", f.smoothed);
  print_field(out, "simulation", f.simulation);
  print_field(out, "role", f.role);
  print_field(out, "document", f.document);
  if (!f.unknown_words.empty()) {
    out << (out.tellp() > 0 ? " " : "") << "unknown_words=";
    for (const std::string& w : f.unknown_words) out << '[' << w << ']';
  }
  return out.str();
}

struct NamedPath {
  const char* path;
  const char* kind;
  const char* facts;  // as describe() writes them
};

void PrintTo(const NamedPath& c, std::ostream* out) { *out << '"' << c.path << "\" kind \"" << c.kind << '"'; }

class NameFactsOf : public testing::TestWithParam<NamedPath> {};

TEST_P(NameFactsOf, a_path_gives_exactly_the_facts_its_names_give) {
  const NamedPath& c = GetParam();
  EXPECT_EQ(describe(name_facts(c.path, c.kind)), c.facts) << c.path;
}

// Every example of the guide, in the guide's order.
INSTANTIATE_TEST_SUITE_P(
    NameFactsOfTheGuidesExamples, NameFactsOf,
    testing::Values(
        // chapter I, the DOC section
        NamedPath{"DOC/VAKHUM-0-How-To-Use", "", "section=doc document=0"},
        NamedPath{"DOC/VAKHUM-1-Data_Collection_Procedure.pdf", "", "section=doc document=1"},
        NamedPath{"DOC/VAKHUM-2-Landmarks_Palpation.pdf", "", "section=doc document=2"},
        NamedPath{"DOC/VAKHUM-3-Frame_Convention.pdf", "", "section=doc document=3"},
        NamedPath{"DOC/VAKHUM-4-PGD_File_Structure.pdf", "", "section=doc document=4"},
        // chapter I, the DATA section
        NamedPath{"DATA/vakhum_dicom", "", "section=vakhum_dicom"},
        NamedPath{"DATA/vakhum_landmarks", "", "section=vakhum_landmarks"},
        NamedPath{"DATA/vakhum_stl", "", "section=vakhum_stl"},
        NamedPath{"DATA/vakhum_surf", "", "section=vakhum_surf"},
        NamedPath{"DATA/vakhum_vrml", "", "section=vakhum_vrml"},
        NamedPath{"DATA/vakhum_fem", "", "section=vakhum_fem"},
        NamedPath{"DATA/vakhum_pgd_invivo", "", "section=vakhum_pgd_invivo smoothed=false"},
        NamedPath{"DATA/vakhum_pgd_register", "", "section=vakhum_pgd_register"},
        NamedPath{"DATA/vakhum_simulation", "", "section=vakhum_simulation"},
        // vakhum_landmarks: "...alignment", "...landmarks", right and left files
        NamedPath{"DATA/vakhum_landmarks/subj006.zip/vakhum_subj006alignment.txt", "",
                  "section=vakhum_landmarks subject=subject006 role=alignment"},
        NamedPath{"DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_right.txt", "",
                  "section=vakhum_landmarks subject=subject006 side=right role=landmarks"},
        NamedPath{"DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_left.txt", "",
                  "section=vakhum_landmarks subject=subject006 side=left role=landmarks"},
        // vakhum_stl/surf/vrml: one bone in full, medium and small resolutions
        NamedPath{"DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl", "",
                  "section=vakhum_stl subject=subject006 bone=femur table2_bone=Femur side=right resolution=full"},
        NamedPath{"DATA/vakhum_surf/subj006_femur_r_medium.zip/femur_r.surf", "",
                  "section=vakhum_surf subject=subject006 bone=femur table2_bone=Femur side=right resolution=medium"},
        NamedPath{"DATA/vakhum_vrml/subj006_femur_r_small.zip/femur_r.wrl", "",
                  "section=vakhum_vrml subject=subject006 bone=femur table2_bone=Femur side=right resolution=small"},
        // vakhum_pgd_invivo: "data are not smoothed"; walking, cycling, stair climbing
        NamedPath{"DATA/vakhum_pgd_invivo/subj006.zip/vakhum_subj006cycling.pgd", "",
                  "section=vakhum_pgd_invivo subject=subject006 task=cycling smoothed=false"},
        NamedPath{"DATA/vakhum_pgd_invivo/subj006.zip/vakhum_subj006_stair_climbing.pgd", "",
                  "section=vakhum_pgd_invivo subject=subject006 task=stair_climbing smoothed=false"},
        // vakhum_pgd_register: "vakhum_subj006-025jump.pgd", raw and smoothed folders
        NamedPath{"vakhum_subj006-025jump.pgd", "", "subject=subject006 registered_to=subject025 task=jump"},
        NamedPath{"DATA/vakhum_pgd_register/subj006-025.zip/raw/vakhum_subj006-025jump.pgd", "",
                  "section=vakhum_pgd_register subject=subject006 registered_to=subject025 task=jump smoothed=false"},
        NamedPath{"DATA/vakhum_pgd_register/subj006-025.zip/smoothed/vakhum_subj006-025jump.pgd", "",
                  "section=vakhum_pgd_register subject=subject006 registered_to=subject025 task=jump smoothed=true"},
        NamedPath{
            "DATA/vakhum_pgd_register/subj006-025.zip/non-smoothed/vakhum_subj006-025walking.pgd", "",
            "section=vakhum_pgd_register subject=subject006 registered_to=subject025 task=walking smoothed=false"},
        // vakhum_simulation: HANIMsimulation/, "...seg", "...bon", "...sm"
        NamedPath{"DATA/vakhum_simulation/subj006.zip/HANIMsimulation/vakhum_subj006walking_bon_sm.wrl", "",
                  "section=vakhum_simulation subject=subject006 task=walking smoothed=true simulation=bon"},
        NamedPath{"DATA/vakhum_simulation/subj006.zip/HANIMsimulation/vakhum_subj006walking_seg.wrl", "",
                  "section=vakhum_simulation subject=subject006 task=walking smoothed=false simulation=seg"},
        NamedPath{"DATA/vakhum_simulation/subj006.zip/HANIMsimulation/vakhum_subj006walking_seg_sm.wrl", "",
                  "section=vakhum_simulation subject=subject006 task=walking smoothed=true simulation=seg"},
        // chapter II, Table 1: dataset1 (up), dataset2 (low), sequence1..3
        NamedPath{"DATA/vakhum_dicom/subj006_dataset1_sequence1.zip", "",
                  "section=vakhum_dicom subject=subject006 dataset=1 sequence=1"},
        NamedPath{"DATA/vakhum_dicom/subj006_dataset2_sequence3.zip", "",
                  "section=vakhum_dicom subject=subject006 dataset=2 sequence=3"},
        NamedPath{"DATA/vakhum_dicom/subj006/up/sequence2.zip", "",
                  "section=vakhum_dicom subject=subject006 dataset=1 sequence=2"},
        NamedPath{"DATA/vakhum_dicom/subj006/low/sequence2.zip", "",
                  "section=vakhum_dicom subject=subject006 dataset=2 sequence=2"},
        // chapter IV: "the left femur of the dataset subj006", levels 1 to 6; Figure 5
        NamedPath{"DATA/vakhum_fem/subj006.zip/femur_l/femur_l_level1.neu", "",
                  "section=vakhum_fem subject=subject006 bone=femur table2_bone=Femur side=left level=1"},
        NamedPath{"DATA/vakhum_fem/subj006.zip/femur_l/femur_l_level6.neu", "",
                  "section=vakhum_fem subject=subject006 bone=femur table2_bone=Femur side=left level=6"},
        NamedPath{"DATA/vakhum_fem/subj006.zip/subj006_pelvis_r_refinement3.cdb", "",
                  "section=vakhum_fem subject=subject006 bone=pelvis table2_bone=Iliac bone side=right level=3"},
        // §6.4: "VAKHUM_subject006-025_walking3"
        NamedPath{"VAKHUM_subject006-025_walking3", "",
                  "subject=subject006 registered_to=subject025 task=walking trial=3"},
        // the bundled example trial (README)
        NamedPath{"data/example/vakhum_example-walking.pgd", "", "task=walking unknown_words=[example]"}));

INSTANTIATE_TEST_SUITE_P(
    NameFactsOfEverySubjectSpelling, NameFactsOf,
    testing::Values(
        NamedPath{"subj006.zip", "", "subject=subject006"}, NamedPath{"subject006", "", "subject=subject006"},
        NamedPath{"Subject006", "", "subject=subject006"}, NamedPath{"VAKHUM_subject006", "", "subject=subject006"},
        NamedPath{"VAKHUMsubject006", "", "subject=subject006"}, NamedPath{"subject_006", "", "subject=subject006"},
        NamedPath{"subj6", "", "subject=subject006"}, NamedPath{"SUBJ025", "", "subject=subject025"},
        NamedPath{"subj006-025", "", "subject=subject006 registered_to=subject025"},
        NamedPath{"subject006-025", "", "subject=subject006 registered_to=subject025"},
        NamedPath{"Subject_006-025", "", "subject=subject006 registered_to=subject025"},
        // only '-' joins the registered pair
        NamedPath{"subj006_025", "", "subject=subject006 unknown_words=[025]"}));

INSTANTIATE_TEST_SUITE_P(
    NameFactsOfEveryTaskSpelling, NameFactsOf,
    testing::Values(
        NamedPath{"subj006walking.pgd", "", "subject=subject006 task=walking"},
        NamedPath{"subj006_walk.pgd", "", "subject=subject006 task=walking"},
        NamedPath{"walking3.pgd", "", "task=walking trial=3"}, NamedPath{"walk_2.pgd", "", "task=walking trial=2"},
        NamedPath{"walking_trial4.pgd", "", "task=walking trial=4"}, NamedPath{"jump.pgd", "", "task=jump"},
        NamedPath{"Jumping2.pgd", "", "task=jump trial=2"}, NamedPath{"cycling.pgd", "", "task=cycling"},
        NamedPath{"stair.pgd", "", "task=stair_climbing"}, NamedPath{"stairs.pgd", "", "task=stair_climbing"},
        NamedPath{"stairclimbing.pgd", "", "task=stair_climbing"},
        NamedPath{"StairClimbing.pgd", "", "task=stair_climbing"},
        NamedPath{"stair_climbing_2.pgd", "", "task=stair_climbing trial=2"},
        NamedPath{"stairs_up.pgd", "", "task=stair_climbing direction=up"},
        NamedPath{"stair-down.pgd", "", "task=stair_climbing direction=down"},
        NamedPath{"Stairs Up 2.pgd", "", "task=stair_climbing direction=up trial=2"},
        NamedPath{"upstairs.pgd", "", "task=stair_climbing direction=up"},
        NamedPath{"downstairs.pgd", "", "task=stair_climbing direction=down"},
        NamedPath{"DATA/vakhum_pgd_invivo/vakhum_subj006_up.pgd", "",
                  "section=vakhum_pgd_invivo subject=subject006 task=stair_climbing direction=up smoothed=false"},
        NamedPath{"vakhum_subj006_down.pgd", "pgd", "subject=subject006 task=stair_climbing direction=down"},
        NamedPath{"sit-to-stand.pgd", "", "task=sit_to_stand"},
        NamedPath{"sit_to_stand3.pgd", "", "task=sit_to_stand trial=3"},
        NamedPath{"sit_to_stand_3.pgd", "", "task=sit_to_stand trial=3"},
        NamedPath{"sittostand.pgd", "", "task=sit_to_stand"}, NamedPath{"SitToStand.pgd", "", "task=sit_to_stand"},
        NamedPath{"sts_2.pgd", "", "task=sit_to_stand trial=2"},
        // other tasks: the word after the subject, verbatim, in a kinematics context
        NamedPath{"DATA/vakhum_pgd_register/vakhum_subj006-025running.pgd", "",
                  "section=vakhum_pgd_register subject=subject006 registered_to=subject025 task=running"},
        NamedPath{"VAKHUM_subject006-025_Kicking2", "pgd",
                  "subject=subject006 registered_to=subject025 task=kicking trial=2"},
        NamedPath{"vakhum_subj006-025running.pgd", "",
                  "subject=subject006 registered_to=subject025 unknown_words=[running]"},
        // "up" is no direction of another task
        NamedPath{"vakhum_subj006_jump_up.pgd", "pgd", "subject=subject006 task=jump unknown_words=[up]"}));

INSTANTIATE_TEST_SUITE_P(
    NameFactsOfEveryBoneSpelling, NameFactsOf,
    testing::Values(
        NamedPath{"femur_r.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"r_femur.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"rfemur.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"RFEMUR.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"right femur.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"femurR.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"FEMURR.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"RightFemur.stl", "", "bone=femur table2_bone=Femur side=right"},
        NamedPath{"ltibia.stl", "", "bone=tibia table2_bone=Tibia side=left"},
        NamedPath{"LeftTibia.wrl.gz", "", "bone=tibia table2_bone=Tibia side=left"},
        NamedPath{"tibia_fibula_r.stl", "", "bone=tibia table2_bone=Tibia side=right"},
        NamedPath{"femur.stl", "", "bone=femur table2_bone=Femur"},
        // Table 2, row by row
        NamedPath{"L4.stl", "", "bone=L4 table2_bone=L4, L5"}, NamedPath{"L5.stl", "", "bone=L5 table2_bone=L4, L5"},
        NamedPath{"coccyx.stl", "", "bone=coccyx table2_bone=Coccyx"},
        NamedPath{"sacrum.stl", "", "bone=sacrum table2_bone=Sacrum"},
        NamedPath{"iliac_bone_r.stl", "", "bone=iliac table2_bone=Iliac bone side=right"},
        NamedPath{"fabela_l.stl", "", "bone=fabella table2_bone=Fabela side=left"},
        NamedPath{"patella_r.stl", "", "bone=patella table2_bone=Patella side=right"},
        NamedPath{"fibula_l.stl", "", "bone=fibula table2_bone=Fibula side=left"},
        NamedPath{"talus_r.stl", "", "bone=talus table2_bone=Talus side=right"},
        NamedPath{"calcaneus_r.stl", "", "bone=calcaneus table2_bone=Calcaneus side=right"},
        NamedPath{"navicular_l.stl", "", "bone=navicular table2_bone=Navicular side=left"},
        NamedPath{"cuboid_l.stl", "", "bone=cuboid table2_bone=Cuboid side=left"},
        NamedPath{"cuneiform2_r.stl", "", "bone=cuneiform table2_bone=Cuneiforms (1 to 3) side=right"},
        NamedPath{"metatarsal3_l.stl", "", "bone=metatarsal table2_bone=Metatarsal bones (1 to 5) side=left"},
        NamedPath{"proximal_phalanx_a_r.stl", "", "bone=phalanx table2_bone=Proximal phalanx (a) side=right"},
        NamedPath{"proximal_phalanx_b_r.stl", "", "bone=phalanx table2_bone=Proximal phalanx (b) side=right"},
        NamedPath{"medium_phalanx_r.stl", "", "bone=phalanx table2_bone=Medium phalanx side=right"},
        NamedPath{"medium_phalanx_r_full.stl", "",
                  "bone=phalanx table2_bone=Medium phalanx side=right resolution=full"},
        NamedPath{"distal_phalanx_l.stl", "", "bone=phalanx table2_bone=Distal phalanx side=left"},
        NamedPath{"full_digital_ray_r_medium.stl", "",
                  "bone=ray table2_bone=Full digital ray side=right resolution=medium"},
        NamedPath{"sesamoid_bone_r.stl", "", "bone=sesamoid table2_bone=Sesamoid bone side=right"},
        NamedPath{"trigon_bone_l.stl", "", "bone=trigon table2_bone=Trigon bone side=left"},
        NamedPath{"foot_r_small.stl", "", "bone=foot table2_bone=Foot side=right resolution=small"},
        NamedPath{"prosthetic_hip_cup_r.stl", "", "bone=iliac table2_bone=Prosthetic hip cup side=right"},
        NamedPath{"prosthetic_femoral_component_l.stl", "",
                  "bone=femur table2_bone=Prosthetic femoral component side=left"},
        NamedPath{"surgical_pin_l.stl", "", "table2_bone=Surgical pin side=left"},
        NamedPath{"medium_femur_r.stl", "", "bone=femur table2_bone=Femur side=right resolution=medium"},
        NamedPath{"femur_r_full_resolution.stl", "", "bone=femur table2_bone=Femur side=right resolution=full"}));

INSTANTIATE_TEST_SUITE_P(
    NameFactsOfEveryNumberedSpelling, NameFactsOf,
    testing::Values(NamedPath{"dataset1", "", "dataset=1"}, NamedPath{"dataset2", "", "dataset=2"},
                    NamedPath{"dataset_2", "", "dataset=2"}, NamedPath{"Dataset-1", "", "dataset=1"},
                    NamedPath{"dataset_up", "", "dataset=1"}, NamedPath{"dataset_low", "", "dataset=2"},
                    NamedPath{"subj006_upper.zip", "ct", "subject=subject006 dataset=1"},
                    NamedPath{"subj006_lower.zip", "ct", "subject=subject006 dataset=2"},
                    NamedPath{"sequence2", "", "sequence=2"}, NamedPath{"seq2", "", "sequence=2"},
                    NamedPath{"sequence_2", "", "sequence=2"}, NamedPath{"Sequence 3", "", "sequence=3"},
                    NamedPath{"dataset1sequence2", "", "dataset=1 sequence=2"},
                    NamedPath{"femur_l_level3.neu", "", "bone=femur table2_bone=Femur side=left level=3"},
                    NamedPath{"femur_l_lev3.neu", "", "bone=femur table2_bone=Femur side=left level=3"},
                    NamedPath{"femur_l_level_3.neu", "", "bone=femur table2_bone=Femur side=left level=3"},
                    NamedPath{"DATA/vakhum_fem/femur_l_l3.neu", "",
                              "section=vakhum_fem bone=femur table2_bone=Femur side=left level=3"},
                    NamedPath{
                        "DATA/vakhum_fem/femur_l_3_materials.ans", "",
                        "section=vakhum_fem bone=femur table2_bone=Femur side=left level=3 unknown_words=[materials]"},
                    NamedPath{"femur_l_3.neu", "fe", "bone=femur table2_bone=Femur side=left level=3"},
                    NamedPath{"femurL3.neu", "fe", "bone=femur table2_bone=Femur level=3"},
                    NamedPath{"DATA/vakhum_fem/subj006.zip/femur_l/2.neu", "",
                              "section=vakhum_fem subject=subject006 bone=femur table2_bone=Femur side=left level=2"}));

// What is not read, and why (docs/database-layout.md).
INSTANTIATE_TEST_SUITE_P(
    NameFactsOfNamesThatSayLess, NameFactsOf,
    testing::Values(
        // a DICOM UID names nothing; the archive around it still does
        NamedPath{"1.2.840.113619.2.55.3.2831164355.31.1052736362.1.dcm", "", ""},
        NamedPath{"DATA/vakhum_dicom/subj006_dataset1_sequence2.zip/1.2.840.113619.2.55.3.2831164355.31.1052736362.1",
                  "", "section=vakhum_dicom subject=subject006 dataset=1 sequence=2"},
        NamedPath{"", "", ""}, NamedPath{"/", "", ""}, NamedPath{"./DATA/", "", ""},
        // "l3" and "_3_" are FE levels in an FE context only
        NamedPath{"femur_l3.stl", "", "bone=femur table2_bone=Femur unknown_words=[l3]"},
        NamedPath{"femur_r_3.stl", "", "bone=femur table2_bone=Femur side=right unknown_words=[3]"},
        NamedPath{"walking_l3.pgd", "", "task=walking unknown_words=[l3]"},
        // L4 and L5 stay vertebrae, also in the FE section, unless another bone is named
        NamedPath{"DATA/vakhum_fem/L4.neu", "", "section=vakhum_fem bone=L4 table2_bone=L4, L5"},
        NamedPath{"DATA/vakhum_fem/L5_2.neu", "", "section=vakhum_fem bone=L5 table2_bone=L4, L5 level=2"},
        NamedPath{"DATA/vakhum_fem/femur_l4.neu", "", "section=vakhum_fem bone=femur table2_bone=Femur level=4"},
        NamedPath{"femur_l4.stl", "", "unknown_words=[femur][l4]"},
        // out of range numbers are no facts
        NamedPath{"dataset3", "", "unknown_words=[dataset3]"},
        NamedPath{"femur_r_level7.neu", "fe", "bone=femur table2_bone=Femur side=right unknown_words=[level7]"},
        NamedPath{"DATA/vakhum_fem/femur_r_7.neu", "",
                  "section=vakhum_fem bone=femur table2_bone=Femur side=right unknown_words=[7]"},
        // two bones of two segments, two sides: no bone, no side
        NamedPath{"femur_tibia_r.stl", "", "unknown_words=[femur][tibia][r]"},
        NamedPath{"femur_r_l.stl", "", "unknown_words=[femur][r][l]"},
        // up/low/upper/lower outside a CT context, "down" in one
        NamedPath{"subj006_up.zip", "", "subject=subject006 unknown_words=[up]"},
        NamedPath{"subj006_low.stl", "mesh", "subject=subject006 unknown_words=[low]"},
        NamedPath{"subj006_down.zip", "ct", "subject=subject006 unknown_words=[down]"},
        // role words count in a landmarks context only
        NamedPath{"trial_landmarks.csv", "pgd", "unknown_words=[trial][landmarks]"},
        NamedPath{"subj006_landmarks_r.txt", "landmarks", "subject=subject006 side=right role=landmarks"},
        // a word glued to a subject number outside a kinematics context
        NamedPath{"subj006xyz.stl", "", "subject=subject006 unknown_words=[xyz]"}));

INSTANTIATE_TEST_SUITE_P(
    NameFactsOfDeeperAndShallowerNames, NameFactsOf,
    testing::Values(
        // the deeper component wins
        NamedPath{"subj006_walking.zip/subj025_jump.pgd", "", "subject=subject025 task=jump"},
        NamedPath{"smoothed/raw/walking.pgd", "", "task=walking smoothed=false"},
        NamedPath{"DATA/vakhum_pgd_invivo/x.zip/smoothed/walking.pgd", "",
                  "section=vakhum_pgd_invivo task=walking smoothed=true"},
        // facts of shallower components stay, unknown words are the last component's
        NamedPath{"DATA/vakhum_stl/subj006_femur_r_medium_foo.zip/bar.stl", "",
                  "section=vakhum_stl subject=subject006 bone=femur table2_bone=Femur side=right resolution=medium "
                  "unknown_words=[bar]"},
        // the kind decides the context over the section
        NamedPath{"DATA/vakhum_dicom/subj006_up.pgd", "pgd",
                  "section=vakhum_dicom subject=subject006 task=stair_climbing direction=up"},
        NamedPath{"DATA/vakhum_dicom/subj006_up.zip", "", "section=vakhum_dicom subject=subject006 dataset=1"},
        // Windows separators
        NamedPath{"DATA\\vakhum_stl\\femur_r.stl", "", "section=vakhum_stl bone=femur table2_bone=Femur side=right"},
        // a HANIMsimulation folder is a kinematics context
        NamedPath{"x.zip/HANIMsimulation/subj006_up_bon.wrl", "",
                  "subject=subject006 task=stair_climbing direction=up smoothed=false simulation=bon"}));

TEST(NameFacts, never_throws_on_odd_names) {
  for (const char* path : {"",
                           "/",
                           "//",
                           "\\\\",
                           ".",
                           "..",
                           "../..",
                           "....",
                           ".zip",
                           "a..b",
                           "-",
                           "_-_",
                           "subj",
                           "subject",
                           "subj-",
                           "subj006-",
                           "subj006--025",
                           "subj99999999999999999999",
                           "walking99999999999999",
                           "dataset99999999999",
                           "level-3",
                           "l",
                           "l0",
                           "l9",
                           "0",
                           "00000",
                           "VAKHUM-",
                           "VAKHUM-9999-",
                           "VAKHUM--x",
                           "sit_to",
                           "stair_",
                           "\t\n",
                           "ÉÀü.stl",
                           "\xff\xfe.pgd"}) {
    EXPECT_NO_THROW(name_facts(path)) << path;
    EXPECT_NO_THROW(name_facts(path, "fe")) << path;
    EXPECT_NO_THROW(name_facts(path, "ct")) << path;
    EXPECT_NO_THROW(name_facts(path, "pgd")) << path;
  }
}

TEST(NameFacts, extensions_and_the_word_vakhum_are_never_unknown_words) {
  EXPECT_TRUE(name_facts("vakhum_femur_r.wrl.gz").unknown_words.empty());
  EXPECT_TRUE(name_facts("VAKHUM.stl").unknown_words.empty());
  EXPECT_EQ(name_facts("foo.xyz").unknown_words, std::vector<std::string>{"foo"});
}

TEST(BoneNamesFindBone, reads_the_names_recognise_bone_reads_without_throwing) {
  EXPECT_EQ(find_bone("femur_r")->bone, "femur");
  EXPECT_EQ(find_bone("femur_r")->side, BodySide::right);
  EXPECT_EQ(find_bone("LeftTibia")->side, BodySide::left);
  EXPECT_EQ(find_bone("L4")->bone, "L4");
  EXPECT_FALSE(find_bone("bone07").has_value());
  EXPECT_FALSE(find_bone("femur_tibia_r").has_value());
  EXPECT_FALSE(find_bone("femur_r_l").has_value());
  // a sided bone without a side: found, with no side (recognise_bone throws)
  EXPECT_EQ(find_bone("femur")->side, BodySide::none);
  EXPECT_THROW(recognise_bone("femur.stl"), std::exception);
}

TEST(BoneNamesFindBone, a_side_glued_to_a_bone_word_is_read_by_both) {
  for (const char* name : {"rfemur", "RFEMUR", "femurr", "FEMURR", "rightfemur", "femurright", "rtfemur"}) {
    ASSERT_TRUE(find_bone(name).has_value()) << name;
    EXPECT_EQ(find_bone(name)->bone, "femur") << name;
    EXPECT_EQ(find_bone(name)->side, BodySide::right) << name;
    EXPECT_EQ(table3_segment_of(recognise_bone(std::string(name) + ".stl")), "right_thigh") << name;
  }
  EXPECT_EQ(table3_segment_of(recognise_bone("lfoot.stl")), "left_foot");
  EXPECT_EQ(table3_segment_of(recognise_bone("rmetatarsal1.stl")), "right_foot");
  // a bone word is never split: "tibial" is the tibia, with no side
  EXPECT_EQ(find_bone("tibial")->side, BodySide::none);
  EXPECT_FALSE(find_bone("ship").has_value());
}

}  // namespace
}  // namespace vakhum
