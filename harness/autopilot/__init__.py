"""Identification and design of an aircraft's loops, for ``aapf-aircraft measure`` and ``tune``:
the point mass fitted to the closed inner loops (:mod:`.identify`), the open-loop plants
(:mod:`.inner_identify`), frequency responses and margins (:mod:`.loop_design`) and the
generic autopilot's gains (:mod:`.inner_tune`).

It flies the models through :mod:`harness.backends` and is imported only by those commands,
never by a run (``tests/test_architecture.py`` says so).
"""
