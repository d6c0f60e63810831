"""Net names -> valid, unique IEC 61131-3 identifiers, and comment-safe text.

IEC identifiers are ``[A-Za-z_][A-Za-z0-9_]*`` without double (or trailing)
underscores, case-insensitive, and must not be keywords. CODESYS adds its own
reserved words (``__NEW``, ``THIS``, ``SUPER``, ``POINTER`` ...). A sanitised
name keeps as much of the original as possible; the original goes into a
comment through :func:`comment_text`, which can never close the comment.
"""

from __future__ import annotations

import re
import unicodedata

# IEC 61131-3 (3rd edition) keywords and standard names that would shadow or
# break code, plus the CODESYS extensions. Compared in upper case.
KEYWORDS = frozenset("""
ABSTRACT ACTION ACTIONS AND AND_THEN ANY ANY_BIT ANY_DATE ANY_DERIVED ANY_ELEMENTARY ANY_INT ANY_MAGNITUDE
ANY_NUM ANY_REAL ANY_STRING ARRAY AT BOOL BY BYTE CASE CHAR CLASS CONFIGURATION CONSTANT CONTINUE DATE
DATE_AND_TIME DINT DO DT DWORD ELSE ELSIF EN END_ACTION END_CASE END_CLASS END_CONFIGURATION END_FOR
END_FUNCTION END_FUNCTION_BLOCK END_GET END_IF END_INTERFACE END_METHOD END_NAMESPACE END_PROGRAM
END_PROPERTY END_REPEAT END_RESOURCE END_SET END_STEP END_STRUCT END_TRANSITION END_TYPE END_UNION END_VAR
END_WHILE ENO EXIT EXTENDS F_EDGE FALSE FINAL FOR FROM FUNCTION FUNCTION_BLOCK GET IF IMPLEMENTS INITIAL_STEP
INT INTERFACE INTERNAL JMP LDATE LDATE_AND_TIME LDT LINT LREAL LTIME LTIME_OF_DAY LTOD LWORD METHOD MOD NAMESPACE
NON_RETAIN NOT NULL OF ON OR OR_ELSE OVERLAP OVERRIDE POINTER PRIORITY PRIVATE PROGRAM PROPERTY PROTECTED
PUBLIC READ_ONLY READ_WRITE REAL REF REFERENCE REF_TO REPEAT RESOURCE RETAIN RETURN R_EDGE SET SINGLE SINT STEP
STRING STRUCT SUPER SUPER_ THEN THIS TIME TIME_OF_DAY TO TOD TRANSITION TRUE TASK TYPE UDINT UINT ULINT UNION
UNTIL USING USINT VAR VAR_ACCESS VAR_CONFIG VAR_EXTERNAL VAR_GLOBAL VAR_INPUT VAR_INST VAR_IN_OUT VAR_OUTPUT
VAR_STAT VAR_TEMP WCHAR WHILE WITH WORD WSTRING XOR
ABS ACOS ADD ADR ADRINST ASIN ATAN BITADR COS CTD CTU CTUD DIV EQ EXP EXPT GE GT INDEXOF LE LEN LIMIT LN LOG
LT MAX MIN MOVE MUL MUX NE R_TRIG F_TRIG ROL ROR RS SEL SHL SHR SIN SIZEOF SQRT SR SUB TAN TOF TON TP TRUNC
__NEW __DELETE __QUERYINTERFACE __QUERYPOINTER __ISVALIDREF __VARINFO __TRY __CATCH __FINALLY __ENDTRY
QUERYINTERFACE QUERYPOINTER UNI XSTRING BIT
""".split())

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

def too_long(names, limit: int | None) -> list[str]:
    """The distinct ``names`` longer than ``limit`` (a target's ``identifier_limit``; None: no
    limit), in first-seen order. IEC 61131-3 leaves the maximum to the implementation (it only
    requires six significant characters); each target documents its tools' limit and source."""
    if limit is None:
        return []
    return [name for name in dict.fromkeys(names) if len(name) > limit]


def is_keyword(name: str) -> bool:
    return name.upper() in KEYWORDS


def is_valid_identifier(name: str) -> bool:
    """A safe IEC identifier: the syntax, no ``__``, no trailing ``_``, no keyword."""
    return (bool(_IDENT.fullmatch(name)) and "__" not in name and not name.endswith("_")
            and not is_keyword(name))


def sanitize(name: str, fallback: str = "N") -> str:
    """The closest valid identifier to ``name`` (not yet unique).

    Accents are stripped (``Füllen`` -> ``Fuellen`` is not attempted: NFKD keeps
    ``Fullen``), every other character becomes ``_``, runs of ``_`` collapse,
    a leading digit gets the ``fallback`` prefix, keywords get a ``_N`` suffix.
    """
    if isinstance(name, str) and is_valid_identifier(name) and not name.startswith("_"):
        return name  # fast path (most net names): nothing below would change it
    text = unicodedata.normalize("NFKD", str(name))
    text = "".join(ch for ch in text if not unicodedata.combining(ch))
    text = re.sub(r"[^A-Za-z0-9_]", "_", text)
    text = re.sub(r"_+", "_", text).strip("_")
    if not text:
        text = fallback
    if text[0].isdigit():
        text = f"{fallback}{text}"
    if is_keyword(text):
        text = f"{text}_{fallback}"
    return text


class Namer:
    """Hands out identifiers that are unique case-insensitively within one scope.

    ``reserve`` fixes names the generator itself needs (``M``, ``FAULT`` ...)
    before the net's names are placed, so net names yield, never the reverse.
    """

    def __init__(self, reserved=()):
        self._used: set[str] = set()
        for name in reserved:
            self.reserve(name)

    def reserve(self, name: str) -> str:
        key = name.upper()
        if key in self._used:
            raise ValueError(f"identifier {name!r} reserved twice")
        self._used.add(key)
        return name

    def taken(self, name: str) -> bool:
        return name.upper() in self._used

    def unique(self, name: str, fallback: str = "N", prefix: str = "", limit: int | None = None,
               avoid=()) -> str:
        """``name`` sanitised, with ``_2``, ``_3`` ... while it is taken (or in ``avoid``); at most
        ``limit`` characters when given, the stem cut to leave room for the suffix."""
        base = sanitize(f"{prefix}{name}" if prefix else name, fallback)
        avoid = {other.upper() for other in avoid}
        candidate = base if limit is None else base[:limit].rstrip("_") or base[:1]
        counter = 2
        while candidate.upper() in self._used or candidate.upper() in avoid \
                or (limit is not None and not is_valid_identifier(candidate)):
            suffix = f"_{counter}"
            candidate = (base if limit is None else base[:max(1, limit - len(suffix))].rstrip("_")) + suffix
            counter += 1
        self._used.add(candidate.upper())
        return candidate


def comment_text(text) -> str:
    """Text that is safe inside ``(* ... *)`` and ``//`` comments and XML.

    ``(*`` and ``*)`` would open a nested comment or close it, so the pair is
    broken with a space; line breaks and control characters become spaces.
    """
    text = str(text)
    if not text.isprintable():  # fast path: most names are plain printable text
        text = "".join(" " if (unicodedata.category(ch)[0] in "CZ" and ch != " ") else ch for ch in text)
    while "*)" in text or "(*" in text:
        text = text.replace("*)", "* )").replace("(*", "( *")
    return text


def file_stem(name: str) -> str:
    """A portable file name stem for a net name (no separators, no wildcards)."""
    text = unicodedata.normalize("NFKD", str(name))
    text = "".join(ch for ch in text if not unicodedata.combining(ch))
    text = re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("._")
    return text or "net"
