"""python -m triaxdem.scorecard: the command line (triaxdem.scorecard.render.main)."""

import sys

from .render import main

sys.exit(main())
