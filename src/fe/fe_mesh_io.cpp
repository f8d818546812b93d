// Format dispatch for the FE readers and writers (guide chapter IV).
//
// The content of an existing file decides first: ".inp" is both Abaqus
// input and HyperMesh's name for ANSYS decks, ".dat" both NASTRAN and many
// others. Signatures, tried in this order on the first 64 KiB:
//   VTU         "<VTKFile"
//   Abaqus      a line beginning *HEADING, *NODE, *ELEMENT, *PART, *MATERIAL
//   ANSYS CDB   a line beginning NBLOCK or EBLOCK
//   ANSYS APDL  a line beginning /PREP7, N, ET, EN, MP, or "/COM"
//   Patran      a first card that is a packet 25 or 26 header ("25       0")
//   NASTRAN     a line beginning BEGIN BULK, GRID, CHEXA, CTETRA, CPENTA, SOL
#include "vakhum/fe/fe_mesh_io.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "fe_text.h"
#include "vakhum/fe/abaqus_inp.h"
#include "vakhum/fe/ansys_apdl.h"
#include "vakhum/fe/ansys_cdb.h"
#include "vakhum/fe/nastran.h"
#include "vakhum/fe/patran_neutral.h"
#include "vakhum/fe/vtu.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

constexpr std::array<std::pair<FeFormat, std::string_view>, 6> names = {{
    {FeFormat::patran, "patran"},
    {FeFormat::nastran, "nastran"},
    {FeFormat::ansys_apdl, "ansys-apdl"},
    {FeFormat::ansys_cdb, "ansys-cdb"},
    {FeFormat::abaqus, "abaqus"},
    {FeFormat::vtu, "vtu"},
}};

bool begins_with_any(std::string_view line, std::initializer_list<std::string_view> words) {
  for (const std::string_view word : words) {
    if (!fe_text::starts_with_word(line, word)) continue;
    if (line.size() == word.size()) return true;
    const char next = line[word.size()];
    if (next == ',' || next == ' ' || next == '\t' || next == '*' || word.back() == ' ' || word.back() == ',') return true;
  }
  return false;
}

}  // namespace

std::string_view fe_format_name(FeFormat format) {
  for (const auto& [f, name] : names) {
    if (f == format) return name;
  }
  throw std::logic_error("fe_format_name: unhandled format");
}

std::optional<FeFormat> fe_format_from_name(std::string_view name) {
  for (const auto& [f, n] : names) {
    if (n == name) return f;
  }
  return std::nullopt;
}

FeFormat fe_format_from_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (extension == ".neu" || extension == ".neutral" || extension == ".ntr") return FeFormat::patran;
  if (extension == ".bdf" || extension == ".nas" || extension == ".dat") return FeFormat::nastran;
  if (extension == ".ans" || extension == ".mac") return FeFormat::ansys_apdl;
  if (extension == ".cdb") return FeFormat::ansys_cdb;
  if (extension == ".inp") return FeFormat::abaqus;
  if (extension == ".vtu") return FeFormat::vtu;
  throw InputError(path.string() + ": unknown FE format '" + extension +
                   "': expected .neu/.neutral/.ntr (Patran), .bdf/.nas/.dat (NASTRAN), .ans/.mac (ANSYS APDL), "
                   ".cdb (ANSYS CDB), .inp (Abaqus) or .vtu");
}

std::optional<FeFormat> fe_format_of_content(std::string_view head) {
  head = head.substr(0, 64 * 1024);
  if (head.find("<VTKFile") != std::string::npos) return FeFormat::vtu;
  bool ansys = false, cdb = false, nastran = false, patran = false;
  LineScanner lines(head);
  std::string_view raw;
  bool first = true;
  while (lines.next(raw)) {
    const std::string_view line = fe_text::strip(raw);
    if (first && !line.empty()) {
      // A Patran header card (I2,8I8): "25       0       0       1 ..."
      patran = (raw.rfind("25", 0) == 0 || raw.rfind("26", 0) == 0) && raw.size() >= 26 && raw[2] == ' ';
      first = false;
    }
    if (line.empty() || line.rfind("**", 0) == 0 || line[0] == '$' || line[0] == '!') continue;
    if (begins_with_any(line, {"*HEADING", "*NODE", "*ELEMENT", "*PART", "*MATERIAL", "*PREPRINT", "*INCLUDE"})) {
      return FeFormat::abaqus;
    }
    if (begins_with_any(line, {"NBLOCK", "EBLOCK", "ETBLOCK"})) cdb = true;
    // APDL commands: a slash command, or a short command and its comma
    // ("N,1,0,0,0"): "N" and a tab open the guide's landmark tables (Table 6).
    if (begins_with_any(line, {"/PREP7", "/COM", "/TITLE", "/NOPR"}) ||
        begins_with_any(line, {"N,", "ET,", "EN,", "MP,", "MPDATA,", "TYPE,"})) {
      ansys = true;
    }
    if (begins_with_any(line, {"BEGIN BULK", "GRID", "CHEXA", "CTETRA", "CPENTA", "SOL", "CEND", "MAT1", "PSOLID"})) {
      nastran = true;
    }
  }
  if (patran) return FeFormat::patran;
  if (cdb) return FeFormat::ansys_cdb;
  if (ansys) return FeFormat::ansys_apdl;
  if (nastran) return FeFormat::nastran;
  return std::nullopt;
}

FeFormat detect_fe_format(const std::filesystem::path& path) {
  if (const std::optional<FeFormat> format = fe_format_of_content(read_file_head(path, 64 * 1024))) return *format;
  return fe_format_from_extension(path);
}

FeMesh read_fe_mesh(const std::filesystem::path& path) {
  switch (detect_fe_format(path)) {
    case FeFormat::patran: return read_patran_neutral(path);
    case FeFormat::nastran: return read_nastran(path);
    case FeFormat::ansys_apdl: return read_ansys_apdl(path);
    case FeFormat::ansys_cdb: return read_ansys_cdb(path);
    case FeFormat::abaqus: return read_abaqus_inp(path);
    case FeFormat::vtu: return read_vtu(path);
  }
  throw std::logic_error("read_fe_mesh: unhandled format");
}

void write_fe_mesh(const FeMesh& mesh, const std::filesystem::path& path, std::optional<FeFormat> format) {
  switch (format ? *format : fe_format_from_extension(path)) {
    case FeFormat::patran: return write_patran_neutral(mesh, path);
    case FeFormat::nastran: return write_nastran(mesh, path);
    case FeFormat::ansys_apdl: return write_ansys_apdl(mesh, path);
    case FeFormat::ansys_cdb: return write_ansys_cdb(mesh, path);
    case FeFormat::abaqus: return write_abaqus_inp(mesh, path);
    case FeFormat::vtu: return write_vtu(mesh, path);
  }
  throw std::logic_error("write_fe_mesh: unhandled format");
}

}  // namespace vakhum
