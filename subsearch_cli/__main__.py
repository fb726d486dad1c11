"""``python -m subsearch_cli ...``: the ``subsearch`` command line."""

import sys

from . import main

sys.exit(main())
