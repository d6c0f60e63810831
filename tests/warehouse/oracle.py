"""An independent model of the warehouse path search: networkx paths, costs as the library documents them.

Nothing here reads the library: the paths come from ``networkx.all_simple_paths``
on the layout graph without the nodes out of order, the costs from the rules
written in ``library/warehouse/`` (a belt adds its LENGTH, a diverter's side
exit DIVERT_AT, an elevator LENGTH plus PITCH per level its car travels: to
the level of the node it takes the SU from, then to the level of the next).
"""

from __future__ import annotations

import networkx as nx


def graph(layout, out_of_order=()) -> nx.DiGraph:
    g = nx.DiGraph()
    g.add_nodes_from(n.name for n in layout.nodes)
    g.add_edges_from(layout.arcs)
    g.remove_nodes_from(out_of_order)
    return g


def level(layout, name, elevators) -> int:
    node = layout.node(name)
    return elevators.get(name, node.level) if node.type == "elevator" else node.level


def cost(layout, path, elevators) -> int:
    total = 0
    for i, name in enumerate(path):
        node = layout.node(name)
        up = path[i - 1] if i > 0 else None
        down = path[i + 1] if i + 1 < len(path) else None
        if node.type == "elevator":
            car = level(layout, name, elevators)
            lup = car if up is None else level(layout, up, elevators)
            ldown = car if down is None else level(layout, down, elevators)
            total += node.length + layout.pitch * (abs(car - lup) + abs(lup - ldown))
        elif node.type == "diverter" and down is not None and down == node.divert_to:
            total += node.divert_at
        else:
            total += node.length
    return total


def feasible_paths(layout, entry, candidates, out_of_order=(), elevators=None) -> dict:
    """{path (node names, entry first): length} for every simple path to a running candidate."""
    elevators = elevators or {}
    g = graph(layout, out_of_order)
    out = {}
    if entry not in g:
        return out
    for c in candidates:
        if c in g and c != entry:
            for p in nx.all_simple_paths(g, entry, c):
                out[tuple(p)] = cost(layout, p, elevators)
    return out


def shortest(paths: dict, ids: dict):
    """The shortest path; ties go to the smallest sequence of node numbers."""
    if not paths:
        return None
    return min(paths, key=lambda p: (paths[p], [ids[n] for n in p]))


def message_count(layout, entry, candidates, out_of_order=()) -> int:
    """Messages the search sends: one request per candidate, then one per (simple path, upstream neighbour).

    A running candidate starts a path; a running node other than the entry
    forwards the path it receives to each upstream neighbour not on it; a node
    out of order receives and forwards nothing.
    """
    down = set(out_of_order)
    preds = {n.name: [a for a, b in layout.arcs if b == n.name] for n in layout.nodes}
    count = 0

    def extend(path):
        nonlocal count
        for up in preds[path[-1]]:
            if up in path:
                continue
            count += 1
            if up != entry and up not in down:
                extend(path + [up])

    for c in candidates:
        if c == entry:
            continue
        count += 1  # the storage request
        if c not in down:
            extend([c])
    return count


def messages_received(layout, entry, candidates, out_of_order=()) -> tuple:
    """({node: messages it receives in the search}, most nodes a message visits, itself included).

    The same messages as :func:`message_count`: a request visits its candidate, an answer the
    nodes of its path and the one it is sent to."""
    down = set(out_of_order)
    preds = {n.name: [a for a, b in layout.arcs if b == n.name] for n in layout.nodes}
    received = {n.name: 0 for n in layout.nodes}
    longest = 0

    def extend(path):
        nonlocal longest
        for up in preds[path[-1]]:
            if up in path:
                continue
            received[up] += 1
            longest = max(longest, len(path) + 1)
            if up != entry and up not in down:
                extend(path + [up])

    for c in candidates:
        if c == entry:
            continue
        received[c] += 1
        longest = max(longest, 1)
        if c not in down:
            extend([c])
    return received, longest


def scan_bound(layout, entry, candidates, out_of_order=()) -> int:
    """Scans a search can take at most, one hop per scan with FIFO mailboxes.

    The last message handled visits at most ``longest`` distinct nodes; at each node v it waits
    one scan (it was posted in an earlier one) plus one scan per message ahead of it in v's
    mailbox, at most received(v) - 1 of them. So the search ends within 1 + the sum of the
    ``longest`` largest received(v) scans of its storage requests."""
    received, longest = messages_received(layout, entry, candidates, out_of_order)
    return 1 + sum(sorted(received.values(), reverse=True)[:longest])
