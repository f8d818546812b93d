// ANSYS CDB archive reader and writer (guide chapter IV: "ANSYS input
// format", as CDWRITE writes it). The reader is ansys_deck.cpp's, shared
// with APDL input; the writer follows the layout of CDWRITE and of ALBA's
// albaOpExporterAnsysCDBFile.cpp: ET, NBLOCK (3i9,6e21.13e3), EBLOCK
// (19i9), MPTEMP/MPDATA.
#include "vakhum/fe/ansys_cdb.h"

#include <cstdio>
#include <cstdlib>
#include <map>

#include "ansys_deck.h"
#include "fe_text.h"

namespace vakhum {
namespace {

// E21.13E3: 14 significant digits and a 3-digit exponent, right-aligned.
void append_e21(std::string& out, double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.13E", value);
  std::string text(buffer);
  const std::size_t e = text.find('E');
  const int exponent = std::atoi(text.c_str() + e + 1);
  std::snprintf(buffer, sizeof buffer, "%c%03d", exponent < 0 ? '-' : '+', exponent < 0 ? -exponent : exponent);
  text = text.substr(0, e + 1) + buffer;
  out.append(21 - std::min<std::size_t>(21, text.size()), ' ');
  out += text;
}

// An integer in `width` columns (I9, or wider for ids of 9 digits or more).
void append_integer(std::string& out, std::int64_t value, int width) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%*lld", width, static_cast<long long>(value));
  out += buffer;
}

void append_mpdata(std::string& out, const char* label, std::int64_t material, double value) {
  out += "MPDATA,R5.0, 1,";
  out += label;
  out += ',' + std::to_string(material) + ", 1, ";
  fe_text::append_real(out, value);
  out += ",\n";
}

}  // namespace

FeMesh read_ansys_cdb(const std::filesystem::path& path) { return ansys::read_deck(path, "ansys-cdb"); }

void write_ansys_cdb(const FeMesh& mesh, const std::filesystem::path& path) {
  check_fe_mesh(mesh, path.string());
  const std::string file = path.string();
  auto [elements, itypes] = ansys::ansys_elements(mesh, file);
  std::int64_t max_node = 0, max_element = 0;
  for (const std::int64_t id : mesh.node_ids) max_node = std::max(max_node, id);
  for (const FeElement& e : mesh.elements) max_element = std::max(max_element, e.id);
  // I9 as CDWRITE writes it, wider when an id needs it (the format line says so).
  std::int64_t widest = std::max(max_node, max_element);
  for (const FeElement& e : mesh.elements) widest = std::max({widest, e.material, e.property});
  const int width = std::max<int>(9, static_cast<int>(std::to_string(widest).size()) + 1);
  const std::string w = std::to_string(width);

  std::string out = "/PREP7\n";
  if (!mesh.title.empty()) out += "/TITLE," + mesh.title + '\n';
  for (const auto& [number, itype] : itypes) out += "ET," + std::to_string(itype) + ',' + std::to_string(number) + '\n';
  out += "NBLOCK,6,SOLID," + std::to_string(max_node) + ',' + std::to_string(mesh.nodes.size()) + "\n(3i" + w + ",6e21.13e3)\n";
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    append_integer(out, mesh.node_ids[n], width);
    append_integer(out, 0, width);
    append_integer(out, 0, width);
    for (int k = 0; k < 3; ++k) append_e21(out, mesh.nodes[n][k]);
    out += '\n';
  }
  out += "N,R5.3,LOC,       -1,\n";
  out += "EBLOCK,19,SOLID," + std::to_string(max_element) + ',' + std::to_string(mesh.elements.size()) + "\n(19i" + w + ")\n";
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const FeElement& e = mesh.elements[i];
    const std::vector<std::int64_t>& nodes = elements[i].nodes;
    // MAT TYPE REAL SECNUM ESYS DEATH SOLIDMODEL SHAPE NNODES EXCLUDE ELEMENT
    for (const std::int64_t v : {e.material, itypes[elements[i].type_number], e.property, std::int64_t{1},
                                 std::int64_t{0}, std::int64_t{0}, std::int64_t{0}, std::int64_t{0},
                                 static_cast<std::int64_t>(nodes.size()), std::int64_t{0}, e.id}) {
      append_integer(out, v, width);
    }
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (k == 8 || (k > 8 && (k - 8) % 19 == 0)) out += '\n';  // 8 nodes on the first line, the rest below
      append_integer(out, nodes[k], width);
    }
    out += '\n';
  }
  out += "       -1\n";
  for (const FeMaterial& m : mesh.materials) {
    out += "MPTEMP,R5.0, 1, 1,  0.00000000    ,\n";
    append_mpdata(out, "EX  ", m.id, m.youngs_modulus);
    append_mpdata(out, "NUXY", m.id, m.poisson_ratio);
    if (m.density) append_mpdata(out, "DENS", m.id, *m.density);
  }
  ansys::write_deck(mesh, "ansys-cdb", out, path);
}

}  // namespace vakhum
