"""``--target st``: one plain .st file per POU, data type and interface (SFC bodies lowered to ST)."""

from __future__ import annotations

from pn2plc import iec
from pn2plc.codegen.render import datatype_view, interface_view, pou_view, render


def header_block(header: str) -> str:
    return f"(* {header} *)" if header else ""


def _file_header(pou: iec.Pou, header: str) -> str:
    # A POU that carries the project header as its own comment does not repeat it.
    return "" if pou.comment == header else header_block(header)


def pou_text(pou: iec.Pou, header: str = "") -> str:
    if isinstance(pou.body, iec.SfcBody):
        from pn2plc.codegen.sfc_lower import lower_sfc

        pou = lower_sfc(pou)
    return render("st/pou.st.j2", p=pou_view(pou), header=_file_header(pou, header)) + "\n"


def body_offset(pou: iec.Pou, header: str = "") -> int:
    """File line of the first body line of ``pou`` in its .st file."""
    view = pou_view(pou, body="\0")
    text = render("st/pou.st.j2", p=view, header=_file_header(pou, header))
    return text[:text.index("\0")].count("\n") + 1


def emit(project: iec.Project) -> dict:
    """{file name: text} in project order (data types, interfaces, POUs)."""
    files = {}
    header = project.header
    for dt in project.data_types:
        files[f"{dt.name}.st"] = render("st/datatype.st.j2", dt=datatype_view(dt), header=header_block(header)) + "\n"
    for itf in project.interfaces:
        files[f"{itf.name}.st"] = render("st/interface.st.j2", i=interface_view(itf),
                                         header=header_block(header)) + "\n"
    for pou in project.pous:
        files[f"{pou.name}.st"] = pou_text(pou, header)
    return files
