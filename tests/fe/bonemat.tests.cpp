// BONEMAT material mapping on CTs built in memory (and one DICOM folder),
// against values integrated by hand.
#include "vakhum/fe/bonemat.h"

#include <gtest/gtest.h>

#include <functional>

#include "../imaging/synthetic_ct.h"
#include "../test_support/scratch.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// A CT of 1 mm voxels at (column, row, offsets[slice]) mm with HU hu(x, y, z).
Volume make_ct(std::size_t n, const std::vector<double>& offsets, const std::function<int(double, double, double)>& hu) {
  Volume v;
  v.columns = v.rows = n;
  v.slices = offsets.size();
  v.slice_offsets = offsets;
  for (std::size_t k = 0; k < v.slices; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        v.voxels.push_back(static_cast<std::int16_t>(hu(static_cast<double>(i), static_cast<double>(j), offsets[k])));
      }
    }
  }
  return v;
}

std::vector<double> range(std::size_t n) {
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = static_cast<double>(k);
  return z;
}

// One element of `type` on `corners`.
FeMesh one_element(const std::vector<Eigen::Vector3d>& corners, ElementType type) {
  FeMesh mesh;
  FeElement element;
  element.id = 7;
  element.type = type;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    mesh.node_ids.push_back(static_cast<std::int64_t>(k + 1));
    mesh.nodes.push_back(corners[k]);
    element.nodes.push_back(static_cast<std::uint32_t>(k));
  }
  mesh.elements.push_back(element);
  return mesh;
}

