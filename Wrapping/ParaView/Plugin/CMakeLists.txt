# One shared plugin exposing every MetricFields::Filters class through MetricFields.xml.
# XML_DOCUMENTATION OFF: the generated help needs Qt5 Help, which the COMPONENTS-only
# find_package(ParaView) deliberately avoids; the <Documentation> texts still show as tooltips.
paraview_add_plugin(MetricFields
  VERSION "${PROJECT_VERSION}"
  MODULES MetricFields::Filters
  SERVER_MANAGER_XML MetricFields.xml
  XML_DOCUMENTATION OFF)
