"""Pause Python's cyclic garbage collector while a large, long-lived structure is built.

Reading a big net (the YAML node tree, its values, the model) and generating its
code allocate millions of small objects that all stay alive; each full collection
rescans every one of them, so the time grows faster than the net. Measured on a
net of 10,000 transitions: composing its 1.2 MB net.yaml took 1.56 s with the
collector on, 0.45 s with it paused. Reference counting still frees everything
that is not in a cycle; cycles made meanwhile are collected once it resumes.
"""

from __future__ import annotations

import gc
from contextlib import contextmanager


@contextmanager
def paused_gc():
    """Disable the cyclic collector for the block (nesting-safe: restores the previous state)."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()
