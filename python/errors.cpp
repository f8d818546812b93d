// The library's errors as Python exceptions (issue 12). The message is the
// one the CLI prints after "vakhum: error: ", file and line included:
//   vakhum.ParseError (a ValueError)   malformed input (CLI exit 3), with .file and .line
//   vakhum.InputError (a ValueError)   input that parses but cannot be used (exit 4)
//   vakhum.OutputPathError (ValueError) an output that cannot be written there (exit 2)
//   OSError by errno                   a file the system cannot open: FileNotFoundError,
//                                      PermissionError, IsADirectoryError, ...
// Anything else keeps pybind11's translation (std::invalid_argument ->
// ValueError, other std::exception -> RuntimeError).
#include <cerrno>
#include <system_error>

#include "bindings.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"

namespace vakhum::python {

void bind_errors(py::module_& m) {
  static py::exception<ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<OutputPathError> output_path_error(m, "OutputPathError", PyExc_ValueError);
  parse_error.doc() = "Malformed input: the message names the file, the line (or byte offset) and what was "
                      "expected. Attributes: file (str), line (int, 0 for the whole file).";
  input_error.doc() = "Input that parses but cannot be used (a missing landmark, a segment without DOF data, ...).";
  output_path_error.doc() = "An output path that cannot be written (no such folder, an unknown extension).";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ParseError& e) {
      py::object instance = py::handle(parse_error)(e.what());  // the class called, not the setter
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      PyErr_SetObject(parse_error.ptr(), instance.ptr());
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const OutputPathError& e) {
      PyErr_SetString(output_path_error.ptr(), e.what());
    } catch (const std::system_error& e) {
      if (e.code().category() != std::generic_category() && e.code().category() != std::system_category()) throw;
      // OSError(errno, message) is made the subclass errno names (ENOENT: FileNotFoundError).
      py::object instance = py::reinterpret_borrow<py::object>(PyExc_OSError)(e.code().value(), e.what());
      PyErr_SetObject(PyExc_OSError, instance.ptr());
    }
  });
}

}  // namespace vakhum::python
