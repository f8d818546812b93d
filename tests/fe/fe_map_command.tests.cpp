// `vakhum fe map` driven as a user drives it: a DICOM folder written with
// GDCM (synthetic_ct.h), an Abaqus mesh, the exit codes of the CLI.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../imaging/synthetic_ct.h"
#include "../test_support/scratch.h"
#include "vakhum/fe/fe_mesh_io.h"

namespace vakhum {
namespace {

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// One hexa8 box [x0, x1] x [-4, 4] x [10, 20] mm.
FeMesh box_mesh(double x0, double x1) {
  FeMesh mesh;
  const double y0 = -4, y1 = 4, z0 = 10, z1 = 20;
  mesh.nodes = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  FeElement element;
  element.id = 1;
  for (std::uint32_t k = 0; k < 8; ++k) {
    mesh.node_ids.push_back(k + 1);
    element.nodes.push_back(k);
  }
  mesh.elements.push_back(element);
  return mesh;
}

class FeMapCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_synthetic_series(scratch / "ct", test::new_study(), {test::positions(0, 30, 1)});
    write_fe_mesh(box_mesh(-4, 4), scratch / "core.inp");
  }
  // Runs vakhum with `arguments`; returns the exit code, stdout and stderr in out_ and err_.
  int run(const std::string& arguments) {
    const std::string command = std::string(VAKHUM_CLI) + " " + arguments + " >" + (scratch / "out").string() +
                                " 2>" + (scratch / "err").string();
    const int status = std::system(command.c_str());
    out_ = text_of(scratch / "out");
    err_ = text_of(scratch / "err");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string path(const std::string& name) const { return (scratch / name).string(); }

  ScratchDirectory scratch;
  std::string out_, err_;
};

TEST_F(FeMapCommand, maps_the_core_of_a_dicom_ct_and_writes_the_mesh_and_the_frequency_file) {
  ASSERT_EQ(run("fe map " + path("core.inp") + " " + path("ct") + " -o " + path("mapped.inp") + " --frequency " +
                path("frequency.txt") + " --gap 0 --json"),
            0)
      << err_;
  // The core's HU is 200 + 2 z, 230 over z in [10, 20]: rho = 0.159705 and
  // E = 2017.3 * rho^2.46 = 22.127585667504842 MPa (Python).
  const FeMesh mapped = read_fe_mesh(scratch / "mapped.inp");
  ASSERT_EQ(mapped.materials.size(), 1u);
  EXPECT_NEAR(mapped.materials[0].youngs_modulus, 22.127585667504842, 1e-6);
  EXPECT_EQ(mapped.materials[0].poisson_ratio, 0.3);
  EXPECT_EQ(mapped.elements[0].material, mapped.materials[0].id);
  EXPECT_NE(out_.find("\"outside_fraction\": 0.0"), std::string::npos) << out_;
  EXPECT_EQ(text_of(scratch / "frequency.txt").rfind("rho \t\t E \t\t NUMBER OF ELEMENTS\n\n0.159705 \t 22.127586 \t 1\n", 0),
            0u);
}

TEST_F(FeMapCommand, options_override_the_parameter_file) {
  scratch.write("params.txt", "integration = HU\nrhoQCTa = 0\nrhoQCTb = 0.001\nnumEparam = single\n"
                              "Ea1 = 0\nEb1 = 1000\nEc1 = 1\npoisson = 0.35\n");
  // --elasticity replaces the file's E = 1000 rho: E = 10 + 100 rho^2 at rho 0.23.
  ASSERT_EQ(run("fe map " + path("core.inp") + " " + path("ct") + " --params " + path("params.txt") +
                " --elasticity 10,100,2 -o " + path("mapped.inp")),
            0)
      << err_;
  const FeMesh mapped = read_fe_mesh(scratch / "mapped.inp");
  EXPECT_NEAR(mapped.materials[0].youngs_modulus, 10 + 100 * 0.23 * 0.23, 1e-9);
  EXPECT_EQ(mapped.materials[0].poisson_ratio, 0.35);
}

TEST_F(FeMapCommand, an_element_outside_the_ct_is_mapped_with_a_warning) {
  // x in [30, 38]: the CT's last column is at x = 33.2, so part of the box is outside.
  write_fe_mesh(box_mesh(30, 38), scratch / "edge.inp");
  ASSERT_EQ(run("fe map " + path("edge.inp") + " " + path("ct") + " -o " + path("edge_mapped.inp")), 0) << err_;
  EXPECT_NE(err_.find("warning: "), std::string::npos) << err_;
  EXPECT_NE(err_.find("outside the CT"), std::string::npos) << err_;
}

TEST_F(FeMapCommand, bad_outputs_and_parameter_files_exit_2_and_3_and_write_nothing) {
  EXPECT_EQ(run("fe map " + path("core.inp") + " " + path("ct") + " -o " + path("mapped.stl")), 2);
  EXPECT_NE(err_.find("mapped.stl"), std::string::npos) << err_;
  scratch.write("bad.txt", "gapValue = 1\nintegration = V2\n");
  EXPECT_EQ(run("fe map " + path("core.inp") + " " + path("ct") + " --params " + path("bad.txt") + " -o " +
                path("mapped.inp")),
            3);
  EXPECT_NE(err_.find("bad.txt:2: integration"), std::string::npos) << err_;
  EXPECT_FALSE(std::filesystem::exists(scratch / "mapped.inp"));
  EXPECT_EQ(run("fe map " + path("core.inp") + " " + path("ct") + " --elasticity 1,2 -o " + path("mapped.inp")), 2);
}

TEST_F(FeMapCommand, help_shows_a_runnable_example) {
  ASSERT_EQ(run("fe map --help"), 0);
  EXPECT_NE(out_.find("Examples: vakhum fe map"), std::string::npos) << out_;
}

}  // namespace
}  // namespace vakhum
