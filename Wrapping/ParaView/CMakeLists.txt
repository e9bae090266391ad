# The MetricFields ParaView plugin: server-manager XML proxies (Plugin/proxies/*.xml) for the
# filters of the MetricFields::Filters module, which the top level has already built; the plugin
# adds only ParaView's client-server wrapping of that module and the XML.
#
# The plugin itself lives in Plugin/ because paraview_plugin_build() add_subdirectory()s the folder
# holding paraview.plugin, which therefore cannot be this one.
#
# Build tree:  <build>/lib/paraview-<major.minor>/plugins/MetricFields/MetricFields.so
# Install:     <prefix>/lib/paraview-<major.minor>/plugins/MetricFields/MetricFields.so
# (the same relative layout ParaView uses for its own plugins, so PV_PLUGIN_PATH can point at the
# plugins folder of either tree).
set(METRICFIELDS_PARAVIEW_PLUGIN_SUBDIR
  "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON
  PROVIDES_PLUGINS metricfields_plugins)

paraview_plugin_build(
  PLUGINS ${metricfields_plugins}
  TARGET MetricFieldsParaViewPlugins
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${METRICFIELDS_PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "metricfields.plugins.xml"
  INSTALL_HEADERS OFF)

# Where the tests (Testing/ParaView) find the plugin.
set(METRICFIELDS_PARAVIEW_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${METRICFIELDS_PARAVIEW_PLUGIN_SUBDIR}/MetricFields/MetricFields${CMAKE_SHARED_MODULE_SUFFIX}"
  CACHE INTERNAL "Path of the built MetricFields ParaView plugin")
