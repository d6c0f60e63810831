"""The second, independent ST parser: tree-sitter-iec61131-3-st.

Every emitted ST text must parse without ERROR or MISSING nodes. ST fragments
inside PLCopen XML (bodies, method bodies, declarations as plain text) are
wrapped into the smallest unit the grammar accepts."""

from __future__ import annotations

import re
from functools import lru_cache

from lxml import etree


@lru_cache(maxsize=1)
def parser():
    import tree_sitter
    import tree_sitter_iec61131_3_st as grammar

    return tree_sitter.Parser(tree_sitter.Language(grammar.language()))


def problems(text: str) -> list[str]:
    """ERROR/MISSING nodes as 'line:col: snippet' (empty: the text parses)."""
    data = text.encode("utf-8")
    tree = parser().parse(data)
    out = []
    stack = [tree.root_node]
    while stack:
        node = stack.pop()
        if node.type == "ERROR" or node.is_missing:
            snippet = data[node.start_byte:node.end_byte][:60].decode("utf-8", "replace")
            out.append(f"{node.start_point[0] + 1}:{node.start_point[1] + 1}: {node.type} {snippet!r}")
        stack.extend(node.children)
    return out


def _local(el) -> str:
    return etree.QName(el).localname


def xml_st_units(data: bytes) -> list[tuple[str, str]]:
    """(label, complete ST text) for each ST fragment of a PLCopen file."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    root = etree.fromstring(data, etree.XMLParser(huge_tree=True))
    units = []
    for el in root.iter():
        if not isinstance(el.tag, str) or _local(el) not in ("xhtml", "p"):
            continue
        text = el.text or ""
        holder = el.getparent()
        kind = _local(holder)
        owner = holder.getparent()
        if kind == "ST":
            units.append((f"body of {owner.getparent().get('name')}",
                          f"PROGRAM WRAPPED\n{text}\nEND_PROGRAM\n"))
        elif kind == "InterfaceAsPlainText" and text.strip():
            rest = re.sub(r"^(\s*\(\*.*?\*\))*\s*", "", text, flags=re.DOTALL)
            head = rest.split("\n")[0]
            word = head.split(" ")[0]
            if word in ("FUNCTION_BLOCK", "PROGRAM", "FUNCTION"):
                units.append((head, f"{text}\nEND_{word}\n"))
            elif word == "METHOD":
                units.append((head, f"FUNCTION_BLOCK WRAPPED\n{text}\nEND_METHOD\nEND_FUNCTION_BLOCK\n"))
            elif word == "PROPERTY":
                units.append((head, f"FUNCTION_BLOCK WRAPPED\n{text}\nGET\nEND_GET\nEND_PROPERTY\n"
                                    f"END_FUNCTION_BLOCK\n"))
            elif word == "INTERFACE":
                units.append((head, f"{text}\nEND_INTERFACE\n"))
            else:  # TYPE ... END_TYPE is complete
                units.append((head, text + "\n"))
        elif kind == "expression":
            pass
    for el in root.iter():
        if isinstance(el.tag, str) and _local(el) == "expression":
            units.append(("SFC condition", f"PROGRAM WRAPPED\nX := {el.text};\nEND_PROGRAM\n"))
    return units
