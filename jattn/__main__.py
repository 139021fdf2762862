import sys

from jattn.cli import main

sys.exit(main())
