import os
import sys

try:
    from .cli import main
    code = main()
except KeyboardInterrupt:   # Ctrl-C while Python imports the package, before main() can say it
    print("interrupted (Ctrl-C)", file=sys.stderr)
    code = 130
if code == 130:
    # Interrupted: what was computed is written and flushed; leave without waiting for (or hearing
    # the complaints of) a Dask cluster that a second Ctrl-C left running.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
sys.exit(code)
