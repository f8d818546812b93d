#pragma once
// Reading and writing any FE format (guide chapter IV), chosen from the
// content of an existing file, from the extension of an output.
//
// Content decides first because extensions are shared: ".inp" is Abaqus
// input, but HyperMesh writes ANSYS decks under the same name (the ALBA
// test decks). See docs/fe-formats.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

enum class FeFormat { patran, nastran, ansys_apdl, ansys_cdb, abaqus, vtu };

/// "patran", "nastran", "ansys-apdl", "ansys-cdb", "abaqus", "vtu" (the
/// names of FeExtra::format and of the CLI's --format).
std::string_view fe_format_name(FeFormat format);
/// The format of a name fe_format_name gives; nullopt for any other.
std::optional<FeFormat> fe_format_from_name(std::string_view name);

/// The format an output path asks for, from its extension, any case:
/// .neu .neutral .ntr (Patran), .bdf .nas .dat (NASTRAN), .ans .mac (ANSYS
/// APDL), .cdb (ANSYS CDB), .inp (Abaqus), .vtu (VTU). InputError
/// (io/parse_error.h) naming the path for anything else.
FeFormat fe_format_from_extension(const std::filesystem::path& path);

/// The endings fe_format_from_extension knows, for checking an output path
/// before any work (io/atomic_output.h OutputRules::extensions).
inline const std::vector<std::string> fe_extensions = {".neu", ".neutral", ".ntr", ".bdf", ".nas", ".dat",
                                                       ".ans", ".mac", ".cdb", ".inp", ".vtu"};

/// The format that the first bytes of a file say (up to 64 KiB are
/// looked at): "<VTKFile" -> VTU; a line that begins with an Abaqus keyword
/// (*HEADING, *NODE, *PART, ...) -> Abaqus; NBLOCK/EBLOCK -> ANSYS CDB; an
/// ANSYS command (/PREP7, N, ET, MP, EN) -> ANSYS APDL; a Patran packet 25
/// or 26 header -> Patran; a NASTRAN card (BEGIN BULK, GRID, CHEXA, ...) ->
/// NASTRAN; nullopt when none of them does (the catalog's test of an FE file).
std::optional<FeFormat> fe_format_of_content(std::string_view head);

/// The format of an existing file: fe_format_of_content of its first
/// 64 KiB, the extension otherwise (fe_format_from_extension, which throws
/// for an unknown one).
FeFormat detect_fe_format(const std::filesystem::path& path);

/// Reads any FE format (detect_fe_format). Throws ParseError (file, line,
/// what was expected) for malformed input, InputError for content that
/// parses but makes no mesh (an element on an undefined node).
FeMesh read_fe_mesh(const std::filesystem::path& path);

/// Writes `mesh` in `format`, by default the one of the path's extension;
/// atomically (io/atomic_output.h). Throws InputError for a mesh the format
/// cannot hold (check_fe_mesh, an element type the format has no card for).
void write_fe_mesh(const FeMesh& mesh, const std::filesystem::path& path, std::optional<FeFormat> format = {});

}  // namespace vakhum
