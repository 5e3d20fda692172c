"""``python -m harness.report.plant``: the plant study (:mod:`harness.report.plant.study`)."""
import sys

from harness.report.plant.study import main

if __name__ == "__main__":
    sys.exit(main())
