"""``python -m nsforce``: the ``nsforce`` command line (see :mod:`nsforce.cli`)."""

from nsforce.cli import main

raise SystemExit(main())