// The box [x0, x1] x [y0, y1] x [z0, z1] as a hexa8.
FeMesh box(double x0, double x1, double y0, double y1, double z0, double z1) {
  return one_element({{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                      {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}},
                     ElementType::hexa8);
}

// rho = 0.1 + 0.001 HU, E = 1000 rho^2, no binning.
BonematOptions simple_options(BonematMethod method) {
  BonematOptions o;
  o.method = method;
  o.relations.calibration = {0.1, 0.001};
  o.relations.elasticity.relations[0] = {0, 1000, 2};
  o.gap = 0;
  return o;
}

constexpr BonematMethod all_methods[] = {BonematMethod::v1_hu_average, BonematMethod::v2_hu_integration,
                                         BonematMethod::v3_modulus_integration};

TEST(Bonemat, a_uniform_ct_gives_the_modulus_of_its_hu_in_every_method) {
  const Volume ct = make_ct(10, range(10), [](double, double, double) { return 500; });
  const FeMesh cube = box(2.2, 6.7, 1.5, 5.5, 3, 7.1);
  for (const auto method : all_methods) {
    const BonematResult r = map_materials(cube, ct, simple_options(method));
    // rho = 0.1 + 0.5 = 0.6, E = 1000 * 0.36 = 360.
    EXPECT_NEAR(r.density[0], 0.6, 1e-12) << bonemat_method_name(method);
    EXPECT_NEAR(r.modulus[0], 360, 1e-9) << bonemat_method_name(method);
    EXPECT_EQ(r.samples_outside, 0u);
    ASSERT_EQ(r.mesh.materials.size(), 1u);
    EXPECT_NEAR(r.mesh.materials[0].youngs_modulus, 360, 1e-9);
    EXPECT_EQ(r.mesh.materials[0].poisson_ratio, 0.3);
  }
}

// HU = 100 + 10 x + 5 y + 2 z: trilinear interpolation reproduces it, and the
// midpoint rule integrates it exactly where det J is constant, so v2 gives
// its value at the centroid.
int ramp(double x, double y, double z) { return static_cast<int>(100 + 10 * x + 5 * y + 2 * z); }

TEST(Bonemat, v2_integrates_a_linear_ramp_exactly_on_a_sheared_hexahedron) {
  // A parallelepiped: base (2,2,2) + u (4,0,0) + v (1,3,0) + w (1,1,4); centroid (5, 4, 4).
  const Eigen::Vector3d o(2, 2, 2), u(4, 0, 0), v(1, 3, 0), w(1, 1, 4);
  const FeMesh sheared = one_element({o, o + u, o + u + v, o + v, o + w, o + u + w, o + u + v + w, o + v + w},
                                     ElementType::hexa8);
  // Unevenly spaced slices: the ramp is still exact across them.
  const Volume ct = make_ct(12, {0, 1, 2, 3, 5, 6, 8, 9, 10, 11}, ramp);
  const BonematResult r = map_materials(sheared, ct, simple_options(BonematMethod::v2_hu_integration));
  EXPECT_NEAR(r.hu[0], 100 + 50 + 20 + 8, 1e-9);
}

TEST(Bonemat, v2_integrates_a_linear_ramp_exactly_on_a_tetrahedron) {
  // Centroid (3, 3, 3): HU 100 + 30 + 15 + 6.
  const FeMesh tetra = one_element({{2, 2, 2}, {6, 2, 2}, {2, 6, 2}, {2, 2, 6}}, ElementType::tetra4);
  const Volume ct = make_ct(10, range(10), ramp);
  for (const std::size_t steps : {2, 4, 5}) {
    BonematOptions o = simple_options(BonematMethod::v2_hu_integration);
    o.steps = steps;
    EXPECT_NEAR(map_materials(tetra, ct, o).hu[0], 151, 1e-9) << steps;
  }
}

// HU 0 at x <= 4 and 1000 at x >= 5; the box x in [3, 7] (4 mm, 4 steps).
//   v1: voxel centres x = 3, 4 | 5, 6, 7 inside: HU 3/5 * 1000 = 600,
//       rho 0.7, E 490;
//   v2: samples x = 3.5, 4.5, 5.5, 6.5 read 0, 500, 1000, 1000: HU 625,
//       rho 0.725, E 1000 * 0.725^2 = 525.625;
//   v3: E(0) = 10, E(1000) = 1210; the samples read 10, 610, 1210, 1210:
//       E 760, rho still 0.725.
TEST(Bonemat, v1_v2_and_v3_differ_as_worked_by_hand_on_a_step_edge) {
  const Volume ct = make_ct(10, range(10), [](double x, double, double) { return x >= 5 ? 1000 : 0; });
  const FeMesh cube = box(3, 7, 2, 6, 2, 6);
  const BonematResult v1 = map_materials(cube, ct, simple_options(BonematMethod::v1_hu_average));
  EXPECT_NEAR(v1.hu[0], 600, 1e-9);
  EXPECT_NEAR(v1.modulus[0], 490, 1e-9);
  const BonematResult v2 = map_materials(cube, ct, simple_options(BonematMethod::v2_hu_integration));
  EXPECT_NEAR(v2.hu[0], 625, 1e-9);
  EXPECT_NEAR(v2.modulus[0], 525.625, 1e-9);
  const BonematResult v3 = map_materials(cube, ct, simple_options(BonematMethod::v3_modulus_integration));
  EXPECT_NEAR(v3.modulus[0], 760, 1e-9);
  EXPECT_NEAR(v3.density[0], 0.725, 1e-12);
}

TEST(Bonemat, v1_of_a_tetrahedron_averages_the_voxel_centres_inside_it) {
  // Corners (2,2,2), (6,2,2), (2,6,2), (2,2,6): the centres inside are
  // a + b + c <= 4 with a = x - 2, b, c >= 0, 35 of them; HU 1000 at x >= 4
  // (a >= 2) holds 6 + 3 + 1 = 10 of them: HU 10000 / 35.
  const Volume ct = make_ct(10, range(10), [](double x, double, double) { return x >= 4 ? 1000 : 0; });
  const FeMesh tetra = one_element({{2, 2, 2}, {6, 2, 2}, {2, 6, 2}, {2, 2, 6}}, ElementType::tetra4);
  const BonematResult r = map_materials(tetra, ct, simple_options(BonematMethod::v1_hu_average));
  EXPECT_NEAR(r.hu[0], 10000.0 / 35, 1e-9);
}

TEST(Bonemat, v1_of_an_element_inside_one_voxel_cell_is_the_mean_of_its_8_voxels) {
  // The cell between x = 4 and 5 holds no voxel centre: (4 * 0 + 4 * 1000) / 8.
  const Volume ct = make_ct(10, range(10), [](double x, double, double) { return x >= 5 ? 1000 : 0; });
  const BonematResult r = map_materials(box(4.2, 4.6, 2.1, 2.5, 3.1, 3.9), ct, simple_options(BonematMethod::v1_hu_average));
  EXPECT_NEAR(r.hu[0], 500, 1e-9);
}

TEST(Bonemat, samples_outside_the_ct_read_air_and_are_counted) {
  // x in [7, 11] on a CT whose last voxel centre is x = 9: samples at 7.5 and
  // 8.5 read 500, at 9.5 and 10.5 air (-1024): HU (1000 - 2048) / 4 = -262.
  const Volume ct = make_ct(10, range(10), [](double, double, double) { return 500; });
  const FeMesh mesh = box(7, 11, 2, 6, 2, 6);
  const BonematResult r = map_materials(mesh, ct, simple_options(BonematMethod::v2_hu_integration));
  EXPECT_NEAR(r.hu[0], -262, 1e-9);
  EXPECT_EQ(r.samples, 64u);
  EXPECT_EQ(r.samples_outside, 32u);
  EXPECT_EQ(r.elements_outside, 1u);
  EXPECT_DOUBLE_EQ(r.outside_fraction(), 0.5);
}

TEST(Bonemat, the_output_keeps_the_elements_in_order_with_binned_materials) {
  // Three boxes side by side on HU = 100 x: HU 150, 550, 950 (box centres at x = 1.5, 5.5, 9.5).
  const Volume ct = make_ct(12, range(12), [](double x, double, double) { return static_cast<int>(100 * x); });
  FeMesh mesh;
  for (int e = 0; e < 3; ++e) {
    const FeMesh b = box(4.0 * e, 4.0 * e + 3, 2, 6, 2, 6);
    FeElement element = b.elements[0];
    element.id = 30 - 10 * e;  // ids 30, 20, 10: the order is the file's, not the ids'
    for (auto& node : element.nodes) node += static_cast<std::uint32_t>(mesh.nodes.size());
    for (std::size_t k = 0; k < 8; ++k) {
      mesh.node_ids.push_back(static_cast<std::int64_t>(mesh.nodes.size() + 1));
      mesh.nodes.push_back(b.nodes[k]);
    }
    mesh.elements.push_back(element);
  }
  BonematOptions o = simple_options(BonematMethod::v2_hu_integration);
  o.poisson_ratio = 0.35;
  // rho 0.25, 0.65, 1.05; E 62.5, 422.5, 1102.5: a gap of 700 groups the two stiffest.
  o.gap = 700;
  const BonematResult r = map_materials(mesh, ct, o);
  ASSERT_EQ(r.mesh.elements.size(), 3u);
  EXPECT_EQ(r.mesh.elements[0].id, 30);
  EXPECT_EQ(r.mesh.elements[2].id, 10);
  EXPECT_NEAR(r.modulus[0], 62.5, 1e-9);
  EXPECT_NEAR(r.modulus[2], 1102.5, 1e-9);
  ASSERT_EQ(r.mesh.materials.size(), 2u);
  EXPECT_EQ(r.mesh.elements[2].material, 1);  // the stiffest material is id 1
  EXPECT_EQ(r.mesh.elements[1].material, 1);
  EXPECT_EQ(r.mesh.elements[0].material, 2);
  EXPECT_NEAR(r.mesh.materials[0].youngs_modulus, 1102.5, 1e-9);
  EXPECT_NEAR(*r.mesh.materials[0].density, (0.65 + 1.05) / 2, 1e-12);
  EXPECT_EQ(r.mesh.materials[1].poisson_ratio, 0.35);
}

TEST(Bonemat, a_material_of_air_gets_min_modulus_while_the_element_keeps_its_e) {
  // The defaults on -1000 HU: rho clamped to 1e-6, E = 2017.3 * 1e-6^2.46
  // = 3.5056656118361167e-12 MPa (py_bonemat_abaqus gives the same).
  const Volume ct = make_ct(10, range(10), [](double, double, double) { return -1000; });
  BonematOptions o;
  o.min_modulus = 0.01;
  const BonematResult r = map_materials(box(2, 5, 2, 5, 2, 5), ct, o);
  EXPECT_NEAR(r.modulus[0], 3.5056656118361167e-12, 1e-25);
  EXPECT_EQ(r.mesh.materials[0].youngs_modulus, 0.01);
  EXPECT_EQ(r.binning.groups[0].modulus, 0.01);  // the frequency table agrees
}

TEST(Bonemat, an_element_type_it_cannot_integrate_is_refused_naming_the_element) {
  const Volume ct = make_ct(10, range(10), [](double, double, double) { return 0; });
  FeMesh mesh = one_element({{1, 1, 1}, {2, 1, 1}, {1, 2, 1}, {1, 1, 2}, {1.5, 1, 1}, {1.5, 1.5, 1}, {1, 1.5, 1},
                             {1, 1, 1.5}, {1.5, 1, 1.5}, {1, 1.5, 1.5}},
                            ElementType::tetra10);
  try {
    map_materials(mesh, ct, BonematOptions{});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("element 7: tetra10"), std::string::npos) << error.what();
  }
}

