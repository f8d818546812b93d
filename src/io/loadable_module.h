#pragma once
// The libraries that most commands never need are loaded when first used,
// not at start-up (internal; docs/building.md "Loadable modules"): GDCM
// builds its DICOM dictionaries when it is loaded and libpqxx brings libpq
// with Kerberos, LDAP and GnuTLS, some 25 ms of every process's start
// between them. Each sits behind a small module, a shared object built from
// the same sources (vakhum_dicom.so, vakhum_postgres.so) whose one exported
// function returns a table of the functions the library forwards to.

#include <cstdint>
#include <stdexcept>

namespace vakhum {

/// A module that cannot be loaded: a broken installation, not a bad input,
/// so that the loops that skip a bad file let it through (exit 1).
class ModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a module's table starts with: the version of vakhum it was built for
/// and the size of the table, so that a stale module is refused, not called.
struct ModuleStamp {
  const char* version;
  std::uint32_t table_bytes;
};

/// The table `entry` (an extern "C" function of the module file `file`,
/// e.g. "vakhum_dicom.so") returns, loaded once and kept for the process.
/// The module is looked for in $VAKHUM_MODULE_DIR when set, else in the
/// build folder when the calling program lives there, else in $libdir/vakhum
/// beside an installed executable, else in the configured $libdir/vakhum.
/// Throws ModuleError naming `what` ("DICOM", "The PostgreSQL catalog"), the
/// file and the loader's message when the module cannot be loaded or its
/// stamp differs from `version` and `table_bytes`.
const void* load_module_table(const char* file, const char* entry, const char* what, const char* version,
                              std::uint32_t table_bytes);

/// load_module_table for a table type whose first member is a ModuleStamp.
template <typename Table>
const Table& module_table(const char* file, const char* entry, const char* what, const char* version) {
  return *static_cast<const Table*>(load_module_table(file, entry, what, version, sizeof(Table)));
}

}  // namespace vakhum
