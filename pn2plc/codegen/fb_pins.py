"""The pins of an FB type as a net may use them.

A standard FB's pins are known (:mod:`pn2plc.codegen.standard_fbs`), and so
are a shipped FB's (the library catalogue); an external type has whatever
pins the net names, and its contract (:mod:`pn2plc.codegen.fb_interface`)
says which. Each method returns the pin as the target spells it or raises
ValueError saying why the net cannot use it so.
"""

from __future__ import annotations

from pn2plc.codegen.literals import Literal
from pn2plc.codegen.standard_fbs import StandardFb
from pn2plc.model import did_you_mean

INT_MAX = 32767


class FbPins:
    """The pins of one FB type: ``standard`` for a standard FB, ``lib`` (the catalogue entry)
    for a shipped one, neither for an external type; ``vendor``: CODESYS' spellings."""

    def __init__(self, fb_type: str, standard: StandardFb | None, lib: dict | None, vendor: bool):
        self.type, self.standard, self.lib, self.vendor = fb_type, standard, lib, vendor

    def name(self, pin: str) -> str:
        """The canonical spelling (a standard FB's aliases are one pin)."""
        found = self.standard.pin(pin) if self.standard else None
        return found.name if found else pin.upper()

    def request(self, pin: str, what: str) -> str:
        """The input a request drives, as the target spells it; refused unless it is a BOOL input."""
        if self.standard:
            found = self._standard_pin(pin, "input", what)
            if found.type != "BOOL":
                raise ValueError(f"'{pin}' is a {found.type} input of {self.type}: a request drives a BOOL "
                                 f"input ({self._bool_pins('input')})")
            return self.standard.spelled(found, self.vendor)
        if self.lib is not None and not has_pin(self.lib["inputs"], pin):
            raise ValueError(self.missing(pin, "input", "a request drives one of its inputs"))
        return pin

    def output(self, pin: str, what: str) -> str:
        """The output an event, guard or switch reads; refused unless it is a BOOL output."""
        if self.standard:
            found = self._standard_pin(pin, "output", what)
            if found.type != "BOOL":
                raise ValueError(f"'{pin}' is a {found.type} output of {self.type}: {what} reads a BOOL output "
                                 f"({self._bool_pins('output')})")
            return self.standard.spelled(found, self.vendor)
        if self.lib is not None and not has_pin(self.lib["outputs"], pin):
            raise ValueError(self.missing(pin, "output", f"{what} reads one of its outputs"))
        return pin

    def parameter(self, pin: str, literal: Literal) -> str:
        """The input a parameter sets; a standard FB's pin must take the literal's type."""
        if self.standard:
            found = self._standard_pin(pin, "input", "a parameter")
            if found.type == "INT" and literal.type in ("ANY_INT", "INT") and not fits(found.type, literal):
                raise ValueError(f"{self.type}.{found.name} is an INT 0..{INT_MAX}: {literal.text} is outside it")
            if not fits(found.type, literal):
                raise ValueError(f"{self.type}.{found.name} is {'an' if found.type == 'INT' else 'a'} {found.type}: "
                                 f"{literal.text} is {type_words(literal)}")
            return self.standard.spelled(found, self.vendor)
        if self.lib is not None and not has_pin(self.lib["inputs"], pin):
            raise ValueError(self.missing(pin, "input", "a parameter sets one of its inputs"))
        return pin

    def _standard_pin(self, pin: str, direction: str, what: str):
        found = self.standard.pin(pin)
        if found is None:
            raise ValueError(f"{self.type} has no pin '{pin}' (inputs {self.standard.names('input')}; outputs "
                             f"{self.standard.names('output')})")
        if found.direction != direction:
            role = {"input": f"{what} drives an input", "output": f"{what} reads an output"}[direction]
            choices = self.standard.names(direction) if what == "a parameter" else self._bool_pins(direction)
            raise ValueError(f"'{pin}' is an {found.direction} of {self.type}: {role} ({choices})")
        return found

    def _bool_pins(self, direction: str) -> str:
        return ", ".join(p.name for p in self.standard.pins if p.direction == direction and p.type == "BOOL")

    def missing(self, pin: str, direction: str, role: str) -> str:
        names = self.lib["inputs" if direction == "input" else "outputs"]
        return (f"the shipped FB type {self.type} has no {direction} '{pin}'{did_you_mean(pin, names)}: {role} "
                f"({', '.join(names)})")


IN_OUT_SUFFIX = "_IO"


def in_out_pin(key: str, scope_names) -> str:
    """The VAR_IN_OUT pin of a binding ``key: INSTANCE`` on a target whose bindings are in_out:
    the key in upper case (``silo`` -> ``SILO``), with ``_IO`` appended while that is a
    project-scope name (an FB type, the program, the net library's POUs, the configuration's
    names; upper case in ``scope_names``): a parameter may not take a type's name (matiec refuses
    ``SILO : SILO``), so the silo net's pin is ``SILO_IO : SILO``."""
    pin = key.upper()
    while pin in scope_names:
        pin += IN_OUT_SUFFIX
    return pin


def has_pin(names, pin: str) -> bool:
    return any(n.upper() == pin.upper() for n in names)


def fits(pin_type: str, literal: Literal) -> bool:
    if pin_type == "BOOL":
        return literal.type == "BOOL"
    if pin_type == "TIME":
        return literal.type == "TIME"
    if pin_type == "INT":  # CODESYS declares PV a WORD: an integer that both hold
        return literal.type in ("ANY_INT", "INT") and 0 <= literal.value <= INT_MAX
    return literal.type == pin_type


def type_words(literal: Literal) -> str:
    words = {"ANY_INT": "an integer", "ANY_REAL": "a real number", "BOOL": "a BOOL", "TIME": "a duration"}
    return words.get(literal.type, f"a {literal.type}")


__all__ = ["FbPins", "has_pin", "in_out_pin", "IN_OUT_SUFFIX", "fits", "type_words"]
