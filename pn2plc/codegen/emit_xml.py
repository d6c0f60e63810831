"""``--target codesys`` and ``--target plcopen``: PLCopen TC6 XML.

codesys: namespace tc6_0200 (what CODESYS writes), UTF-8 BOM, 3S addData for
methods, properties, interfaces, inheritance, SFC settings and ObjectIds
(uuid5 of the object's path, so ids are stable across runs), and
InterfaceAsPlainText for every declaration. plcopen: plain TC6 v2.01
(tc6_0201), no vendor data, no OOP.

Texts (bodies, declarations, comments) pass through the templates as tokens
and are substituted after rendering, so template indentation never touches
code.
"""

from __future__ import annotations

import re
import uuid

from pn2plc import iec
from pn2plc.errors import Pn2plcError
from pn2plc.codegen.render import (datatype_view, interface_view, method_view, plain_text, pou_view,
                                   property_view, render, xml_attr, xml_text)

NS_CODESYS = "http://www.plcopen.org/xml/tc6_0200"
NS_TC6 = "http://www.plcopen.org/xml/tc6_0201"
_ID_NAMESPACE = uuid.uuid5(uuid.NAMESPACE_URL, "https://github.com/pn2plc/pn2plc/objectid")
SFC_FLAGS = ("EnableLimit", "Init", "Reset", "QuitError", "Pause", "Error", "Trans", "ErrorStep", "ErrorPOU",
             "CurrentStep", "Tip", "TipMode", "MaxFlags", "SFCErrorAnalyzation", "SFCErrorAnalyzationTable",
             "CurrentSteps")
# Attribute GUIDs CODESYS writes on SFC elements (see the reference notes, section 3).
G_NAME = "38391c6d-6d4a-42f8-8ee7-9f45e5adafa8"
G_INITIAL = "6844a48e-46c2-4cc8-a185-a478f3b99cc0"
G_QUALIFIER = "e174fc0d-80b0-4a9e-a530-ca239c249a50"
G_DURATION = "7d894980-aeea-405c-a0f6-e2b26429c58f"
G_PRIORITY = "8294df19-5962-4dee-a874-1051dabb0e3e"
G_01 = "01580b27-6378-448b-8ecb-0e4b795b58d6"
G_BC = "bc882c11-1e91-4dd8-a6b8-2075724ed18b"
G_62 = "62e1754b-7629-4e63-9cec-10ae0c536f1f"
G_23 = "23bdaa98-72ec-41f7-817b-9dede5697086"
_XML_NAMES = {"TIME_OF_DAY": "TOD", "DATE_AND_TIME": "DT", "STRING": "string", "WSTRING": "wstring"}


def object_id(*path: str) -> str:
    return str(uuid.uuid5(_ID_NAMESPACE, "/".join(path)))


class _Texts:
    """Code texts, and the XML of initial values, kept out of the template's
    indentation: a large net's constant tables are arrays of 100,000 values that
    the template would otherwise re-indent at every level of nesting."""

    def __init__(self):
        self.items: list[str] = []
        self.blocks: list[str] = []

    def __call__(self, text):
        if text is None:
            return None
        if text == "":
            return ""
        self.items.append(text)
        return f"\x00{len(self.items) - 1}\x00"

    def block(self, xml: str) -> str:
        """A token alone on its line; replaced by ``xml``, every line at the token's indentation."""
        self.blocks.append(xml)
        return f"\x01{len(self.blocks) - 1}\x01"

    def substitute(self, xml: str) -> str:
        def block(m):
            indent = m.group(1)
            return indent + self.blocks[int(m.group(2))].replace("\n", "\n" + indent)

        xml = re.sub("(?m)^([ \t]*)\x01(\\d+)\x01", block, xml)
        return re.sub("\x00(\\d+)\x00", lambda m: xml_text(self.items[int(m.group(1))]), xml)


def xml_type(t: iec.Type) -> dict:
    if isinstance(t, iec.Elementary):
        name = _XML_NAMES.get(t.name, t.name)
        return {"kind": "string" if name in ("string", "wstring") else "elementary", "name": name}
    if isinstance(t, iec.Derived):
        return {"kind": "derived", "name": t.name}
    if isinstance(t, iec.Pointer):
        return {"kind": "pointer", "base": xml_type(t.base)}
    if isinstance(t, iec.Array):
        return {"kind": "array", "ranges": list(t.ranges), "base": xml_type(t.base)}
    raise TypeError(t)


_NESTED = re.compile(r"\([^()]*[,(\[]|\[")  # a comma or bracket inside parentheses, or an inner array


def _split_top(text: str) -> list[str]:
    if not _NESTED.search(text):  # items such as 3(0) or T#1s: commas separate them all
        return [part.strip() for part in text.split(",") if part.strip()]
    parts, depth, cur = [], 0, ""
    for ch in text:
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


