// vakhum skeleton vrml|assemble|register|table: guide chapter V (full
// lower-limb skeleton from two CT datasets) and §6.4 (Eq. 9, Table 3).
// skeleton align is in skeleton_align_command.cpp.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/assemble_skeleton.h"
#include "vakhum/skeleton/bone_outputs.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/skeleton_vrml.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum::cli {
namespace {

using Paths = std::vector<std::filesystem::path>;

Paths paths_of(const std::vector<std::string>& names) { return Paths(names.begin(), names.end()); }

// The two datasets and C_low->up, as `skeleton vrml` and `assemble` take them.
struct DatasetOptions {
  std::vector<std::string> up, low;
  std::string alignment;
  bool allow_nonrigid = false;
};

void add_dataset_options(CLI::App* command, DatasetOptions& o) {
  command->add_option("--up", o.up, "Bone files of the upper CT dataset (iliac bones, femora, patellae); a folder "
                                    "or .zip stands for the surface files in it")
      ->check(existing_input);
  command->add_option("--low", o.low, "Bone files of the lower CT dataset (tibiae, fibulae, feet); a folder or "
                                      ".zip stands for the surface files in it")
      ->check(existing_input);
  command->add_option("--alignment", o.alignment, "C_low->up: 3 or 4 rows of 4 numbers, mm (docs/alignment-format.md)")
      ->required()
      ->check(existing_input_file);
  command->add_flag("--allow-nonrigid", o.allow_nonrigid,
                    "Accept a C that is not a rotation + translation (refused by default, with its "
                    "orthogonality error ||R^T R - I|| and det R)");
}

void print_table(const RegistrationTable& table, const std::string& subject, bool json) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& segment : table3_segments) {
    const SegmentRegistration* entry = find_registration(table, subject, segment);
    if (entry == nullptr) continue;
    const RigidTransform eq9 = ct_to_kinematics(table, subject, segment);
    if (json) {
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (int i = 0; i < 3; ++i) rows.push_back({eq9.rotation(i, 0), eq9.rotation(i, 1), eq9.rotation(i, 2)});
      out.push_back({{"subject", entry->subject},
                     {"segment", entry->segment},
                     {"pgd_segment", pgd_segment_of(segment)},
                     {"theta_deg", {entry->theta.x(), entry->theta.y(), entry->theta.z()}},
                     {"R_CT", rows},
                     {"d_CT", {eq9.translation.x(), eq9.translation.y(), eq9.translation.z()}}});
      continue;
    }
    std::printf("%s %s (PGD %s): Eq. 9, CT frame -> kinematics reference\n", entry->subject.c_str(),
                entry->segment.c_str(), pgd_segment_of(segment).c_str());
    for (int i = 0; i < 3; ++i) {
      std::printf("  R_CT % .14f % .14f % .14f   d_CT,%c % .6f mm\n", eq9.rotation(i, 0), eq9.rotation(i, 1),
                  eq9.rotation(i, 2), "xyz"[i], eq9.translation[i]);
    }
  }
  if (json) std::cout << out.dump(2) << '\n';
}


