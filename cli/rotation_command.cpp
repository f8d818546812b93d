// vakhum rotation TX TY TZ: Eq. 2 from the command line.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/geometry/rotation_vector.h"

namespace vakhum::cli {

void add_rotation_command(CLI::App& app, const Globals&, Action& run) {
  struct Options {
    std::vector<double> theta;
    bool radians = false;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "rotation",
      "Prints the rotation matrix R(theta) of Eq. 2 for a rotation vector (degrees, as in URP/DOF rows).\n"
      "Example: vakhum rotation 1.057835 -13.833795 2.395315   (R_URPRTH of §6.2)");
  command->add_option("theta", options->theta, "Rotation vector TX TY TZ (degrees; radians with --rad)")
      ->expected(3)
      ->required();
  command->add_flag("--rad", options->radians, "The rotation vector is in radians");
  command->add_flag("--json", options->json, R"(Print {"rotation":[[r11,r12,r13],[...],[...]]})");
  command->callback([options, &run] {
    run = [options] {
      Eigen::Vector3d theta(options->theta[0], options->theta[1], options->theta[2]);
      if (!options->radians) theta = theta.unaryExpr([](double d) { return degrees_to_radians(d); });
      const Eigen::Matrix3d r = rotation_matrix_from_vector(theta);
      if (options->json) {
        nlohmann::json rows = nlohmann::json::array();
        for (int i = 0; i < 3; ++i) rows.push_back({r(i, 0), r(i, 1), r(i, 2)});
        std::cout << nlohmann::json{{"rotation", rows}}.dump() << '\n';
        return;
      }
      for (int i = 0; i < 3; ++i) {
        std::printf("% .14f % .14f % .14f\n", r(i, 0), r(i, 1), r(i, 2));
      }
    };
  });
}

}  // namespace vakhum::cli
