#pragma once
// Runs a Python check with /usr/bin/python3 (the Debian interpreter that has
// the peers: pydicom, nibabel, VTK) and returns what it printed.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "vakhum/io/atomic_output.h"

namespace vakhum::test {

/// True if /usr/bin/python3 can import `module`.
inline bool python_has(const std::string& module) {
  const std::string command = "/usr/bin/python3 -c 'import " + module + "' >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

/// Runs `script` (written to `folder`/check.py) and returns its stdout; `ok`
/// is false if it exits non-zero.
inline std::string run_python(const std::filesystem::path& folder, const std::string& script, bool& ok) {
  write_file_atomically(folder / "check.py", script);
  const std::string command = "/usr/bin/python3 " + (folder / "check.py").string() + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  if (pipe == nullptr) {
    ok = false;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ok = pclose(pipe) == 0;
  return out;
}

}  // namespace vakhum::test