TEST(Bonemat, an_element_in_a_dicom_folder_ct_maps_from_its_core_hu) {
  // synthetic_ct.h: the core r <= 12 has HU 200 + 2 z; the box z in [10, 20]
  // integrates to 230. rho = -0.021075 + 0.000786 * 230 = 0.159705 and
  // E = 2017.3 * rho^2.46 = 22.127585667504842 (Python).
  const ScratchDirectory scratch;
  const test::SyntheticStudy study = test::new_study();
  test::write_synthetic_series(scratch / "ct", study, {test::positions(0, 30, 1)});
  const auto datasets = group_ct_datasets(scan_dicom(scratch / "ct").slices);
  ASSERT_EQ(datasets.size(), 1u);
  std::vector<std::string> problems;
  const Volume ct = load_volume(datasets[0], problems);
  BonematOptions o;  // the defaults: v2, Pegg & Gill's relations
  o.gap = 0;
  const BonematResult r = map_materials(box(-4, 4, -4, 4, 10, 20), ct, o);
  EXPECT_NEAR(r.hu[0], 230, 1e-6);
  EXPECT_NEAR(r.density[0], 0.159705, 1e-9);
  EXPECT_NEAR(r.modulus[0], 22.127585667504842, 1e-6);
  EXPECT_EQ(r.samples_outside, 0u);
}

}  // namespace
}  // namespace vakhum