def xml_value(text: str | None) -> dict | None:
    """ST initialiser text -> TC6 value tree (arrays with repetition, structs, simple)."""
    if text is None:
        return None
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        items = []
        for part in _split_top(text[1:-1]):
            m = re.match(r"^(\d+)\((.*)\)$", part)
            if m:
                items.append((int(m.group(1)), xml_value(m.group(2))))
            else:
                items.append((1, xml_value(part)))
        return {"kind": "array", "entries": items}
    if text.startswith("(") and text.endswith(")") and ":=" in text:
        items = []
        for part in _split_top(text[1:-1]):
            member, value = part.split(":=", 1)
            items.append((member.strip(), xml_value(value)))
        return {"kind": "struct", "entries": items}
    return {"kind": "simple", "text": text}


def value_xml(v: dict) -> str:
    """The TC6 XML of a value tree, at indentation 0."""
    if v["kind"] == "simple":
        return f'<simpleValue value="{xml_attr(v["text"])}" />'
    lines = ["<arrayValue>" if v["kind"] == "array" else "<structValue>"]
    for key, item in v["entries"]:
        if v["kind"] == "array":
            attribute = f' repetitionValue="{key}"' if key > 1 else ""
        else:
            attribute = f' member="{xml_attr(key)}"'
        if item["kind"] == "simple" and v["kind"] == "array":
            lines.append(f"  <value{attribute}>{value_xml(item)}</value>")
        else:
            lines.append(f"  <value{attribute}>")
            lines.append("    " + value_xml(item).replace("\n", "\n    "))
            lines.append("  </value>")
    lines.append("</arrayValue>" if v["kind"] == "array" else "</structValue>")
    return "\n".join(lines)


def _vars(view_lists, texts) -> list:
    for vl in view_lists:
        for v in vl["variables"]:
            v["xtype"] = xml_type(v["type"])
            v["xinitial"] = texts.block(value_xml(xml_value(v["initial"]))) if v["initial"] is not None else None
            v["comment"] = texts(v["comment"]) if v["comment"] else None
    return view_lists


def _method(m: iec.Method, owner: str, texts, vendor: bool) -> dict:
    view = method_view(m)
    view["plain"] = texts(plain_text("method", view))
    _vars(view["var_lists"], texts)
    view["xreturn"] = xml_type(m.return_type) if m.return_type else None
    view["extends"], view["implements"] = None, []
    view["access"] = (m.access or "") if vendor else None
    view["comment"] = texts(m.comment) if m.comment else None
    view["body_text"] = texts(view["body_text"])
    view["id"] = object_id(owner, "method", m.name)
    return view


def _property(pr: iec.Property, owner: str, texts) -> dict:
    view = property_view(pr)
    view["xtype"] = xml_type(pr.type)
    view["plain"] = texts(plain_text("property", view))
    view["get_body_text"] = texts(view["get_body_text"]) if view["get_body_text"] is not None else None
    view["set_body_text"] = texts(view["set_body_text"]) if view["set_body_text"] is not None else None
    view["id"] = object_id(owner, "property", pr.name)
    return view


def sfc_elements(body: iec.SfcBody, texts, vendor: bool) -> list:
    """Lay the SFC out as CODESYS does: a spanning tree from the initial step,
    a selection divergence where a step has several transitions (in priority
    order), a jump where a transition leads to a step already placed; every
    position is 0,0 and every condition an inVariable."""
    steps = {s.name: s for s in body.steps}
    outgoing: dict[str, list] = {s.name: [] for s in body.steps}
    for tr in body.transitions:
        outgoing[tr.source].append(tr)
    elements: list = []
    counter = [0]

    def new_id():
        counter[0] += 1
        return counter[0] - 1

    placed: set[str] = set()

    def place(step_name: str, ref):
        step = steps[step_name]
        placed.add(step_name)
        sid = new_id()
        elements.append({"kind": "step", "id": sid, "name": step.name, "initial": step.initial, "ref": ref,
                         "has_actions": bool(step.actions),
                         "attrs": [(G_NAME, step.name), (G_01, "FALSE"), (G_BC, "0"),
                                   (G_INITIAL, "TRUE" if step.initial else "FALSE"), (G_62, "FALSE")]})
        if step.actions:
            actions = []
            for a in step.actions:
                qual = a.qualifier + (f" {a.duration}" if a.duration else "")
                attrs = [(G_NAME, a.name)]
                if a.duration:
                    attrs.append((G_DURATION, a.duration.upper()))
                attrs += [(G_01, "FALSE"), (G_BC, "0"), (G_QUALIFIER, qual)]
                actions.append({"id": new_id(), "qualifier": a.qualifier, "duration": a.duration or "",
                                "name": a.name, "attrs": attrs})
            elements.append({"kind": "actions", "id": new_id(), "ref": sid, "actions": actions})
        branches = outgoing[step_name]
        source = sid
        if len(branches) > 1:
            did = new_id()
            elements.append({"kind": "divergence", "id": did, "ref": sid, "branches": len(branches),
                             "attrs": [(G_NAME, f"Branch{did}"), (G_01, "FALSE"), (G_23, "FALSE")]})
            source = did
        for tr in branches:
            cid = new_id()
            elements.append({"kind": "condition", "id": cid, "text": texts(tr.condition)})
            tid = new_id()
            elements.append({"kind": "transition", "id": tid, "ref": source, "condition": cid,
                             "attrs": [(G_NAME, tr.condition), (G_01, "FALSE"), (G_BC, "0"), (G_62, "FALSE"),
                                       (G_PRIORITY, "0")]})
            if tr.target in placed:
                elements.append({"kind": "jump", "id": new_id(), "target": tr.target, "ref": tid,
                                 "attrs": [(G_NAME, tr.target), (G_01, "FALSE")]})
            else:
                place(tr.target, tid)

    initial = next(s.name for s in body.steps if s.initial)
    place(initial, None)
    missing = [s.name for s in body.steps if s.name not in placed]
    if missing:
        raise Pn2plcError(f"SFC steps not reachable from the initial step: {', '.join(missing)}")
    return elements


