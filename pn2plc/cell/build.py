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


def check_program(built: BuiltCell) -> None:
    """What ``generate`` would refuse in the built net, located on the block of the cell it comes from."""
    from pn2plc.errors import ModelError
    from pn2plc.validate import validate_net

    try:
        validate_net(built.net)
    except ModelError as error:
        cell = built.cell
        block = None
        element = error.element or ""
        name = element.split("'")[1] if element.count("'") >= 2 else ""
        if element.startswith("instance "):
            owner = {i: b for b, names in cell.instances.items() for i in names}
            block = owner.get(name)
        elif element.startswith("transition "):
            block = built.unfolding.cell_map["transitions"].get(name, {}).get("block")
        elif element.startswith("place "):
            block = built.unfolding.cell_map["places"].get(name, {}).get("block")
        where = cell.block(block).where if block else (None, None)
        noun = "task" if block and cell.block(block).is_task else "resource"
        raise ModelError(f"{element}: {error.message}" if element else error.message, file=cell.source,
                         line=where[0], column=where[1],
                         element=f"{noun} '{block}'" if block else None) from None


def build_cell(cell: Cell) -> BuiltCell:
    model = build_coloured_model(cell)
    return BuiltCell(cell=cell, model=model, unfolding=unfold(model))


def build_cell_file(path) -> BuiltCell:
    return build_cell(read_cell_yaml(path))
