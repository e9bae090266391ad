# The `metricfields` Python package: VTK's wrapping of the MetricFields::Filters module plus a
# small __init__.py. Import it with ParaView's vtkmodules on the path (/usr/bin/python3 or pvpython).
vtk_module_python_default_destination(METRICFIELDS_PYTHON_DESTINATION)
set(METRICFIELDS_PYTHON_DESTINATION "${METRICFIELDS_PYTHON_DESTINATION}" PARENT_SCOPE)
vtk_module_wrap_python(
  MODULES MetricFields::Filters
  PYTHON_PACKAGE metricfields
  MODULE_DESTINATION "${METRICFIELDS_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  TARGET MetricFields::PythonModules)

set(package_dir "${CMAKE_BINARY_DIR}/${METRICFIELDS_PYTHON_DESTINATION}/metricfields")
configure_file(metricfields/__init__.py "${package_dir}/__init__.py" COPYONLY)
install(FILES metricfields/__init__.py DESTINATION "${METRICFIELDS_PYTHON_DESTINATION}/metricfields")
