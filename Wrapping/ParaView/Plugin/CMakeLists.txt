# One shared plugin exposing every MetricFields::Filters class. One server-manager XML file per
# proxy (proxies/<Proxy>.xml); proxies/Shared.xml holds the property sets several proxies inherit
# (base_proxyname): the TetGen options, the thread properties, the frames input.
# XML_DOCUMENTATION OFF: the generated help needs Qt5 Help, which the COMPONENTS-only
# find_package(ParaView) deliberately avoids; the <Documentation> texts still show as tooltips.
set(METRICFIELDS_PARAVIEW_XML
  proxies/Shared.xml
  proxies/MeditMeshReader.xml
  proxies/TetGenBox.xml
  proxies/TetGenSurface.xml
  proxies/MetricField.xml
  proxies/MetricDesign.xml
  proxies/MetricCurvature.xml
  proxies/MetricConnection.xml
  proxies/RotationCoefficients.xml
  proxies/FrameField.xml
  proxies/Singularities.xml
  proxies/AdaptiveFrameField.xml
  proxies/FrameGlyphs.xml
  proxies/FrameStreamlines.xml)

paraview_add_plugin(MetricFields
  VERSION "${PROJECT_VERSION}"
  MODULES MetricFields::Filters
  SERVER_MANAGER_XML ${METRICFIELDS_PARAVIEW_XML}
  XML_DOCUMENTATION OFF)
