"""`python -m uam_bringup.cli`: the `uam` command (bin/uam, the tests)."""

import sys

from uam_bringup.cli.main import main

sys.exit(main())
