"""Service function blocks: specs in YAML, the ECSFC builder, the shipped FB library.

``load_spec`` reads one spec (``library/services/README.md`` documents the
format); ``Library`` finds specs by type name and orders their dependencies;
``build_pou`` turns a spec into a POU of the IEC model (``pn2plc.iec``)
with an SFC body (``form="sfc"``, codesys target) or the same ECSFC translated
to ST (``form="st"``); ``bind_instances`` checks a net's ``instances`` against
the library and gives their input assignments.
"""

from pn2plc.services.build import build_interface, build_pou, parse_type
from pn2plc.services.ecsfc import Chart, build_chart
from pn2plc.services.library import InstanceBinding, Library, bind_instances, codegen_catalog
from pn2plc.services.spec import FbSpec, ServiceSpec, load_spec, load_spec_text

__all__ = ["load_spec", "load_spec_text", "FbSpec", "ServiceSpec", "Library", "bind_instances",
           "InstanceBinding", "codegen_catalog", "build_pou", "build_interface", "build_chart", "Chart",
           "parse_type"]
