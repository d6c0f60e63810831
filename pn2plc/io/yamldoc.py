"""Read a YAML file into plain values that remember where each value came from.

PyYAML's ``safe_load`` loses positions, silently keeps the last of two equal
keys and expands aliases without bound. Here the file is *composed* (a node
tree with line/column marks) and the values are built from that tree by hand,
so that

- every value (and every key) can be traced back to ``file:line:column``;
- duplicate mapping keys are errors;
- aliases are expanded within a budget (a "billion laughs" file is refused)
  and recursive aliases are refused;
- only the plain YAML types exist (text, integers, floats, booleans, null,
  lists, mappings); other tags are refused;
- mapping keys are always text (``{1: 2}`` has the key ``"1"``), so a place
  called ``on`` or ``1`` means what it says.

Paths are tuples of mapping keys and list indices, as in jsonschema's
``error.absolute_path``.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from pn2plc.errors import Pn2plcError

MAX_BYTES_ENV = "PN2PLC_MAX_INPUT_BYTES"


class _DefaultLimit(int):
    """The default size limit: an int that the environment may override (see read_text)."""


DEFAULT_MAX_BYTES = _DefaultLimit(16 * 1024 * 1024)
# Extra nodes that aliases may add on top of the nodes actually written.
ALIAS_BUDGET = 100_000

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DECIMAL = re.compile(r"[-+]?[0-9]+\Z")
_TAG = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_TAG + t for t in ("str", "int", "float", "bool", "null", "timestamp")}


def read_text(path, *, max_bytes: int | None = DEFAULT_MAX_BYTES, what: str = "file") -> str:
    """The UTF-8 text of ``path``; refuses missing, oversized and non-UTF-8 files.

    The size is checked before anything is read, so a huge file costs nothing.
    ``max_bytes=None`` means no limit; the default limit (16 MiB) can be changed
    with the environment variable ``PN2PLC_MAX_INPUT_BYTES``. A UTF-8 byte-order
    mark is dropped.
    """
    name = str(path)
    max_bytes = effective_limit(max_bytes)
    path = Path(path)
    try:
        size = path.stat().st_size
    except FileNotFoundError:
        raise Pn2plcError(f"{what} not found", file=name) from None
    except OSError as exc:
        raise Pn2plcError(f"cannot read {what}: {exc.strerror or exc}", file=name) from None
    if path.is_dir():
        raise Pn2plcError(f"is a folder, not a {what}", file=name)
    if max_bytes is not None and size > max_bytes:
        raise Pn2plcError(f"{what} is {size} bytes, more than the limit of {max_bytes} bytes "
                          f"(set {MAX_BYTES_ENV} to raise it if the file is meant to be this large)", file=name)
    try:
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1 if max_bytes is not None else -1)
    except OSError as exc:
        raise Pn2plcError(f"cannot read {what}: {exc.strerror or exc}", file=name) from None
    if max_bytes is not None and len(data) > max_bytes:  # grew meanwhile, or a device
        raise Pn2plcError(f"{what} is more than the limit of {max_bytes} bytes", file=name)
    return decode_utf8(data, name)


def effective_limit(max_bytes: int | None) -> int | None:
    """``max_bytes`` as given, except that the default limit yields to ``PN2PLC_MAX_INPUT_BYTES``."""
    if not isinstance(max_bytes, _DefaultLimit):
        return max_bytes
    value = os.environ.get(MAX_BYTES_ENV, "").strip()
    if not value:
        return int(max_bytes)
    if not value.isdigit() or int(value) <= 0:
        raise Pn2plcError(f"{MAX_BYTES_ENV} must be a positive number of bytes, not {value!r}")
    return int(value)


def decode_utf8(data: bytes, name: str) -> str:
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise Pn2plcError("the file is UTF-16; save it as UTF-8", file=name, line=1, column=1)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise Pn2plcError(f"not valid UTF-8: byte 0x{data[exc.start]:02x} at byte offset {exc.start} "
                          "(save the file as UTF-8)", file=name, line=line, column=column) from None
    return text[1:] if text.startswith("\ufeff") else text


@dataclass
class Document:
    """Plain values of a YAML document plus the node behind every path."""

    data: object
    file: str
    text: str
    values: dict = field(default_factory=dict, repr=False)  # path -> value node
    keys: dict = field(default_factory=dict, repr=False)  # path -> key node of that entry

    def node(self, path, *, key: bool = False):
        """The node at ``path`` (its key node with ``key=True``), else the nearest ancestor's."""
        path = tuple(path)
        if key and path in self.keys:
            return self.keys[path]
        while path not in self.values and path:
            path = path[:-1]
        return self.values.get(path)

    def position(self, path, *, key: bool = False) -> tuple[int | None, int | None]:
        node = self.node(path, key=key)
        if node is None:
            return None, None
        return node.start_mark.line + 1, node.start_mark.column + 1

    def text_position(self, path, offset: int) -> tuple[int | None, int | None]:
        """Line/column of character ``offset`` inside the text scalar at ``path``.

        Exact for one-line scalars written without escapes; otherwise the
        scalar's start (folded or escaped text has no 1:1 column mapping).
        """
        node = self.node(path)
        line, column = self.position(path)
        if node is None or not isinstance(node, yaml.ScalarNode):
            return line, column
        start, end = node.start_mark, node.end_mark
        if start.line != end.line:
            return line, column
        lines = self.text.split("\n")
        if start.line >= len(lines):
            return line, column
        raw = lines[start.line][start.column:end.column]
        if node.style in ("'", '"') and raw[1:-1] == node.value:
            return line, column + 1 + offset
        if not node.style and raw == node.value:  # plain: None (PyYAML) or "" (libyaml)
            return line, column + offset
        return line, column

    def error(self, message: str, path=(), *, key: bool = False, element: str | None = None,
              offset: int | None = None) -> Pn2plcError:
        if offset is not None:
            line, column = self.text_position(path, offset)
        else:
            line, column = self.position(path, key=key)
        return Pn2plcError(message, file=self.file, line=line, column=column, element=element)