void add_vrml_command(CLI::App& skeleton, const Globals& globals, Action& run) {
  struct Options : DatasetOptions {
    std::string output;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* vrml = skeleton.add_subcommand(
      "vrml",
      "The final users' full skeleton (§5.1): one VRML97 file that Inlines each bone file, the lower dataset\n"
      "inside a Transform carrying C, the bone files untouched. Bones that are not VRML are converted into\n"
      "OUT_bones/NAME.wrl next to the output. A non-rigid C (with --allow-nonrigid) is written exactly\n"
      "through scale and scaleOrientation (polar decomposition); a mirroring C cannot be.\n"
      "Example: vakhum skeleton vrml --up femur_r.wrl patella_r.wrl --low tibia_r.wrl --alignment C.txt -o full.wrl");
  add_dataset_options(vrml, *o);
  vrml->add_option("-o,--output", o->output, "Output .wrl")->required();
  vrml->add_flag("--json", o->json, "Print the files written as JSON");
  vrml->callback([o, &globals, &run] {
    run = [o, &globals] {
      check_output(o->output, {.extensions = {".wrl"}});  // before any input is read
      const Alignment alignment = read_alignment(o->alignment);
      const Paths up = mesh_files(paths_of(o->up));
      const Paths low = mesh_files(paths_of(o->low));
      const Paths written = write_skeleton_vrml(up, low, alignment, o->output, {o->allow_nonrigid});
      if (o->json) {
        nlohmann::json files = nlohmann::json::array();
        for (const auto& f : written) files.push_back(f.string());
        std::cout << nlohmann::json{{"output", o->output}, {"written", files}}.dump() << '\n';
      } else {
        note(globals, "wrote " + o->output + " (" + std::to_string(up.size()) + " upper, " +
                          std::to_string(low.size()) + " lower bones)");
      }
    };
  });
}

void add_assemble_command(CLI::App& skeleton, const Globals& globals, Action& run) {
  struct Options : DatasetOptions {
    std::vector<std::string> up_landmarks, low_landmarks;
    std::string output;
    bool ascii = false, mkdir = false, json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* assemble = skeleton.add_subcommand(
      "assemble",
      "Aligned copies (§5.2): each upper bone copied as it is, each lower bone moved by C (D_low->up = C . D_low),\n"
      "into DIR under its own name and format; landmark tables in a CT frame (Table 6 layout) likewise, so that\n"
      "chapter VII's frames of both datasets come out in one frame. Every file, or none.\n"
      "Example: vakhum skeleton assemble --up femur_r.stl --low tibia_r.stl talus_r.stl --alignment C.txt -o aligned/");
  add_dataset_options(assemble, *o);
  assemble->add_option("--up-landmarks", o->up_landmarks,
                       "Landmark tables of the upper dataset in its CT frame, copied as they are")
      ->check(existing_input_file);
  assemble->add_option("--low-landmarks", o->low_landmarks,
                       "Landmark tables of the lower dataset in its CT frame (docs/landmark-tables.md), moved by C")
      ->check(existing_input_file);
  assemble->add_option("-o,--output", o->output, "Output folder (created; its parent must exist unless --mkdir)")
      ->required();
  assemble->add_flag("--ascii", o->ascii, "ASCII output (STL, SURF, PLY) for the moved bones");
  assemble->add_flag("--mkdir", o->mkdir, "Create the missing folders above the output folder");
  assemble->add_flag("--json", o->json, "Print the files written as JSON");
  assemble->callback([o, &globals, &run] {
    run = [o, &globals] {
      check_output_dir(o->output, o->mkdir);  // before any input is read
      const SkeletonFiles files{mesh_files(paths_of(o->up)), mesh_files(paths_of(o->low)), paths_of(o->up_landmarks),
                                paths_of(o->low_landmarks)};
      const Eigen::Matrix4d c = checked_alignment(o->alignment, o->allow_nonrigid, globals);
      const Paths written = assemble_skeleton(files, c, o->output, {o->ascii});
      if (o->json) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& f : written) list.push_back(f.string());
        std::cout << nlohmann::json{{"output", o->output}, {"written", list}}.dump() << '\n';
      } else {
        note(globals, "wrote " + std::to_string(written.size()) + " files to " + o->output);
      }
    };
  });
}

