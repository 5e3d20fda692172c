"""The command-line edge: ``aapf-run`` (:mod:`.run`), ``aapf-sweep`` (:mod:`.sweep`), ``aapf-plot``
(:mod:`.plot`), ``aapf-report`` (:mod:`.report`), ``python -m harness.cli.demo``; shared pieces in
:mod:`.common`. Each imports what it needs only after parsing its arguments.

Every command runs numpy's BLAS on one thread unless ``OPENBLAS_NUM_THREADS`` says otherwise
(set here, before numpy is imported). The harness's matrices are small, so a second thread
never speeds anything up, but OpenBLAS starts one per core when it loads and that thread spins
for about 0.1 s of CPU waiting for work (docs/performance.md); sweeps, tuning and the race
already run one process per core, whose BLAS threads would only contend with each other. It
also makes a sum that OpenBLAS would split between threads the same on any number of cores."""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
