"""``pn2plc st check FILE...``: parse and type-check IEC code (PLCopen XML or .st)."""

from __future__ import annotations

import json
import sys


def register(subparsers):
    p = subparsers.add_parser("st", help="the embedded IEC 61131-3 runtime: check IEC code")
    sub = p.add_subparsers(dest="st_command", metavar="SUBCOMMAND")
    c = sub.add_parser("check", help="parse and type-check PLCopen XML, .st or TwinCAT (.TcPOU..., or a folder) files, report each POU")
    c.add_argument("files", nargs="+", metavar="FILE")
    c.add_argument("--json", action="store_true", help="print the report as JSON")
    c.set_defaults(run=run_check)
    p.set_defaults(run=lambda args: (p.print_help(), 2)[1])


def run_check(args) -> int:
    from pn2plc.st.check import check_files, format_report

    rep = check_files(args.files)
    if args.json:
        print(json.dumps(rep.to_json(), indent=2, sort_keys=True))
    else:
        print(format_report(rep))
    sys.stdout.flush()
    return 0 if rep.ok else 2
