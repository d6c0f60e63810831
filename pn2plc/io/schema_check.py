"""Validate a net.yaml document against the shipped JSON Schema, with located messages.

The schema (``schema/net.schema.json``) is the format's documentation; this
module runs it with jsonschema and turns the first problem (in file order) into
a Pn2plcError that names the file, line, column and element.

jsonschema walks a 100,000-transition net in tens of seconds, so a valid file
is first accepted by the same schema compiled to Python with fastjsonschema
(about 30 times faster); only a file it refuses is walked by jsonschema, whose
errors carry the paths the located message needs. The compiled schema uses
draft 4, whose ``integer`` is the strict one (1.0 is not an integer), and the
schema uses only keywords that mean the same in draft 4 and 2020-12; a test
checks that both validators agree.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

import fastjsonschema

from pn2plc.io.yamldoc import Document
from pn2plc.model import did_you_mean

ARC_STYLE = "arcStyle"
MATRIX_STYLE = "matrixStyle"
# Top-level keys that only the matrix style has.
MATRIX_KEYS = ("pre", "post", "m0", "uncontrollable", "timed", "priority", "signals")


def _strict_integer(checker, instance) -> bool:
    # jsonschema counts 1.0 as an integer; a marking written 1.0 is a mistake.
    return isinstance(instance, int) and not isinstance(instance, bool)


@lru_cache(maxsize=1)
def net_schema() -> dict:
    """The JSON Schema of net.yaml (draft 2020-12), as shipped in the package."""
    source = resources.files("pn2plc.io").joinpath("schema", "net.schema.json")
    return json.loads(source.read_text(encoding="utf-8"))


@lru_cache(maxsize=2)
def _flat_schema(style: str) -> dict:
    # The schema has no recursion, so its local $refs can be inlined once: validation of a
    # large net then spends no time resolving references (about 40% faster).
    schema = net_schema()
    definitions = schema["$defs"]

    def inline(node):
        if isinstance(node, dict):
            if "$ref" in node:  # siblings of a $ref are descriptions here, so merging is exact
                target = inline(definitions[node["$ref"].rsplit("/", 1)[-1]])
                return {**target, **{k: inline(v) for k, v in node.items() if k != "$ref"}}
            return {k: inline(v) for k, v in node.items()}
        if isinstance(node, list):
            return [inline(v) for v in node]
        return node

    flat = inline(definitions[style])
    flat["$schema"] = schema["$schema"]
    return flat


@lru_cache(maxsize=2)
def _validator(style: str):
    """The reference validator (jsonschema, draft 2020-12, strict integers): located errors."""
    # Imported here: a valid file never needs it, and importing it takes a tenth of a second.
    from jsonschema import Draft202012Validator, validators

    strict = validators.extend(
        Draft202012Validator,
        type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer", _strict_integer))
    return strict(_flat_schema(style))


@lru_cache(maxsize=2)
def _fast_validator(style: str):
    """The same schema compiled to Python (draft 4): True when the document is valid."""
    compiled = fastjsonschema.compile({**_flat_schema(style), "$schema": "http://json-schema.org/draft-04/schema#"})

    def is_valid(data) -> bool:
        try:
            compiled(data)
        except fastjsonschema.JsonSchemaValueException:
            return False
        return True

    return is_valid


def style_of(data) -> str:
    """Matrix style when any matrix-only top-level key is present, else arc style."""
    if isinstance(data, dict) and any(k in data for k in MATRIX_KEYS):
        return MATRIX_STYLE
    return ARC_STYLE


def check_schema(doc: Document) -> str:
    """Validate ``doc``; return its style or raise the first located problem."""
    if not isinstance(doc.data, dict):
        raise doc.error(f"a net file is a mapping with 'places' and 'transitions', not {describe_value(doc.data)}")
    style = style_of(doc.data)
    if _fast_validator(style)(doc.data):
        return style
    errors = list(_validator(style).iter_errors(doc.data))
    if not errors:
        return style

    def order(error):
        path = tuple(error.absolute_path)
        key = error.validator == "additionalProperties"
        line, column = doc.position(path + tuple(_extra_keys(error)[:1]), key=key) if key else doc.position(path)
        # A missing key is reported after concrete problems: its position is just the object's start,
        # and a misspelt key (reported as unknown, with a suggestion) is often the reason it is missing.
        return (error.validator == "required", line or 0, column or 0, len(path))

    first = min(errors, key=order)
    raise _located(doc, first, style)


def element_of(doc: Document, path) -> str | None:
    """``transition 'T3'`` for a path inside the transitions list, and so on."""
    data = doc.data
    if not path or not isinstance(data, dict):
        return None
    section = path[0]
    if section in ("places", "transitions", "constraints") and len(path) > 1 and isinstance(path[1], int):
        noun = {"places": "place", "transitions": "transition", "constraints": "constraint"}[section]
        items = data.get(section)
        item = items[path[1]] if isinstance(items, list) and path[1] < len(items) else None
        if isinstance(item, dict) and isinstance(item.get("name"), str):
            return f"{noun} '{item['name']}'"
        if isinstance(item, str):
            return f"{noun} '{item}'"
        return f"{noun} #{path[1] + 1}"
    if section == "instances" and len(path) > 1:
        return f"instance '{path[1]}'"
    return None


def _extra_keys(error) -> list:
    if error.validator != "additionalProperties" or not isinstance(error.instance, dict):
        return []
    allowed = set(error.schema.get("properties", {}))
    return [k for k in error.instance if k not in allowed]


EXPECTED_TYPES = {"object": "a mapping", "array": "a list", "string": "text", "integer": "an integer",
             "boolean": "true or false", "null": "nothing", "number": "a number"}


def describe_value(value) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        return f"the number {value!r}"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return repr(value)


def _field(path, element) -> str:
    """The part of the path below the element, readable: ``pre.S1``, ``marking``, ``pre[3][2]``."""
    rest = path[2:] if element else path
    text = ""
    for part in rest:
        text += f"[{part + 1}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def _located(doc: Document, error, style: str):
    path = tuple(error.absolute_path)
    element = element_of(doc, path)
    where = _field(path, element)
    prefix = f"{where}: " if where else ""
    value = error.instance
    kind = error.validator
    key = False
    if kind == "additionalProperties":
        extra = _extra_keys(error)
        allowed = list(error.schema.get("properties", {}))
        name = extra[0] if extra else "?"
        path = path + (name,)
        key = True
        hint = did_you_mean(name, allowed)
        if not hint and style == ARC_STYLE and not path[:-1] and name in MATRIX_KEYS:
            hint = " (matrix-style keys cannot be mixed with arc style)"
        if not hint and not path[:-1] and style == MATRIX_STYLE:
            hint = " (this is a matrix-style file because of its top-level matrix keys)"
        message = f"{prefix}unknown key '{name}'{hint}; allowed: {', '.join(allowed)}"
    elif kind == "type":
        expected = error.validator_value
        expected = expected if isinstance(expected, list) else [expected]
        names = " or ".join(EXPECTED_TYPES.get(e, e) for e in expected if e != "null")
        message = f"{prefix}expected {names}, not {describe_value(value)}"
        if isinstance(value, bool) and "string" in expected:
            node = doc.node(path)
            raw = getattr(node, "value", str(value).lower())
            message += f" (quote it: '{raw}')"
        elif isinstance(value, float) and "integer" in expected:
            message += " (whole numbers only)"
        elif style == ARC_STYLE and path[:1] == ("places",) and len(path) == 2 and isinstance(value, str):
            message += " (in arc style a place is written {name: ..., marking: ...})"
        elif style == MATRIX_STYLE and len(path) == 2 and path[0] in ("places", "transitions") \
                and isinstance(value, dict):
            keys = ", ".join(f"'{k}'" for k in MATRIX_KEYS if k in doc.data)
            message += f" (this is read as a matrix-style file because of its top-level {keys}; " \
                       "matrix style lists plain names)"
    elif kind == "required":
        missing = [r for r in error.validator_value if r not in (value or {})]
        message = f"{prefix}missing key '{missing[0] if missing else '?'}'"
    elif kind == "enum":
        options = error.validator_value
        hint = did_you_mean(str(value), [str(o) for o in options])
        message = f"{prefix}unknown value {value!r}{hint}; expected one of: {', '.join(map(str, options))}"
    elif kind == "minimum":
        if path[:1] == ("transitions",) and len(path) == 4 and path[2] in ("pre", "post"):
            message = f"{path[2]}: arc weight to '{path[3]}' must be a positive integer, not {value}"
        elif path[:1] in (("pre",), ("post",)) and len(path) == 3:
            message = (f"{path[0]}: negative entry {value} in row {path[1] + 1}{_row_name(doc, path[1])}, "
                       f"column {path[2] + 1}{_column_name(doc, path[2])}")
        elif path[:1] == ("m0",) and len(path) == 2:
            message = f"m0: negative marking {value} for place {path[1] + 1}{_row_name(doc, path[1])}"
        else:
            message = f"{prefix}must be at least {error.validator_value}, not {value}"
    elif kind in ("minLength", "minItems"):
        message = f"{prefix}must not be empty"
    elif kind == "uniqueItems":
        seen = []
        for index, item in enumerate(value):
            if item in seen:
                path = path + (index,)
                message = f"{prefix}{item!r} is listed twice"
                break
            seen.append(item)
        else:  # pragma: no cover - jsonschema reported a duplicate, so there is one
            message = f"{prefix}lists the same value twice"
    else:  # a keyword this module has no wording for: jsonschema's own
        message = f"{prefix}{error.message}"
    return doc.error(message, path, key=key, element=element)


def _row_name(doc, row) -> str:
    places = doc.data.get("places") if isinstance(doc.data, dict) else None
    if isinstance(places, list) and row < len(places) and isinstance(places[row], str):
        return f" (place '{places[row]}')"
    return ""


def _column_name(doc, column) -> str:
    names = doc.data.get("transitions") if isinstance(doc.data, dict) else None
    if isinstance(names, list) and column < len(names) and isinstance(names[column], str):
        return f" (transition '{names[column]}')"
    return ""
