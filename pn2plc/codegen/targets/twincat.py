"""``--target twincat``: Beckhoff TwinCAT 3 PLC objects, one file per POU, interface and type.

A folder without a ``.plcproj``: ``<POU>.TcPOU`` for each program and FB,
``<ITF>.TcIO`` for each interface, ``<TYPE>.TcDUT`` for each data type, each a
``TcPlcObject`` holding one object as TwinCAT writes it (the layout of TcUnit's
sources, ``tests/data/twincat``): UTF-8 with a byte order mark, LF line ends,
two-space indentation, the IEC text of each declaration and ST body in a CDATA
section, methods, properties (with their ``Get``/``Set`` accessors) and actions
as child elements after the POU's implementation, sorted by name. TwinCAT
closes a POU, method or accessor itself, so no ``END_FUNCTION_BLOCK``,
``END_METHOD`` ... is written.

The dialect is CODESYS' (TwinCAT 3 PLC is built on it), so the traits are the
base's; the service FBs carry their ST translation, as on the ``st`` target.

Every ``Id`` is a GUID derived from names only (uuid5 over :data:`NAMESPACE` and
``<project>/<object>[/<member>[/Get|Set]]``): the same net writes the same bytes,
and regenerating keeps the ids TwinCAT knows the objects by.
"""

from __future__ import annotations

import uuid

from pn2plc.codegen.targets.base import Target, register

NAMESPACE = uuid.UUID("5344b1f4-4ea1-4ed9-bfad-321fb8036c6e")  # fixed for good: it makes the ids
OBJECT_VERSION = "1.1.0.1"  # TcPlcObject/@Version, the file format of every TwinCAT 3.1 build
# TcPlcObject/@ProductVersion: the TwinCAT build that last saved the file. TwinCAT does not need it
# (TcUnit's sources dropped it, tests/data/twincat/SOURCES.md); 3.1.4024 is the build most projects use.
PRODUCT_VERSION = "3.1.4024.0"
BOM = b"\xef\xbb\xbf"
SUFFIX = {"POU": ".TcPOU", "Itf": ".TcIO", "DUT": ".TcDUT"}


def guid(*path: str) -> str:
    """TwinCAT's ``{xxxxxxxx-...}`` form of the name-based UUID of an object path."""
    return "{" + str(uuid.uuid5(NAMESPACE, "/".join(path))) + "}"


def cdata(text: str) -> str:
    """``text`` as one CDATA section, or several where it holds ``]]>`` (which would end it):
    an XML reader joins them back into the same text."""
    return "<![CDATA[" + text.replace("]]>", "]]]]><![CDATA[>") + "]]>"


@register
class Twincat(Target):
    name = "twincat"
    help = "Beckhoff TwinCAT 3 PLC objects: one .TcPOU per POU, .TcIO, .TcDUT (service FBs lowered to ST)"
    container = "tc-objects"
    # identifier_limit None: Beckhoff's TwinCAT 3 PLC help, "Identifier", documents no length limit.

    @classmethod
    def emit(cls, project, plan, options):
        files = {}
        for view in object_views(project):
            files[view["name"] + SUFFIX[view["tag"]]] = BOM + render_object(view).encode("utf-8")
        program = project.pou(plan.program)
        marked = render_object(pou_object(project, program, body="\0"))
        first_line = marked[:marked.index("\0")].count("\n") + 1
        return files, program.name + SUFFIX["POU"], first_line


def render_object(view: dict) -> str:
    from pn2plc.codegen.render import render

    return render("twincat/object.xml.j2", o=view, version=OBJECT_VERSION, product_version=PRODUCT_VERSION)


