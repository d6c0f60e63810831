"""cell.yaml -> (coloured model, unfolded net, map): the one pipeline every cell command runs."""

from __future__ import annotations

import json
from dataclasses import dataclass

from pn2plc.cell.merge import ColouredModel, build_coloured_model
from pn2plc.cell.model import Cell
from pn2plc.cell.reader import read_cell_yaml
from pn2plc.cell.unfold import Unfolding, unfold


@dataclass
class BuiltCell:
    cell: Cell
    model: ColouredModel
    unfolding: Unfolding

    @property
    def net(self):
        return self.unfolding.net

    def map_json(self) -> str:
        return json.dumps(self.unfolding.cell_map, indent=2) + "\n"


def build_cell(cell: Cell) -> BuiltCell:
    model = build_coloured_model(cell)
    return BuiltCell(cell=cell, model=model, unfolding=unfold(model))


def build_cell_file(path) -> BuiltCell:
    return build_cell(read_cell_yaml(path))
