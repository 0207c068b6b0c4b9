"""``python -m kbsearch`` is the ``kbsearch`` command."""

import sys

from kbsearch.cli import main

sys.exit(main())