def _pou(p: iec.Pou, texts, vendor: bool) -> dict:
    view = pou_view(p, body="" if isinstance(p.body, iec.SfcBody) else None)
    view["plain"] = texts(plain_text("pou", pou_view(p, body="")))
    _vars(view["var_lists"], texts)
    view["xreturn"] = xml_type(p.return_type) if p.return_type else None
    view["access"] = None
    view["comment"] = texts(p.comment) if p.comment else None
    view["id"] = object_id("pou", p.name)
    view["sfc"] = sfc_elements(p.body, texts, vendor) if isinstance(p.body, iec.SfcBody) else None
    view["body_text"] = texts(view["body_text"]) if view["sfc"] is None else None
    view["methods"] = [_method(m, p.name, texts, vendor) for m in p.methods]
    view["properties"] = [_property(pr, p.name, texts) for pr in p.properties]
    for a, src in zip(view["actions"], p.actions):
        a["body_text"] = texts(a["body_text"])
        a["id"] = object_id(p.name, "action", src.name)
    if not vendor and (p.methods or p.properties or p.extends or p.implements):
        raise Pn2plcError(f"POU {p.name}: methods, properties and inheritance need the codesys target")
    return view


def emit(project: iec.Project, *, vendor: bool, creation: str, product_version: str = "pn2plc",
         configuration: dict | None = None) -> bytes:
    """The whole project as one XML document (bytes, BOM first for codesys). ``configuration``:
    {configuration, resource, task, interval, instance, program} names of the one configuration
    in ``instances`` (None: an empty ``configurations``)."""
    from pn2plc import __version__

    texts = _Texts()
    dts = []
    for d in project.data_types:
        view = datatype_view(d)
        view["plain"] = texts(plain_text("datatype", datatype_view(d)))
        if view["members"] is not None:
            _vars([{"variables": view["members"]}], texts)
        else:
            view["xbase"] = xml_type(d.base)
        view["comment"] = texts(d.comment) if d.comment else None
        view["id"] = object_id("datatype", d.name)
        dts.append(view)
    pous = [_pou(p, texts, vendor) for p in project.pous]
    itfs = []
    if project.interfaces and not vendor:
        raise Pn2plcError("interfaces need the codesys target")
    for i in project.interfaces:
        view = interface_view(i)
        view["plain"] = texts(plain_text("interface", view))
        view["id"] = object_id("interface", i.name)
        view["methods"] = [_method(m, i.name, texts, True) for m in i.methods]
        props = []
        for pr in i.properties:
            pv = _property(pr, i.name, texts)
            props.append(pv)
        view["properties"] = props
        itfs.append(view)
    structure = [{"name": d["name"], "id": d["id"], "children": []} for d in dts]
    structure += [{"name": i["name"], "id": i["id"],
                   "children": [{"name": m["name"], "id": m["id"]} for m in i["methods"]]
                   + [{"name": pr["name"], "id": pr["id"]} for pr in i["properties"]]} for i in itfs]
    structure += [{"name": p["name"], "id": p["id"],
                   "children": [{"name": m["name"], "id": m["id"]} for m in p["methods"]]
                   + [{"name": a["name"], "id": a["id"]} for a in p["actions"]]
                   + [{"name": pr["name"], "id": pr["id"]} for pr in p["properties"]]} for p in pous]
    xml = render("plcopen/project.xml.j2", namespace=NS_CODESYS if vendor else NS_TC6, vendor=vendor,
                 product_name="pn2plc", product_version=f"{product_version} {__version__}",
                 creation=creation, content_name=f"{project.name}.project", data_types=dts, pous=pous,
                 interfaces=itfs, structure=structure, sfc_flags=SFC_FLAGS, configuration=configuration,
                 # Texts sit in an XHTML element: CODESYS writes <xhtml>; Beremiz/OpenPLC read only <p>.
                 text_element="xhtml" if vendor else "p")
    # Macros leave blank lines where optional parts are absent; code texts are still tokens here.
    xml = "\n".join(line for line in xml.split("\n") if line.strip())
    xml = texts.substitute(xml) + "\n"
    data = xml.encode("utf-8")
    return (b"\xef\xbb\xbf" + data) if vendor else data
