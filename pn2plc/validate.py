"""The one validation of a net, run by every command when it loads a net.

The model checks what a Petri net is (places exist, weights are positive...).
This adds what a net must be for pn2plc to turn it into a PLC program, so
that ``pn2plc check`` refuses exactly what ``generate`` would:

- the FB instances, their types and parameters, and every ``INSTANCE.PIN``
  a request, event, guard or switch names (the code generator's own plan of
  the program, for every target: the portable plcopen target, where shipped
  service FBs are external, and the CODESYS ones, where their pins are known);
- the FB contract: instances of one type use each pin the same way;
- constraints against the initial marking (a monitor place cannot start
  negative) and, for the commands that build a supervisor, the admissibility
  of each (the supervisor's own decision).

Every refusal is a :class:`pn2plc.errors.ModelError` naming its element and
the key of the offending value, which the readers turn into ``file:line:col``.
"""

from __future__ import annotations

from pn2plc.errors import ModelError


def validate_net(net, *, supervisor: bool = False) -> None:
    """Raise ModelError for anything that no generated program could do.

    ``supervisor``: also refuse constraints no supervisor can enforce (no admissible
    form), as the commands that build one do (check, synthesize, generate, verify...)."""
    _check_initial_marking(net)
    if supervisor:
        _check_admissible(net)
    _check_program(net)


def _check_program(net) -> None:
    from pn2plc.codegen.fb_interface import external_interfaces
    from pn2plc.codegen.library import fb_catalog
    from pn2plc.codegen.plan import plan_net

    # plcopen: no service library, so its types are external and meet the contract checks
    from pn2plc.codegen.targets import get

    external_interfaces(plan_net(net, library=fb_catalog(), target=get("plcopen")))
    if net.instances:  # the other targets: the shipped service FBs' pins are known
        from pn2plc.services import Library, bind_instances, codegen_catalog

        plan_net(net, library={**codegen_catalog(), **fb_catalog()}, target=get("codesys"))
        # a shipped service FB acts on the device FB its pointer names: that binding must exist
        bind_instances(Library(), dict(net.instances), library_types_only=True)


def _check_initial_marking(net) -> None:
    """Each constraint without its monitor place must hold at m0 (its monitor would start negative)."""
    from pn2plc.supervisor.linear import enforced_constraints
    from pn2plc.supervisor.monitor import EnforcedForm, violation_message

    enforced = enforced_constraints(net)
    for c in net.constraints:
        if c.name in enforced:
            continue
        value = sum(int(coeff) * net.places[net.place_index[p]].marking for p, coeff in c.coeffs.items())
        if value > c.bound:
            raise ModelError(violation_message(net, EnforcedForm(c, dict(c.coeffs), int(c.bound)), value),
                             element=f"constraint '{c.name}'", key=("expr",))


def _check_admissible(net) -> None:
    """The supervisor's own decision, one constraint at a time so that each refusal has its place."""
    from pn2plc.model import with_places_and_transitions
    from pn2plc.supervisor import SupervisorError, decide

    for c in net.constraints:
        alone = net if len(net.constraints) == 1 else with_places_and_transitions(net, constraints=(c,))
        try:
            decide(alone, count_candidates=False)
        except SupervisorError as error:
            raise ModelError(error.message, element=error.element or f"constraint '{c.name}'",
                             key=("expr",)) from None


__all__ = ["validate_net"]
