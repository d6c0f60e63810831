"""TwinCAT 3 PLC objects (``.TcPOU``, ``.TcDUT``, ``.TcIO``, ``.TcGVL``) into the ST AST.

A TwinCAT object file is a ``TcPlcObject`` XML element holding IEC text in CDATA
pieces: a POU's declaration and ST body, then each method, property accessor and
action with its own declaration and body. TwinCAT leaves the closing keywords
implicit (no ``END_FUNCTION_BLOCK``, ``END_METHOD``, ``END_GET``...). Here the
pieces are joined into the ST text the parser reads, with those keywords added,
and every piece is placed at its own line and column of the XML file, so that a
parse or type error points into the file the engineer edits.

Only ST bodies are read. FBD, LD, CFC and IL bodies are kept as bodies that are
not executed (``st check`` reports such a POU as not executable, as for PLCopen
projects); an SFC body is refused with its location (TwinCAT writes its charts
in its own XML, which is not read).
"""

from __future__ import annotations

import re

from lxml import etree

from pn2plc.st import ast as A
from pn2plc.st.errors import StError
from pn2plc.st.parser import parse_text

SUFFIXES = (".tcpou", ".tcdut", ".tcio", ".tcgvl")
_BODY_LANGUAGES = ("ST", "SFC", "FBD", "LD", "CFC", "IL")
# The POU keyword after leading comments and pragmas (the lexer reports errors in them later).
_FIRST_WORD = re.compile(r"(?:\s+|//[^\n]*|\(\*.*?\*\)|/\*.*?\*/|\{[^}]*\})*\s*(PROGRAM|FUNCTION_BLOCK|FUNCTION)\b",
                         re.IGNORECASE | re.DOTALL)


def is_twincat_file(path: str) -> bool:
    return path.lower().endswith(SUFFIXES)


