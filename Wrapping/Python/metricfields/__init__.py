"""MetricFields: frame fields for hexahedral meshing in a user-defined metric.

The VTK filters of the MetricFields::Filters module, usable like any vtkmodules class::

    import metricfields
    mesher = metricfields.vtkMFTetrahedralize()
"""
from .MetricFieldsFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
