import sys

from peda.cli import main

sys.exit(main())
