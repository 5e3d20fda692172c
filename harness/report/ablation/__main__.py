"""``python -m harness.report.ablation``: the escapes' ablation (:mod:`harness.report.ablation.study`)."""
from harness.report.ablation.study import main

if __name__ == "__main__":
    raise SystemExit(main())
