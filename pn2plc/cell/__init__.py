"""Robotic cells described by resource and task tables (thesis chapter 4).

A cell is read from ``cell.yaml`` (:mod:`pn2plc.cell.reader`) into the model of
:mod:`pn2plc.cell.model`; :mod:`pn2plc.cell.blocks` builds the net of every
block (section 4.2.1), :mod:`pn2plc.cell.merge` merges tasks with the resources
they use into the coloured model (section 4.2.2) and :mod:`pn2plc.cell.unfold`
turns that into an ordinary :class:`pn2plc.model.PetriNet` with a map back to
the cell. :mod:`pn2plc.cell.deadlocks` explains deadlocks in the cell's terms
and :mod:`pn2plc.cell.prevention` adds a liveness-enforcing supervisor.
"""

from pn2plc.cell.model import Cell
from pn2plc.cell.reader import parse_cell_yaml, read_cell_yaml

__all__ = ["Cell", "read_cell_yaml", "parse_cell_yaml"]
