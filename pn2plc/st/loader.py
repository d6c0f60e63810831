"""Load IEC projects: PLCopen XML (TC6 v2.01 / CODESYS tc6_0200), TwinCAT 3 object files
(``.TcPOU``... or a folder of them), Siemens SCL sources (``.scl``, ``.db``, ``.udt``) or ``.st``
text, into one AST."""

from __future__ import annotations

import os
import re

from pn2plc.st import ast as A
from pn2plc.st.errors import StError
from pn2plc.st.parser import parse_text
from pn2plc.st.scl import is_scl_file, load_scl_text
from pn2plc.st.twincat import is_twincat_file, load_twincat_bytes


def load_project_text(text: str, name: str = "<text>") -> A.Project:
    """Parse ST source (or PLCopen XML, recognised by its first element; a TwinCAT object or SCL
    source, recognised by the suffix of ``name``) held in a string."""
    stripped = text.lstrip("\ufeff \t\r\n")
    if is_scl_file(name):
        return load_scl_text(text, name)
    if is_twincat_file(name):
        return load_twincat_bytes(text.encode("utf-8"), name)
    if stripped.startswith("<"):
        from pn2plc.st.plcopen import load_plcopen_bytes
        return load_plcopen_bytes(text.encode("utf-8"), name)
    project = parse_text(text, file=name)
    project.files.append(name)
    _name_global_lists(project, name)
    return project


def _name_global_lists(project: A.Project, file_name: str) -> None:
    """VAR_GLOBAL blocks of a .st file form a global list named after the file (``GVL.st`` ->
    ``GVL.x``, as CODESYS/TwinCAT name a GVL object), unless the stem is not an identifier or
    clashes with a declaration. Unqualified access keeps working either way."""
    stem = os.path.splitext(os.path.basename(file_name))[0].upper()
    if not re.fullmatch(r"[A-Z_][A-Z0-9_]*", stem) or stem in project.pous or stem in project.types \
            or stem in project.interfaces:
        return
    for gv in project.globals:
        if gv.name is None:
            gv.name = stem


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _files_of(path) -> list:
    """``path`` itself, or for a folder (a TwinCAT PLC project's, or SCL sources such as
    ``generate --target s7`` writes) its TwinCAT object files and SCL sources, sorted."""
    if not os.path.isdir(path):
        return [path]
    found = sorted(os.path.join(folder, f) for folder, _, files in os.walk(path) for f in files
                   if is_twincat_file(f) or is_scl_file(f))
    if not found:
        raise StError("the folder holds no TwinCAT object files (.TcPOU, .TcDUT, .TcIO, .TcGVL) "
                      "and no SCL sources (.scl, .db, .udt)", file=os.fspath(path))
    return found


def load_project(path_or_paths, *, keep_going: bool = False) -> A.Project:
    """Load one file or several (their declarations are merged into one project).

    ``keep_going``: a PLCopen POU (or TwinCAT object) whose body does not parse is left out and its error kept in
    ``project.errors`` instead of stopping the load (the checker reports every POU)."""
    paths = [path_or_paths] if isinstance(path_or_paths, (str, os.PathLike)) else list(path_or_paths)
    paths = [found for p in paths for found in _files_of(p)]
    if not paths:
        raise StError("no input files")
    project = A.Project()
    for p in paths:
        p = os.fspath(p)
        name = os.path.basename(p)
        try:
            with open(p, "rb") as fh:
                data = fh.read()
        except OSError as e:
            raise StError(f"cannot read: {e.strerror}", file=p) from None
        if is_twincat_file(p):
            part = load_twincat_bytes(data, name, keep_going)
        elif is_scl_file(p):
            part = load_scl_text(_decode(data), name)
        elif p.lower().endswith(".xml") or data.lstrip(b"\xef\xbb\xbf \t\r\n").startswith(b"<"):
            from pn2plc.st.plcopen import load_plcopen_bytes
            part = load_plcopen_bytes(data, name, keep_going)
        else:
            part = parse_text(_decode(data), file=name)
            part.files.append(name)
            _name_global_lists(part, name)
        project.merge(part)
    return project
