# The Python module `vakhum` (issue 12, docs/python.md): pybind11 bindings,
# each a thin call into the library. The package is assembled in
# build/python/vakhum/ (the compiled _vakhum module, __init__.py, the type
# stubs), so that PYTHONPATH=build/python imports it from the build tree.
# NO_EXTRAS: no link-time optimisation (the library is not built for it) and no stripping.
pybind11_add_module(vakhum_python MODULE NO_EXTRAS
  module.cpp
  errors.cpp
  geometry_bindings.cpp
  kinematics_bindings.cpp
  imaging_bindings.cpp
  surface_bindings.cpp
  fe_bindings.cpp
  skeleton_bindings.cpp
  landmarks_bindings.cpp
  database_bindings.cpp
  json_value.cpp
)
set(VAKHUM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/vakhum)
set_target_properties(vakhum_python PROPERTIES
  OUTPUT_NAME _vakhum
  LIBRARY_OUTPUT_DIRECTORY ${VAKHUM_PYTHON_PACKAGE_DIR})
target_link_libraries(vakhum_python PRIVATE vakhum::vakhum)
add_dependencies(vakhum_python vakhum_dicom vakhum_postgres)  # loaded at run time
target_include_directories(vakhum_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
vakhum_strict_warnings(vakhum_python)
target_precompile_headers(vakhum_python PRIVATE ${VAKHUM_PRECOMPILED_HEADERS} <pybind11/numpy.h> <pybind11/pybind11.h> <pybind11/stl.h>)

# The pure-Python files of the package, copied next to the module.
set(VAKHUM_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${VAKHUM_PYTHON_FILES})
  configure_file(vakhum/${file} ${VAKHUM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# cmake --install: into a folder on the system Python's path: Debian's
# python3 reads $prefix/lib/python3.X/dist-packages for both /usr/local
# (the default prefix) and /usr.
set(VAKHUM_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
    "Where cmake --install puts the vakhum package, relative to the prefix")
install(TARGETS vakhum_python LIBRARY DESTINATION ${VAKHUM_PYTHON_INSTALL_DIR}/vakhum)
list(TRANSFORM VAKHUM_PYTHON_FILES PREPEND vakhum/)
install(FILES ${VAKHUM_PYTHON_FILES} DESTINATION ${VAKHUM_PYTHON_INSTALL_DIR}/vakhum)
