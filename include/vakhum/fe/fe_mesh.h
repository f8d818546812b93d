#pragma once
// FeMesh: the finite-element mesh every FE format reads into and writes
// from (guide chapter IV: "hexahedral meshes ... in NEUTRAL (Patran 2.5),
// NASTRAN and ANSYS input format, with and without materials"; also Abaqus
// .inp and VTU).
//
// Nodes and elements keep the ids and the order of the file: a material
// mapping (fe/bonemat.h) keeps the input's elements in their order, and a
// conversion keeps every id. Element corners are 0-based indices into
// `nodes`, in the VTK/Abaqus node order of each type (which NASTRAN,
// Patran and ANSYS share for the linear solids):
//   hexa8:  bottom face 0-1-2-3 counter-clockwise seen from the top face
//           4-5-6-7, node 4 above node 0 (a positive Jacobian);
//   tetra4: 0-1-2 counter-clockwise seen from node 3;
//   wedge6: 0-1-2 counter-clockwise seen from triangle 3-4-5.
// Coordinates are mm, E and G MPa, density g/cm^3 (the units of the guide's
// CT calibration and of BONEMAT; an FE file itself carries no units).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The element shapes the formats share. Quadratic shapes carry their
/// mid-side nodes after the corners, in the VTK order; a mid-side node
/// missing in an ANSYS record is FeElement::missing_node.
enum class ElementType {
  line2,
  tri3,
  quad4,
  tetra4,
  pyramid5,
  wedge6,
  hexa8,
  tri6,
  quad8,
  tetra10,
  pyramid13,
  wedge15,
  hexa20,
  quad9,  ///< Patran's 9-node quadrilateral (corners, edge mid-nodes, centre)
};

/// The faces of a hexa8 in the order above, each counter-clockwise seen
/// from outside: bottom, top, then the sides from the one through 0-1.
inline constexpr int hexa8_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                          {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// The number of nodes of `type` (hexa8: 8).
std::size_t node_count(ElementType type);
/// The leading nodes of `type` that are corners (hexa20: 8; a linear type: all).
std::size_t corner_count(ElementType type);
/// 1 for lines, 2 for triangles and quadrilaterals, 3 for the solids.
int dimension(ElementType type);
/// The lower-case name used in reports and JSON: "hexa8", "tetra10", ...
std::string_view element_type_name(ElementType type);
/// The type of a name element_type_name gives; nullopt for any other.
std::optional<ElementType> element_type_from_name(std::string_view name);

struct FeElement {
  static constexpr std::uint32_t missing_node = 0xffffffffu;
  std::int64_t id = 0;          ///< the file's element id (EID), unique, > 0
  ElementType type = ElementType::hexa8;
  std::vector<std::uint32_t> nodes;  ///< node_count(type) indices into FeMesh::nodes
  std::int64_t material = 0;    ///< FeMaterial::id, 0 for none
  std::int64_t property = 0;    ///< property id (NASTRAN PID, Patran PID, ANSYS REAL), 0 for none
};

/// An isotropic linear-elastic material: NASTRAN MAT1, Patran packet 3,
/// ANSYS MP EX/NUXY/DENS, Abaqus *Elastic and *Density.
struct FeMaterial {
  std::int64_t id = 0;              ///< > 0, unique
  double youngs_modulus = 0;        ///< E, MPa
  double poisson_ratio = 0.3;       ///< nu
  std::optional<double> density;    ///< rho, g/cm^3, when the file gives one
  std::string name;                 ///< Abaqus material name, Patran title; may be empty
};

/// A card, packet, keyword block or command that the reader did not
/// interpret, kept verbatim (with its line breaks) so that the writer of the
/// same format can put it back: "unknown cards are kept where the target
/// format can hold them". `format` names the format it is text of.
struct FeExtra {
  std::string format;  ///< "patran", "nastran", "ansys-apdl", "ansys-cdb", "abaqus", "vtu"
  std::string text;
};

struct FeMesh {
  std::string title;                    ///< Patran packet 25, NASTRAN TITLE, ANSYS /TITLE, Abaqus *Heading
  std::vector<std::int64_t> node_ids;   ///< #N file ids, unique, > 0
  std::vector<Eigen::Vector3d> nodes;   ///< #N positions, mm
  std::vector<FeElement> elements;      ///< in file order
  std::vector<FeMaterial> materials;    ///< in file order
  std::vector<FeExtra> extras;          ///< uninterpreted content, in file order
};

/// Throws InputError (io/parse_error.h), the message beginning with
/// `context`, unless: node_ids and nodes have the same size, ids are > 0 and
/// unique (nodes, elements, materials), coordinates are finite, every
/// element has node_count(type) nodes, each an index into `nodes` (or
/// missing_node in a quadratic element's mid-side slot), and every non-zero
/// material refers to a material of the mesh. Every writer calls it first.
void check_fe_mesh(const FeMesh& mesh, const std::string& context);

}  // namespace vakhum
