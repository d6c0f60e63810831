"""``--target st``: one plain .st file per POU, data type and interface (SFC bodies lowered to ST).

The project header is said once: in the file of the POU that carries it as its comment
(the coordination program), or else in the first file; every other file starts with a
one-line pointer to that file."""

from __future__ import annotations

from pn2plc import iec
from pn2plc.codegen.render import datatype_view, interface_view, pou_view, render


def header_block(header: str) -> str:
    return f"(* {header} *)" if header else ""


def header_pointer(header: str, home: str) -> str:
    """The one line a file other than the header's own starts with."""
    first = header.split("\n", 1)[0]
    return f"(* {first} The project header is in {home}. *)" if header else ""


def _file_header(pou: iec.Pou, header: str) -> str:
    # A POU that carries the project header as its own comment does not repeat it.
    return "" if pou.comment == header else header_block(header)


def _lowered(pou: iec.Pou) -> iec.Pou:
    if isinstance(pou.body, iec.SfcBody):
        from pn2plc.codegen.sfc_lower import lower_sfc

        return lower_sfc(pou)
    return pou


def pou_text(pou: iec.Pou, header: str = "") -> str:
    pou = _lowered(pou)
    return render("st/pou.st.j2", p=pou_view(pou), header=_file_header(pou, header)) + "\n"


def body_offset(pou: iec.Pou, header: str = "") -> int:
    """File line of the first body line of ``pou`` in its .st file."""
    view = pou_view(pou, body="\0")
    text = render("st/pou.st.j2", p=view, header=_file_header(pou, header))
    return text[:text.index("\0")].count("\n") + 1


def header_home(project: iec.Project) -> str:
    """The file that holds the project header."""
    for pou in project.pous:
        if project.header and pou.comment == project.header:
            return f"{pou.name}.st"
    units = [*project.data_types, *project.interfaces, *project.pous]
    return f"{units[0].name}.st" if units else ""


def emit(project: iec.Project) -> dict:
    """{file name: text} in project order (data types, interfaces, POUs)."""
    files = {}
    header = project.header
    home = header_home(project)

    def head(name: str) -> str:
        return header_block(header) if name == home else header_pointer(header, home)

    for dt in project.data_types:
        name = f"{dt.name}.st"
        files[name] = render("st/datatype.st.j2", dt=datatype_view(dt), header=head(name)) + "\n"
    for itf in project.interfaces:
        name = f"{itf.name}.st"
        files[name] = render("st/interface.st.j2", i=interface_view(itf), header=head(name)) + "\n"
    for pou in project.pous:
        name = f"{pou.name}.st"
        if pou.comment == header:  # the header is this POU's own comment
            files[name] = pou_text(pou)
        else:
            files[name] = render("st/pou.st.j2", p=pou_view(_lowered(pou)), header=head(name)) + "\n"
    return files
