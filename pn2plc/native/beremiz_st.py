"""Run Beremiz's PLCopen reader and ST generator headless: ``python beremiz_st.py BEREMIZ_DIR IN.xml OUT.st``.

Executed as a script in a process of its own (never imported by pn2plc): Beremiz is a
test tool that the user points at, and its modules expect a GUI toolkit. Only
``wx.GetTranslation`` and the builtin ``_`` are used on this path, so a stand-in
module provides them. Errors and warnings of the generator go to stderr, each on
a line; the exit status is 1 when it reported an error or produced no program.
"""

import builtins
import sys
import types


def main(beremiz: str, source: str, target: str) -> int:
    wx = types.ModuleType("wx")
    wx.GetTranslation = lambda text: text  # Beremiz's translations: the text as it is
    sys.modules["wx"] = wx
    builtins._ = lambda text: text
    sys.path.insert(0, beremiz)
    from plcopen.plcopen import LoadProject  # noqa: E402 (after the path is set)
    import PLCGenerator  # noqa: E402
    from plcopen.structures import StdBlckLst  # noqa: E402

    project, error = LoadProject(source)
    if error is not None:
        print(f"{source}: Beremiz could not read the project: {error}", file=sys.stderr)
        return 1

    class Logger:
        def write(self, text):
            sys.stderr.write(text)

    class Controller:
        """What the generator asks of Beremiz's project controller on this path: block types
        from its standard library or the project's own POUs, base types, no extra variables."""
        logger = Logger()

        def GetBlockType(self, name, inputs=None, debug=False):
            for library in StdBlckLst:
                for block in library["list"]:
                    if block["name"] == name and (inputs is None or block["inputs"] is None or
                                                  tuple(t for _n, t, _m in block["inputs"]) == tuple(inputs)):
                        return block
            pou = project.getpou(name)
            if pou is not None and pou.getpouType() in ("function", "functionBlock"):
                return pou.getblockInfos()
            return None

        def GetBaseType(self, name, debug=False):
            datatype = project.getdataType(name)
            if datatype is None:
                return name
            content = datatype.getbaseType().getcontent()
            if content.getLocalTag() == "derived":
                return self.GetBaseType(content.getname())
            return content.getLocalTag().upper()

        def GetDataTypeInfos(self, tagname, debug=False):
            return None  # the emitted programs reach no structure fields through paths

        def GetConfigurationExtraVariables(self):
            return []

    errors, warnings = [], []
    try:
        program = PLCGenerator.GenerateCurrentProgram(Controller(), project, errors, warnings)
    except PLCGenerator.PLCGenException as exc:
        print(f"{source}: Beremiz's generator: {exc}", file=sys.stderr)
        return 1
    for kind, found in (("warning", warnings), ("error", errors)):
        for item in found:
            print(f"{source}: Beremiz {kind}: {item}", file=sys.stderr)
    text = "".join(part for part, _location in program)
    if errors or not text.strip():
        return 1
    with open(target, "w", encoding="utf-8") as stream:
        stream.write(text)
    return 2 if warnings else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