def object_views(project) -> list:
    """The project's objects in project order: data types, interfaces, POUs."""
    from pn2plc.codegen.render import datatype_view, interface_view, plain_text

    views = [{"tag": "DUT", "name": dt.name, "id": guid(project.name, dt.name),
              "declaration": cdata(_with_header(project, dt.name + SUFFIX["DUT"],
                                                plain_text("datatype", datatype_view(dt)))),
              "body": None, "members": []} for dt in project.data_types]
    for itf in project.interfaces:
        members = [_method(project.name, itf.name, m) for m in itf.methods]
        members += [_property(project.name, itf.name, pr) for pr in itf.properties]
        views.append({"tag": "Itf", "name": itf.name, "id": guid(project.name, itf.name),
                      "declaration": cdata(_with_header(project, itf.name + SUFFIX["Itf"],
                                                        plain_text("interface", interface_view(itf)))),
                      "body": None, "members": _sorted(members)})
    views += [pou_object(project, pou) for pou in project.pous]
    return views


def pou_object(project, pou, body: str | None = None) -> dict:
    """The view of one POU; ``body`` replaces its ST text (to find where the body starts)."""
    from pn2plc.codegen.render import body_text, plain_text, pou_view
    from pn2plc.codegen.sfc_lower import lower_sfc

    pou = lower_sfc(pou)  # an SFC body as its ST translation (other POUs as they are)
    members = [_method(project.name, pou.name, m) for m in pou.methods]
    members += [_property(project.name, pou.name, pr) for pr in pou.properties]
    members += [{"tag": "Action", "name": a.name, "id": guid(project.name, pou.name, a.name),
                 "declaration": None, "accessors": [], "body": cdata(a.body.text)} for a in pou.actions]
    declaration = plain_text("pou", pou_view(pou))
    if pou.comment != project.header:  # the POU carrying the header as its comment says it already
        declaration = _with_header(project, pou.name + SUFFIX["POU"], declaration)
    return {"tag": "POU", "name": pou.name, "id": guid(project.name, pou.name), "declaration": cdata(declaration),
            "body": cdata(body if body is not None else body_text(pou.body)), "members": _sorted(members)}


def _method(project: str, owner: str, method) -> dict:
    from pn2plc.codegen.render import body_text, method_view, plain_text

    return {"tag": "Method", "name": method.name, "id": guid(project, owner, method.name),
            "declaration": cdata(plain_text("method", method_view(method))), "accessors": [],
            "body": None if method.body is None else cdata(body_text(method.body))}


def _property(project: str, owner: str, prop) -> dict:
    """A property with its accessors; an interface's (no bodies) declares them only."""
    from pn2plc.codegen.render import plain_text, property_view

    view = property_view(prop)
    accessors = []
    for tag, present, body in (("Get", prop.has_get, prop.get_body), ("Set", prop.has_set, prop.set_body)):
        if present:
            accessors.append({"tag": tag, "id": guid(project, owner, prop.name, tag), "declaration": cdata(""),
                              "body": None if body is None else cdata(body.text)})
    return {"tag": "Property", "name": prop.name, "id": guid(project, owner, prop.name),
            "declaration": cdata(plain_text("property", view)), "accessors": accessors, "body": None}


def _sorted(members: list) -> list:
    """Members by name, as TwinCAT orders them in the file (methods, properties and actions mixed)."""
    return sorted(members, key=lambda m: (m["name"].upper(), m["name"]))


def _header_home(project) -> str:
    """The file that says the project header: the POU carrying it as its comment (the coordination
    program), else the first object's."""
    for pou in project.pous:
        if project.header and pou.comment == project.header:
            return pou.name + SUFFIX["POU"]
    for tag, units in (("DUT", project.data_types), ("Itf", project.interfaces), ("POU", project.pous)):
        if units:
            return units[0].name + SUFFIX[tag]
    return ""


def _with_header(project, file_name: str, text: str) -> str:
    """``text`` after the header (in its home file) or the one-line pointer to it (elsewhere), as
    on the st target."""
    from pn2plc.codegen.emit_st import header_block, header_pointer

    if not project.header:
        return text
    home = _header_home(project)
    return (header_block(project.header) if file_name == home else header_pointer(project.header, home)) \
        + "\n" + text
