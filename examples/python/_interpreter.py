"""Runs the example under the interpreter the quadtune module is built for.

The module is built for Debian's own /usr/bin/python3, which has numpy (and
scipy and matplotlib) from Debian's packages. Another python3 may come first
on PATH (a pyenv build, say) without them; rather than fail with an
ImportError, the example starts again under /usr/bin/python3.
"""

import os
import sys

SYSTEM_PYTHON = "/usr/bin/python3"


def ensure():
    try:
        import numpy  # noqa: F401
    except ImportError:
        if os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON) and os.access(
                SYSTEM_PYTHON, os.X_OK):
            print(f"{sys.executable} has no numpy: running under {SYSTEM_PYTHON}", file=sys.stderr)
            os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, *sys.argv])
        raise
