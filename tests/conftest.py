"""Shared test settings: hypothesis profiles. CI draws a fresh seed each run and prints it in
the header, so that a failure is reproduced with ``python -m pytest --hypothesis-seed=N``.

The suite runs on two pytest-xdist workers (pyproject's addopts: ``--numprocesses=2
--dist=loadfile``, each test module in one worker, in order). The controller draws the seed and
hands it to the workers; the workers hand back what the native executor's tests counted."""

import os
import random
import subprocess
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from support import native

# Both from hypothesis' "default" profile: its built-in "ci" profile, loaded when CI is set, is
# derandomized, and a profile registered without a parent inherits from the loaded one.
_DEFAULT = settings.get_profile("default")
settings.register_profile("ci", _DEFAULT, derandomize=False, database=None, print_blob=True, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", _DEFAULT, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))


# Tests write to their own temporary folders: a file the run leaves in the checkout is a test
# writing where a user's working folder would be (a default output path), and fails the run.
_ROOT = Path(__file__).resolve().parent.parent
_UNTRACKED_AT_START: set[str] = set()


def _untracked_files() -> set[str]:
    if not (_ROOT / ".git").exists():  # an sdist: no checkout to keep clean
        return set()
    done = subprocess.run(["git", "-C", str(_ROOT), "ls-files", "--others", "--exclude-standard"],
                          capture_output=True, text=True, check=True)
    return set(done.stdout.splitlines())


def _is_worker(config) -> bool:
    return hasattr(config, "workerinput")


def pytest_addoption(parser, pluginmanager):
    if pluginmanager.is_blocked("xdist"):  # -p no:xdist: addopts' xdist options then mean nothing
        group = parser.getgroup("xdist", "pytest-xdist is disabled (-p no:xdist): one process")
        group.addoption("--numprocesses", help="ignored: pytest-xdist is disabled")
        group.addoption("--dist", help="ignored: pytest-xdist is disabled")


def pytest_sessionfinish(session, exitstatus):
    if _is_worker(session.config):  # the controller checks the checkout, once
        session.config.workeroutput["native_checked"] = dict(native.CHECKED)
        return
    left = sorted(_untracked_files() - _UNTRACKED_AT_START)
    if left:
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        if reporter:
            reporter.write_sep("=", f"the tests left files in the checkout: {', '.join(left)}", red=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


@pytest.hookimpl(tryfirst=True)  # before hypothesis' own plugin reads the option
def pytest_configure(config):
    if _is_worker(config):  # xdist passes workers the command line, not the option values
        config.option.hypothesis_seed = config.workerinput["hypothesis_seed"]
    elif os.environ.get("CI") and config.getoption("hypothesis_seed") is None:
        config.option.hypothesis_seed = str(random.SystemRandom().randrange(2**32))


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node):
    """Each xdist worker draws with the seed the controller printed."""
    node.workerinput["hypothesis_seed"] = node.config.getoption("hypothesis_seed")


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error):
    for what, n in getattr(node, "workeroutput", {}).get("native_checked", {}).items():
        native.count(what, n)


def _seed_line(config):
    seed = config.getoption("hypothesis_seed")
    if seed is not None:
        return f"hypothesis seed {seed}: reproduce with python -m pytest --hypothesis-seed={seed}"
    return None


def pytest_sessionstart(session):
    if _is_worker(session.config):  # the controller prints the seed
        return
    _UNTRACKED_AT_START.update(_untracked_files())
    # a header line would be hidden by -q (addopts), so the seed is written directly
    line, reporter = _seed_line(session.config), session.config.pluginmanager.get_plugin("terminalreporter")
    if line and reporter:
        reporter.write_line(line)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if native.CHECKED:  # the counts of this process, or of all workers (pytest_testnodedown)
        terminalreporter.write_sep("=", "native executor (matiec + gcc) against the reference engine")
        for what, n in native.CHECKED.items():
            terminalreporter.write_line(f"  {what}: {n:,}")
    line = _seed_line(config)
    if line and exitstatus != 0:
        terminalreporter.write_line(line)

