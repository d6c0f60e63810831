"""Hostile XML is refused with a clear message and bounded memory (an expanded entity or a read
DTD would show in the memory; time is not asserted here: performance lives in bench/)."""

import os
import subprocess
import sys
import tracemalloc

import pytest

from pnml.pnml_helpers import BROKEN
from pn2plc.errors import Pn2plcError
from pn2plc.io import safexml
from pn2plc.io.pnml import read_pnml

PYTHON_MEMORY_LIMIT = 32 * 1024 * 1024  # peak of Python allocations while refusing


def refuse(path, **options):
    tracemalloc.start()
    try:
        with pytest.raises(Pn2plcError) as info:
            read_pnml(path, **options)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < PYTHON_MEMORY_LIMIT, f"peak {peak} bytes"
    assert info.value.file == str(path)
    return str(info.value)


@pytest.mark.parametrize("name", ["billion_laughs.pnml", "xxe_file.pnml", "xxe_http.pnml",
                                  "xxe_parameter.pnml", "xxe_utf16.pnml"])
def test_entity_declarations_are_refused(name):
    message = refuse(BROKEN / name)
    assert "<!DOCTYPE>" in message and "entit" in message
    assert "root:" not in message  # /etc/passwd was never read


def test_undeclared_entity_with_external_dtd_is_refused_and_nothing_fetched():
    message = refuse(BROKEN / "external_dtd.pnml")
    assert "entity reference '&ext;' is refused" in message


def test_deep_nesting_is_refused_early():
    message = refuse(BROKEN / "deep_nesting.pnml")
    assert "nested more than 256 levels" in message
    assert ":2:" in message  # located on the line where it happens


def test_depth_limit_is_configurable(tmp_path):
    path = tmp_path / "deep.xml"
    path.write_text("<pnml>" + "<a>" * 20 + "</a>" * 20 + "</pnml>")
    with pytest.raises(Pn2plcError, match="nested more than 10 levels"):
        safexml.parse_file(path, max_depth=10)
    assert safexml.parse_file(path, max_depth=30).getroot().tag == "pnml"


def test_one_gigabyte_file_is_refused_before_reading(tmp_path):
    path = tmp_path / "huge.pnml"
    with open(path, "wb") as handle:  # sparse: no gigabyte is written
        handle.write(b"<pnml>")
        handle.truncate(1024 ** 3)
    message = refuse(path)
    assert "1073741824 bytes, more than the limit of 67108864 bytes" in message


def test_size_limit_is_configurable(tmp_path, monkeypatch):
    path = tmp_path / "net.pnml"
    path.write_bytes((BROKEN.parent / "real" / "ekkart_samplePTnet.pnml").read_bytes())
    with pytest.raises(Pn2plcError, match="more than the limit of 100 bytes"):
        read_pnml(path, max_bytes=100)
    monkeypatch.setenv("PN2PLC_MAX_XML_BYTES", "100")
    with pytest.raises(Pn2plcError, match="more than the limit of 100 bytes"):
        read_pnml(path)
    monkeypatch.setenv("PN2PLC_MAX_XML_BYTES", "lots")
    with pytest.raises(Pn2plcError, match="PN2PLC_MAX_XML_BYTES"):
        read_pnml(path)


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_special_file_without_size_is_bounded_by_reading():
    with pytest.raises(Pn2plcError, match="more than the limit of 4096 bytes"):
        safexml.parse_file("/dev/zero", max_bytes=4096)


def test_parse_bytes_checks_size_and_emptiness():
    with pytest.raises(Pn2plcError, match="more than the limit"):
        safexml.parse_bytes(b"<a/>" * 10, max_bytes=8)
    with pytest.raises(Pn2plcError, match="empty"):
        safexml.parse_bytes(b"  \n")


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(Pn2plcError, match="no such file"):
        safexml.parse_file(tmp_path / "nope.pnml")
    with pytest.raises(Pn2plcError, match="folder"):
        safexml.parse_file(tmp_path)


def test_syntax_errors_carry_line_and_column():
    with pytest.raises(Pn2plcError) as info:
        read_pnml(BROKEN / "truncated.pnml")
    assert info.value.line == 6 and info.value.column is not None
    assert str(info.value).startswith(str(BROKEN / "truncated.pnml") + ":6:")


def test_comments_and_processing_instructions_are_harmless(tmp_path):
    path = tmp_path / "pi.pnml"
    path.write_text('<?pipe.petrinet.xml version="1.0"?>\n<!-- hi -->\n<pnml><net id="n"><place id="p">'
                    '<!-- c --><initialMarking><text>1</text></initialMarking></place></net></pnml>')
    assert read_pnml(path).place("p").marking == 1


HOSTILE = ["billion_laughs.pnml", "xxe_file.pnml", "xxe_http.pnml", "xxe_parameter.pnml", "xxe_utf16.pnml",
           "external_dtd.pnml", "deep_nesting.pnml"]


def test_hostile_files_in_a_memory_capped_process(tmp_path):
    """The whole native side (libxml2) too: a child process with a 2 GiB address-space cap
    refuses every hostile file, and its peak resident memory stays small."""
    huge = tmp_path / "huge.pnml"
    with open(huge, "wb") as handle:
        handle.truncate(1024 ** 3)
    files = [str(BROKEN / n) for n in HOSTILE] + [str(huge)]
    script = (
        "import resource, sys\n"
        "resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))\n"
        "from pn2plc.errors import Pn2plcError\n"
        "from pn2plc.io.pnml import read_pnml\n"
        "for f in sys.argv[1:]:\n"
        "    try:\n"
        "        read_pnml(f)\n"
        "    except Pn2plcError:\n"
        "        continue\n"
        "    sys.exit('accepted ' + f)\n"
        # VmHWM is this process's own peak; ru_maxrss would carry the parent's over fork + exec
        "print(next(l.split()[1] for l in open('/proc/self/status') if l.startswith('VmHWM:')))\n")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    done = subprocess.run([sys.executable, "-c", script, *files], capture_output=True, text=True, timeout=60,
                          cwd=str(BROKEN.parents[2].parent), env=env)  # the timeout guards a hang
    assert done.returncode == 0, done.stderr
    peak_kib = int(done.stdout.strip())
    assert peak_kib < 300 * 1024, f"peak RSS {peak_kib} KiB"