def load_yaml_file(path, *, max_bytes: int | None = DEFAULT_MAX_BYTES, lenient_under=(),
                   what: str = "file") -> Document:
    """Read and compose ``path``; see :func:`load_yaml_text`."""
    return load_yaml_text(read_text(path, max_bytes=max_bytes, what=what), str(path),
                          lenient_under=lenient_under)


def load_yaml_text(text: str, name: str = "<input>", *, lenient_under=()) -> Document:
    """Compose ``text`` and build its values.

    Integers must be written in decimal (YAML 1.1 would read ``010`` as 8 and
    ``1:30`` as 90); top-level sections named in ``lenient_under`` keep the
    plain YAML 1.1 reading (free-form data carried through untouched).
    An empty document is an error.
    """
    try:
        root = yaml.compose(text, Loader=_Loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or "syntax error"
        if exc.context and not exc.context.startswith("while"):  # composer: "expected a single document"
            problem = f"{exc.context}, {problem}"
        elif exc.context and exc.context_mark is not None and mark is not exc.context_mark:
            problem += f" ({exc.context} started on line {exc.context_mark.line + 1})"
        if mark is not None and text[mark.index:mark.index + 1] == "\t":
            problem = "a tab character cannot be used here (indent YAML with spaces)"
        raise Pn2plcError(f"YAML syntax error: {problem}", file=name,
                          line=mark.line + 1 if mark else None,
                          column=mark.column + 1 if mark else None) from None
    except yaml.reader.ReaderError as exc:
        # libyaml reports a byte offset; find the character in the text instead.
        found = yaml.reader.Reader.NON_PRINTABLE.search(text)
        position = found.start() if found else exc.position
        line = text.count("\n", 0, position) + 1
        column = position - (text.rfind("\n", 0, position) + 1) + 1
        raise Pn2plcError(f"character U+{exc.character:04X} is not allowed in a YAML file",
                          file=name, line=line, column=column) from None
    except yaml.YAMLError as exc:
        raise Pn2plcError(f"YAML error: {exc}", file=name) from None
    except RecursionError:
        raise Pn2plcError("YAML nesting is too deep", file=name) from None
    if root is None:
        raise Pn2plcError("the file is empty", file=name, line=1, column=1)
    # Without an anchor ('&') there is no alias to expand, and no need to count the tree.
    budget = _count_nodes(root, name) + ALIAS_BUDGET if "&" in text else math.inf
    builder = _Builder(name, set(lenient_under), budget)
    try:
        data = builder.build(root, ())
    except RecursionError:
        raise Pn2plcError("YAML nesting is too deep", file=name) from None
    return Document(data=data, file=name, text=text, values=builder.values, keys=builder.keys)


def _count_nodes(root, name) -> int:
    """Distinct nodes of the tree (aliases share nodes, so this is the written size)."""
    seen = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                stack.append(k)
                stack.append(v)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
    return len(seen)


def _short(tag: str) -> str:
    return "!!" + tag[len(_TAG):] if tag.startswith(_TAG) else tag


def _at(name, node, message, element=None) -> Pn2plcError:
    return Pn2plcError(message, file=name, line=node.start_mark.line + 1, column=node.start_mark.column + 1,
                       element=element)


_NOUNS = {"places": "place", "transitions": "transition", "constraints": "constraint"}


class _Builder:
    def __init__(self, name, lenient, budget):
        self.name = name
        self.lenient = lenient
        self.budget = budget
        self.values: dict = {}
        self.keys: dict = {}
        self.active: set[int] = set()
        self.constructor = yaml.constructor.SafeConstructor()

    def build(self, node, path):
        self.budget -= 1
        if self.budget < 0:
            raise _at(self.name, node, f"YAML aliases expand this file beyond {ALIAS_BUDGET} extra nodes; "
                                       "refusing it (write the values out instead)")
        self.values[path] = node
        if id(node) in self.active:
            raise _at(self.name, node, "recursive YAML alias (a value that contains itself)")
        if isinstance(node, yaml.ScalarNode):
            return self.scalar(node, path)
        self.active.add(id(node))
        try:
            if isinstance(node, yaml.SequenceNode):
                if node.tag != _TAG + "seq":
                    raise _at(self.name, node, f"unsupported YAML tag {_short(node.tag)} (plain lists only)",
                              self.element(path))
                return [self.build(item, path + (i,)) for i, item in enumerate(node.value)]
            if node.tag != _TAG + "map":
                raise _at(self.name, node, f"unsupported YAML tag {_short(node.tag)} (plain mappings only)",
                          self.element(path))
            out: dict = {}
            for key_node, value_node in self.entries(node):
                key = key_node.value
                self.keys[path + (key,)] = key_node
                out[key] = self.build(value_node, path + (key,))
            return out
        finally:
            self.active.discard(id(node))

    def entries(self, node):
        """Key/value node pairs with ``<<`` merges applied; duplicate keys refused."""
        explicit: dict[str, object] = {}
        merged: list = []
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise _at(self.name, key_node, "mapping keys must be plain text, not lists or mappings")
            if key_node.tag == _TAG + "merge":
                sources = value_node.value if isinstance(value_node, yaml.SequenceNode) else [value_node]
                for source in sources:
                    if not isinstance(source, yaml.MappingNode):
                        raise _at(self.name, source, "'<<' merges mappings only")
                    if id(source) in self.active:
                        raise _at(self.name, source, "recursive YAML alias (a value that contains itself)")
                    self.active.add(id(source))
                    try:
                        merged.extend(self.entries(source))
                    finally:
                        self.active.discard(id(source))
                continue
            first = explicit.get(key_node.value)
            if first is not None:
                raise _at(self.name, key_node, f"duplicate key '{key_node.value}' "
                                               f"(first on line {first.start_mark.line + 1})")
            explicit[key_node.value] = key_node
        pairs = []
        taken = set()
        for key_node, value_node in node.value:
            if key_node.tag != _TAG + "merge":
                pairs.append((key_node, value_node))
                taken.add(key_node.value)
        for key_node, value_node in merged:  # earlier merge sources win, explicit keys win
            if key_node.value not in taken:
                pairs.append((key_node, value_node))
                taken.add(key_node.value)
        return pairs

    def element(self, path) -> str | None:
        """``place 'a'`` for a path inside the places list (read off the nodes: values are not built yet)."""
        if len(path) < 2 or path[0] not in _NOUNS or not isinstance(path[1], int):
            return None
        item = self.values.get(path[:2])
        if isinstance(item, yaml.MappingNode):
            for key, value in item.value:
                if isinstance(key, yaml.ScalarNode) and key.value == "name" and isinstance(value, yaml.ScalarNode):
                    return f"{_NOUNS[path[0]]} '{value.value}'"
        elif isinstance(item, yaml.ScalarNode):
            return f"{_NOUNS[path[0]]} '{item.value}'"
        return f"{_NOUNS[path[0]]} #{path[1] + 1}"

    def scalar(self, node, path):
        tag = node.tag
        if tag not in _SCALAR_TAGS:
            raise _at(self.name, node, f"unsupported YAML tag {_short(tag)}", self.element(path))
        if tag == _TAG + "str" or tag == _TAG + "timestamp":
            return node.value
        if tag == _TAG + "null":
            return None
        lenient = bool(path) and path[0] in self.lenient
        if tag == _TAG + "int":
            if _DECIMAL.match(node.value):
                return int(node.value)
            if not lenient:
                raise _at(self.name, node, f"write integers in plain decimal, not {node.value!r} "
                                           "(or quote it to mean text)", self.element(path))
        try:
            return self.constructor.construct_object(node, deep=True)
        except (yaml.YAMLError, ValueError) as exc:
            raise _at(self.name, node, f"bad scalar {node.value!r}: {exc}") from None
