"""The command-line edge: ``aapf-run`` (:mod:`.run`), ``aapf-sweep`` (:mod:`.sweep`), ``aapf-plot``
(:mod:`.plot`), ``aapf-report`` (:mod:`.report`), ``python -m harness.cli.demo``; shared pieces in
:mod:`.common`. Each imports what it needs only after parsing its arguments."""
