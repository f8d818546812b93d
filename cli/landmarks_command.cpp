// vakhum landmarks frames|reframe|reorder: guide chapter VII from the command line.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/anatomical_frame_json.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/landmarks/reframe.h"
#include "vakhum/landmarks/reorder.h"
#include "vakhum/landmarks/table_frame.h"

namespace vakhum::cli {
namespace {

// InputError messages begin with the input's name.
template <typename Work>
auto naming_input(const std::string& input, Work work) {
  try {
    return work();
  } catch (const InputError& error) {
    throw InputError(input + ": " + error.what());
  }
}

Protocol choose_protocol(const LandmarkTable& table, const std::string& option) {
  if (option == "virtual") return Protocol::virtual_palpation;
  if (option == "manual") return Protocol::manual_palpation;
  return infer_protocol(table);
}

void print_frames(const std::string& file, const std::string& protocol_option, bool json) {
  const LandmarkTable table = read_landmark_table(file);
  const auto [protocol, frames] = naming_input(file, [&] {
    const Protocol chosen = choose_protocol(table, protocol_option);
    return std::pair{chosen, anatomical_frames(table, chosen)};
  });
  if (json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const AnatomicalFrame& frame : frames) list.push_back(anatomical_frame_json(frame));
    std::cout << nlohmann::ordered_json{{"file", file}, {"protocol", std::string(protocol_name(protocol))}, {"frames", list}}.dump(2)
              << '\n';
    return;
  }
  std::printf("%s: %s palpation, %zu anatomical frames (Eq. 10-12, §7.3 summary)\n", file.c_str(),
              std::string(protocol_name(protocol)).c_str(), frames.size());
  std::printf("axes X, Y, Z are the columns of Rot_AF, in the table's frame; origin in mm\n");
  for (const AnatomicalFrame& frame : frames) {
    const Eigen::Matrix3d& r = frame.anatomical_to_table.rotation;
    std::string text = frame.segment + "  " + frame.description + ", body " + std::to_string(frame.body) + "\n";
    const auto line = [&text](const char* label, const Eigen::Vector3d& v, int decimals) {
      text += "  ";
      text += label;
      for (int k = 0; k < 3; ++k) {
        text += ' ';
        if (v[k] >= 0) text += ' ';
        append_fixed(text, v[k], decimals);
      }
      text += '\n';
    };
    line("origin", frame.anatomical_to_table.translation, 6);
    line("X     ", r.col(0), 9);
    line("Y     ", r.col(1), 9);
    line("Z     ", r.col(2), 9);
    std::fputs(text.c_str(), stdout);
  }
}

void write_table(const LandmarkTable& table, const std::string& output) {
  if (output.empty()) {
    std::cout << format_landmark_table(table) << std::flush;
  } else {
    write_landmark_table(table, output);
  }
}

// What a landmarks command takes.
struct LandmarksOptions {
  std::string file;
  std::string global;
  std::string output;
  std::string protocol;
  bool json = false;
};

void add_protocol_option(CLI::App* command, std::string& protocol) {
  command
      ->add_option("--protocol", protocol,
                   "virtual: landmarks in one CT global frame, 9 bodies (Table 6), thigh built on FH;\n"
                   "manual: technical frames of a PGD file, 7 bodies with an S column (Table 4), thigh\n"
                   "built on the status-2 AC. Default: inferred from the table's layout (no S column with\n"
                   "bodies 8-9 or patella landmarks -> virtual; S column, bodies 1-7 -> manual).\n"
                   "Example: --protocol manual")
      ->check(CLI::IsMember({"virtual", "manual"}));
}

void add_frames_command(CLI::App& landmarks, Action& run) {
  auto o = std::make_shared<LandmarksOptions>();
  CLI::App* frames = landmarks.add_subcommand(
      "frames", "Origin and axes X, Y, Z (the columns of Rot_AF, Eq. 10-12 and the §7.3 recipes) of every\n"
                "segment's anatomical frame, in the table's frame.\n"
                "Examples: vakhum landmarks frames table6.tsv\n"
                "          vakhum landmarks frames table4.tsv --protocol manual --json");
  frames->add_option("table", o->file, "Landmark table (TSV or printed layout), e.g. table6.tsv")
      ->required()
      ->check(existing_input_file);
  add_protocol_option(frames, o->protocol);
  frames->add_flag("--json", o->json,
                   R"(Machine-readable output: {"file":..,"protocol":..,"frames":[{"segment":"IPELVI",)"
                   "\n"
                   R"("description":"pelvis","body":1,"origin":[x,y,z],"x":[..],"y":[..],"z":[..]},..]}, e.g. --json)");
  frames->callback([o, &run] { run = [o] { print_frames(o->file, o->protocol, o->json); }; });
}

void add_reframe_command(CLI::App& landmarks, Action& run) {
  auto o = std::make_shared<LandmarksOptions>();
  CLI::App* reframe = landmarks.add_subcommand(
      "reframe", "Every landmark re-expressed in its segment's anatomical frame, p_AF = Rot_AF^T (p - origin):\n"
                 "Table 6 -> Table 7 (virtual palpation), Table 4 -> Table 5 (manual palpation). N, Name, B\n"
                 "and S are kept. Writes the canonical TSV to stdout, or to -o.\n"
                 "Examples: vakhum landmarks reframe table6.tsv -o table7.tsv\n"
                 "          vakhum landmarks reframe table4.tsv --protocol manual > table5.tsv");
  reframe->add_option("table", o->file, "Landmark table (TSV or printed layout), e.g. table6.tsv")
      ->required()
      ->check(existing_input_file);
  add_protocol_option(reframe, o->protocol);
  reframe->add_option("-o,--output", o->output,
                      "Output TSV, written atomically (default: stdout), e.g. -o table7.tsv");
  reframe->callback([o, &run] {
    run = [o] {
      if (!o->output.empty()) check_output(o->output);  // before any input is read
      const LandmarkTable table = read_landmark_table(o->file);
      write_table(naming_input(o->file, [&] { return reframe_landmarks(table, choose_protocol(table, o->protocol)); }),
                  o->output);
    };
  });
}

void add_reorder_command(CLI::App& landmarks, const Globals& globals, Action& run) {
  auto o = std::make_shared<LandmarksOptions>();
  CLI::App* reorder = landmarks.add_subcommand(
      "reorder", "Table 7 -> Table 8: a virtual-palpation table in anatomical frames reordered into the 7-body\n"
                 "layout of Table 4 with an S column (status 1 measured, 0 midpoint of the two previous rows,\n"
                 "2 a neighbouring segment's landmark in this frame). IS2 and IPY are 0 0 0 when the table\n"
                 "has none, as in Table 8. Status-2 rows need --global; without it they are left out.\n"
                 "The frame of each table is checked (each body's anatomical frame built from its own landmarks\n"
                 "is the identity in a Table 7, not in a Table 6): swapped tables are exit 4, naming the file.\n"
                 "Examples: vakhum landmarks reorder table7.tsv --global table6.tsv -o table8.tsv\n"
                 "          vakhum landmarks reorder table7.tsv");
  reorder->add_option("table", o->file, "The table in anatomical frames (Table 7 layout), e.g. table7.tsv")
      ->required()
      ->check(existing_input_file);
  reorder->add_option("--global", o->global,
                      "The same subject in the CT global frame (Table 6 layout), for the status-2 rows\n"
                      "(thigh ME, LE in the shank frame; shank MM, LM in the foot frame), e.g. --global table6.tsv")
      ->check(existing_input_file);
  reorder->add_option("-o,--output", o->output,
                      "Output TSV, written atomically (default: stdout), e.g. -o table8.tsv");
  reorder->callback([o, &globals, &run] {
    run = [o, &globals] {
      if (!o->output.empty()) check_output(o->output);  // before any input is read
      const LandmarkTable anatomical = read_landmark_table(o->file);
      // Each file named in its own error: a Table 6 as the input, a Table 7 as --global.
      require_landmark_frame(anatomical, LandmarkFrame::anatomical, o->file);
      if (o->global.empty()) {
        const LandmarkTable result = naming_input(o->file, [&] { return reorder_to_manual_layout(anatomical); });
        note(globals,
             "note: no --global table: the status-2 rows (neighbours' landmarks, Table 8 rows 32-34, 43-45, 64-66, "
             "75-77) are left out");
        write_table(result, o->output);
        return;
      }
      const LandmarkTable global = read_landmark_table(o->global);
      require_landmark_frame(global, LandmarkFrame::global, o->global);
      write_table(naming_input(o->file + " (--global " + o->global + ")",
                               [&] { return reorder_to_manual_layout(anatomical, &global); }),
                  o->output);
    };
  });
}

}  // namespace

void add_landmarks_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* landmarks = app.add_subcommand(
      "landmarks", "Landmark tables and anatomical frames (guide chapter VII). Tables are TSV with the\n"
                   "columns N Name B [S] X Y Z, or the tables as printed in the guide (Tables 4, 6, 7, 8).");
  landmarks->require_subcommand(1);
  add_frames_command(*landmarks, run);
  add_reframe_command(*landmarks, run);
  add_reorder_command(*landmarks, globals, run);
}

}  // namespace vakhum::cli
