"""python3 -m clearance FILES...: the clearance-check command."""
import sys

from .cli import main

sys.exit(main())