void add_register_command(CLI::App& skeleton, const Globals& globals, Action& run) {
  struct Options {
    std::vector<std::string> meshes, assign;
    std::string registration, subject, output;
    bool ascii = false, json = false, mkdir = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* reg = skeleton.add_subcommand(
      "register",
      "Eq. 9 (§6.4): each bone from its CT frame into the kinematics reference posture, with the Table 3 row\n"
      "of its segment (pelvis: iliac bones, sacrum, L4/L5, coccyx; thigh: femur; patella; shank: tibia,\n"
      "fibula; foot: every foot bone). Bone and side come from the file name (femur_r, r_femur, RightFemur,\n"
      "femur_right, tibia_l ...) or --assign. Each bone is written into DIR under its own name and format.\n"
      "REGISTRATION: Table 3 as the guide prints it, or a TSV (docs/registration-table.md).\n"
      "Example: vakhum skeleton register table3.txt --subject subject006 femur_r.stl tibia_r.stl -o kinematics/");
  reg->add_option("registration", o->registration, "Registration table")->required()->check(existing_input_file);
  reg->add_option("meshes", o->meshes, "Bone files (STL, SURF, VRML, OBJ, PLY); a folder or .zip stands for the surface files in it")
      ->required()
      ->check(existing_input);
  reg->add_option("--subject", o->subject, "Subject of the table (subject006, S6, 6); needed when it has several");
  reg->add_option("--assign", o->assign,
                  "Segment of a file whose name says nothing: FILE=SEGMENT, e.g. bone7.stl=right_shank (several:\n"
                  "comma-separated, or the option repeated)")
      ->delimiter(',');
  reg->add_option("-o,--output", o->output, "Output folder (created; its parent must exist unless --mkdir)")
      ->required();
  reg->add_flag("--ascii", o->ascii, "ASCII output (STL, SURF, PLY)");
  reg->add_flag("--json", o->json, "Print each bone's segments as JSON");
  reg->add_flag("--mkdir", o->mkdir, "Create the missing folders above the output folder");
  reg->callback([o, &globals, &run] {
    run = [o, &globals] {
      // The command line first: --assign and the output folder, before any input is read.
      const BoneAssignment overrides = option_value("--assign", [&] { return parse_bone_assignment(o->assign); });
      check_output_dir(o->output, o->mkdir);
      const Paths meshes = mesh_files(paths_of(o->meshes));
      OutputSet staged;  // every bone, or none
      const Paths at = add_bone_outputs(staged, o->output, meshes);
      const RegistrationTable table = read_registration_table(o->registration);
      const std::string subject = choose_subject(table, o->subject, o->registration);
      const std::vector<BonePlan> plans = plan_bone_registration(table, subject, meshes, overrides);
      const std::vector<PosedBone> bones =
          register_bones(table, subject, meshes, overrides, progress_reporter(globals, "skeleton register"));
      for (std::size_t i = 0; i < bones.size(); ++i) write_mesh(bones[i].mesh, at[i], MeshWriteOptions{o->ascii});
      staged.commit();
      nlohmann::json summary = nlohmann::json::array();
      for (std::size_t i = 0; i < bones.size(); ++i) {
        const std::string output = (std::filesystem::path(o->output) / meshes[i].filename()).string();
        summary.push_back({{"file", meshes[i].string()},
                           {"output", output},
                           {"table3_segment", plans[i].table3_segment},
                           {"pgd_segment", plans[i].pgd_segment}});
        if (!o->json) {
          note(globals, meshes[i].string() + " -> " + output + " (" + plans[i].table3_segment + ", moves with " +
                            plans[i].pgd_segment + ")");
        }
      }
      if (o->json) std::cout << summary.dump(2) << '\n';
    };
  });
}

void add_table_command(CLI::App& skeleton, Action& run) {
  struct Options {
    std::string registration, subject, tsv;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* table_command = skeleton.add_subcommand(
      "table", "R_CT (Eq. 2 of theta_CT) and d_CT of Eq. 9 for each segment of a subject, or the table as TSV.\n"
               "Example: vakhum skeleton table table3.txt --subject subject006");
  table_command->add_option("registration", o->registration, "Registration table")->required()->check(existing_input_file);
  table_command->add_option("--subject", o->subject,
                            "Subject (subject006, S6, 6; needed when the table has several); one the table lacks is\n"
                            "exit 4, with the table's subjects");
  table_command->add_option("--tsv", o->tsv, "Write the whole table as TSV (docs/registration-table.md)");
  table_command->add_flag("--json", o->json, "Machine-readable output");
  table_command->callback([o, &run] {
    run = [o] {
      if (!o->tsv.empty()) check_output(o->tsv);  // before any input is read
      const RegistrationTable table = read_registration_table(o->registration);
      if (!o->tsv.empty() && o->subject.empty()) {
        write_registration_table_tsv(table, o->tsv);
        return;
      }
      const std::string subject = choose_subject(table, o->subject, o->registration);  // before any output
      if (!o->tsv.empty()) write_registration_table_tsv(table, o->tsv);
      print_table(table, subject, o->json);
    };
  });
}

}  // namespace

void add_skeleton_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* skeleton = app.add_subcommand(
      "skeleton", "Full lower-limb skeleton (guide chapter V) and bones into the kinematics frame (§6.4, Eq. 9)");
  skeleton->require_subcommand(1);
  skeleton->fallthrough();
  add_vrml_command(*skeleton, globals, run);
  add_assemble_command(*skeleton, globals, run);
  add_register_command(*skeleton, globals, run);
  add_table_command(*skeleton, run);
  add_skeleton_align_command(*skeleton, globals, run);
}

}  // namespace vakhum::cli
