#include "vakhum/fe/align_fe_mesh.h"

#include <gtest/gtest.h>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

FeMesh one_tetrahedron() {
  FeMesh mesh;
  mesh.node_ids = {10, 20, 30, 40};
  mesh.nodes = {Eigen::Vector3d(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.elements.push_back({7, ElementType::tetra4, {0, 1, 2, 3}, 3, 0});
  mesh.materials.push_back({3, 1500, 0.3, 1.2, ""});
  return mesh;
}

TEST(AlignFeMesh, nodes_move_by_c_and_everything_else_is_kept) {
  // A quarter turn about z, then 100 mm along x and -20 mm along z.
  Eigen::Matrix4d c = Eigen::Matrix4d::Identity();
  c.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  c.topRightCorner<3, 1>() << 100, 0, -20;
  const FeMesh aligned = align_fe_mesh(one_tetrahedron(), c, "C.txt");
  EXPECT_TRUE(aligned.nodes[1].isApprox(Eigen::Vector3d(100, 1, -20)));
  EXPECT_TRUE(aligned.nodes[2].isApprox(Eigen::Vector3d(99, 0, -20)));
  EXPECT_TRUE(aligned.nodes[3].isApprox(Eigen::Vector3d(100, 0, -19)));
  EXPECT_EQ(aligned.node_ids, one_tetrahedron().node_ids);
  ASSERT_EQ(aligned.elements.size(), 1u);
  EXPECT_EQ(aligned.elements[0].nodes, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(aligned.elements[0].material, 3);
  EXPECT_EQ(aligned.materials[0].youngs_modulus, 1500);
}

TEST(AlignFeMesh, a_mirror_is_refused_naming_the_alignment) {
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(0, 0) = -1;
  try {
    align_fe_mesh(one_tetrahedron(), mirror, "C_low_up.txt");
    FAIL() << "a mirror was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("C_low_up.txt: the alignment's rotation part has determinant -1"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace vakhum
