"""What the native executor's tests compared, for the summary that tests/native/conftest.py prints."""

CHECKED: dict[str, int] = {}


def count(what: str, n: int = 1) -> None:
    CHECKED[what] = CHECKED.get(what, 0) + n


# The silo cell for matiec: its FB types renamed (so they are external, with stand-ins) and without
# the pointer bindings, on which matiec 6bb2c33's iec2c crashes (REF() of an FB instance).
SILO_RENAMES = (("SILO_WITH_MIXER_AND_HEATER", "MH_SILO"), ("{type: SILO}", "{type: PLAIN_SILO}"),
                ("FILLING", "FILL_SVC"), ("EMPTYING", "EMPTY_SVC"), ("HEATING", "HEAT_SVC"), ("MIXING", "MIX_SVC"))


def silo_without_bindings(root, folder):
    """The supervised silo net with external FB types and no pointer bindings (net.yaml written to folder)."""
    import re
    from pathlib import Path

    from pn2plc.cli.common import supervised
    from pn2plc.io import load_net

    text = (Path(root) / "examples" / "silos" / "net.yaml").read_text()
    text = re.sub(r", silo: S\d", "", text)
    for old, new in SILO_RENAMES:
        text = text.replace(old, new)
    path = Path(folder) / "silo_external.yaml"
    path.write_text(text)
    return supervised(load_net(str(path), supervisor=True))
