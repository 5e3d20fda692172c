"""The airframe workshop of ``aapf-aircraft``: adopting a JSBSim model (:mod:`.adopt`, wired by
:mod:`.wiring` through the flight-control graph of :mod:`.fcs_graph`), the generic autopilot
(:mod:`.generic_autopilot`), the autopilot contract (:mod:`.contract`), the level-flight
envelope (:mod:`.envelope`) and the whole check (:mod:`.checkup`).

It builds on the flight models (:mod:`harness.backends`) and is imported only by the commands
that change an aircraft, never by a run (``tests/test_architecture.py`` says so).
"""