def load_twincat_bytes(data: bytes, name: str, keep_going: bool = False) -> A.Project:
    """One TwinCAT object file as a project (its global list is named after the GVL).

    ``keep_going``: text that does not parse leaves the object out, its error kept in
    ``project.errors`` (the checker reports every object of a folder)."""
    parser = etree.XMLParser(resolve_entities=False, no_network=True, huge_tree=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as e:
        line, column = e.position
        raise StError(f"not well-formed XML: {e.msg}", file=name, line=line, column=column) from None
    if root.tag != "TcPlcObject":
        raise StError(f"not a TwinCAT PLC object (root element <{root.tag}>, expected <TcPlcObject>)",
                      file=name, line=root.sourceline)
    objects = [child for child in root if isinstance(child.tag, str)]
    if not objects:
        raise StError("the TcPlcObject holds no POU, DUT, interface or GVL", file=name, line=root.sourceline)
    text = _Text(name, data.decode("utf-8-sig", errors="replace").splitlines())
    try:
        project = _parse(objects, text)
    except StError as e:
        if not keep_going:
            raise
        project = A.Project()  # the checker reports the object as an error and goes on
        e.pou = e.pou or (objects[0].get("Name") or "?").upper()
        project.errors.append(e)
    project.files.append(name)
    return project


def _parse(objects, text: "_Text") -> A.Project:
    gvl_names = []
    for element in objects:
        if element.tag == "POU":
            _pou(element, text)
        elif element.tag == "Itf":
            _interface(element, text)
        elif element.tag == "DUT":
            text.piece(_declaration(element, text))
        elif element.tag == "GVL":
            text.piece(_declaration(element, text))
            gvl_names.append(element.get("Name"))
        else:
            raise StError(f"unknown TwinCAT object <{element.tag}> (expected POU, DUT, Itf or GVL)",
                          file=text.file, line=element.sourceline)
    project = parse_text(text.source(), file=text.file)
    for gv, gvl in zip((g for g in project.globals if g.name is None), gvl_names):
        if gvl:
            gv.name = gvl.upper()
    for (pou, member), language in text.graphical.items():  # as the PLCopen reader has them
        owner = project.pous[pou]
        if member is None:
            owner.body = A.Body(language)
        else:
            for body_owner in (*owner.methods, *owner.actions):
                if body_owner.name == member:
                    body_owner.body = A.Body(language)
    return project


class _Text:
    """ST source assembled from CDATA pieces, each at its line and column in the XML file."""

    def __init__(self, file: str, raw_lines: list[str]):
        self.file = file
        self.raw_lines = raw_lines  # the XML file's own lines, to find where a CDATA starts
        self.lines = [""]  # lines[i] is line i + 1 of the file
        self.graphical: dict = {}  # (POU, method or action or None) -> language of a body not read

    def piece(self, cdata: "_Cdata | None") -> None:
        if cdata is None or not cdata.text.strip():
            return
        line, column = cdata.line, cdata.column
        if line < len(self.lines) or (line == len(self.lines) and len(self.lines[-1]) >= column):
            # only when a piece starts where earlier text already is (not TwinCAT's layout):
            # keep going on a new line, the positions are then off by the lines it needed
            line, column = len(self.lines) + 1, 1
        while len(self.lines) < line:
            self.lines.append("")
        current = self.lines[-1]
        parts = cdata.text.split("\n")
        self.lines[-1] = current + " " * (column - 1 - len(current)) + parts[0]
        self.lines.extend(parts[1:])

    def keyword(self, word: str) -> None:
        """A closing keyword TwinCAT leaves implicit, on a line of its own after the text so far."""
        self.lines.append(word)

    def source(self) -> str:
        return "\n".join(self.lines) + "\n"


class _Cdata:
    def __init__(self, text: str, line: int, column: int):
        self.text, self.line, self.column = text, line, column


def _cdata(element, text: _Text) -> "_Cdata | None":
    """The text of ``element`` with the line and column where it starts in the file."""
    if element is None or not (element.text or "").strip():
        return None
    # lxml knows the element's line only; the CDATA starts after its start tag on that
    # line in what TwinCAT writes (<Declaration><![CDATA[...).
    line = element.sourceline or 1
    raw = text.raw_lines[line - 1] if line <= len(text.raw_lines) else ""
    marker = raw.find("<![CDATA[", max(raw.find("<" + element.tag), 0))
    column = marker + len("<![CDATA[") + 1 if marker >= 0 else 1
    return _Cdata(element.text.replace("\r\n", "\n").replace("\r", "\n"), line, column)


def _declaration(element, text: _Text) -> "_Cdata | None":
    return _cdata(element.find("Declaration"), text)


def _body(element, text: _Text, pou: str, member: str | None = None) -> None:
    implementation = element.find("Implementation")
    if implementation is None:
        return
    for language in _BODY_LANGUAGES:
        body = implementation.find(language)
        if body is None:
            continue
        if language == "ST":
            text.piece(_cdata(body, text))
        elif language == "SFC" or element.tag in ("Get", "Set"):
            where = f"{pou}.{member}" if member else pou
            raise StError(f"{where}: a {language} body; only ST is read here (TwinCAT's SFC charts and "
                          f"graphical property accessors are not: export the project as PLCopen XML)",
                          file=text.file, line=body.sourceline, pou=where)
        else:  # FBD, LD, CFC, IL: kept as a body that is not executed, as in PLCopen projects
            text.graphical[(pou.upper(), member.upper() if member else None)] = language
        return


def _pou(element, text: _Text) -> None:
    name = element.get("Name", "?")
    declaration = _declaration(element, text)
    if declaration is None:
        raise StError(f"POU {name}: no declaration", file=text.file, line=element.sourceline, pou=name)
    kind = _pou_kind(declaration.text)
    if kind is None:
        raise StError(f"POU {name}: the declaration starts no PROGRAM, FUNCTION_BLOCK or FUNCTION",
                      file=text.file, line=declaration.line, pou=name)
    text.piece(declaration)
    _body(element, text, name)
    _members(element, text, name)
    text.keyword("END_" + kind)


def _members(element, text: _Text, owner: str, interface: bool = False) -> None:
    for member in element:
        if member.tag == "Method":
            text.piece(_declaration(member, text))
            if not interface:
                _body(member, text, owner, member.get("Name"))
            text.keyword("END_METHOD")
        elif member.tag == "Property":
            text.piece(_declaration(member, text))
            for accessor in member:
                if accessor.tag in ("Get", "Set"):
                    word = accessor.tag.upper()
                    text.keyword(word)
                    text.piece(_declaration(accessor, text))
                    if not interface:
                        _body(accessor, text, owner, member.get("Name"))
                    text.keyword("END_" + word)
            text.keyword("END_PROPERTY")
        elif member.tag == "Action" and not interface:
            text.keyword(f"ACTION {member.get('Name')}:")
            _body(member, text, owner, member.get("Name"))
            text.keyword("END_ACTION")


def _interface(element, text: _Text) -> None:
    text.piece(_declaration(element, text))
    _members(element, text, element.get("Name", "?"), interface=True)
    text.keyword("END_INTERFACE")


def _pou_kind(declaration: str) -> str | None:
    """PROGRAM, FUNCTION_BLOCK or FUNCTION: the first keyword of the declaration after comments and pragmas."""
    found = _FIRST_WORD.match(declaration)
    return found.group(1).upper() if found else None
