"""Validate a cell.yaml document against the shipped JSON Schema, with located messages."""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

from jsonschema import Draft202012Validator, validators

from pn2plc.io.schema_check import EXPECTED_TYPES, describe_value
from pn2plc.io.yamldoc import Document
from pn2plc.model import did_you_mean


def _strict_integer(checker, instance) -> bool:
    return isinstance(instance, int) and not isinstance(instance, bool)


_Validator = validators.extend(
    Draft202012Validator,
    type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer", _strict_integer),
)


@lru_cache(maxsize=1)
def cell_schema() -> dict:
    """The JSON Schema of cell.yaml (draft 2020-12), as shipped in the package."""
    source = resources.files("pn2plc.cell").joinpath("schema", "cell.schema.json")
    return json.loads(source.read_text(encoding="utf-8"))


@lru_cache(maxsize=1)
def _validator():
    return _Validator(cell_schema())


def element_of(data, path) -> str | None:
    """``resource 'Watcher'``, ``task 'Drilling'``, ``instances of 'Watcher'``."""
    if not isinstance(data, dict) or len(path) < 2:
        return None
    section = path[0]
    if section in ("resources", "tasks") and isinstance(path[1], int):
        items = data.get(section)
        item = items[path[1]] if isinstance(items, list) and path[1] < len(items) else None
        noun = section[:-1]
        if isinstance(item, dict) and isinstance(item.get("name"), str):
            return f"{noun} '{item['name']}'"
        return f"{noun} #{path[1] + 1}"
    if section == "instances":
        return f"instances of '{path[1]}'"
    return None


def _field(path) -> str:
    text = ""
    for part in path[2:]:
        text += f"[{part + 1}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def check_cell_schema(doc: Document) -> None:
    """Raise the first problem (in file order) as a located Pn2plcError."""
    if not isinstance(doc.data, dict):
        raise doc.error(f"a cell file is a mapping with 'resources', 'tasks' and 'instances', "
                        f"not {describe_value(doc.data)}")
    errors = list(_validator().iter_errors(doc.data))
    if not errors:
        return

    def order(error):
        line, column = doc.position(tuple(error.absolute_path))
        return (error.validator == "required", line or 0, column or 0)

    error = min(errors, key=order)
    path = tuple(error.absolute_path)
    element = element_of(doc.data, path)
    where = _field(path) if element else ".".join(str(p) for p in path)
    prefix = f"{where}: " if where else ""
    value, kind, key = error.instance, error.validator, False
    if kind == "additionalProperties":
        allowed = list(error.schema.get("properties", {}))
        extra = [k for k in value if k not in allowed] if isinstance(value, dict) else ["?"]
        path, key = path + (extra[0],), True
        message = f"{prefix}unknown key '{extra[0]}'{did_you_mean(extra[0], allowed)}; allowed: {', '.join(allowed)}"
    elif kind == "required":
        missing = [r for r in error.validator_value if r not in (value or {})]
        message = f"{prefix}missing key '{missing[0]}'"
    elif kind == "type":
        expected = error.validator_value if isinstance(error.validator_value, list) else [error.validator_value]
        names = " or ".join(EXPECTED_TYPES.get(e, e) for e in expected)
        message = f"{prefix}expected {names}, not {describe_value(value)}"
    elif kind == "enum":
        options = [str(o) for o in error.validator_value]
        message = f"{prefix}unknown value {value!r}{did_you_mean(str(value), options)}; " \
                  f"expected one of: {', '.join(options)}"
    elif kind == "pattern":
        message = f"{prefix}{value!r} is not a name (letters, digits and '_', starting with a letter)"
    elif kind in ("minItems", "minLength"):
        message = f"{prefix}must not be empty"
    elif kind == "uniqueItems":
        seen = []
        for index, item in enumerate(value):
            if item in seen:
                path = path + (index,)
                break
            seen.append(item)
        message = f"{prefix}{item!r} is listed twice"
    elif kind == "minimum":
        message = f"{prefix}must be at least {error.validator_value}, not {value}"
    else:
        message = f"{prefix}{error.message}"
    raise doc.error(message, path, key=key, element=element)
