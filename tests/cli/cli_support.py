"""What every CLI test uses: the binary under test, running it, and the
check that bad input exits 2 with a footfall error that names it."""

import os
import subprocess

CLI = os.environ.get("FOOTFALL_CLI", "footfall")


def run(*args, cwd=None):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=600)


def expect_bad_input(result, *needles):
    """Bad input: exit status 2, a message on stderr, never a crash (a signal)."""
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert result.stderr.startswith("footfall: error: "), result.stderr
    for needle in needles:
        assert needle in result.stderr, (needle, result.stderr)
