"""The studies that write docs/reproduction/, one subpackage or module per study.

``paper`` (``aapf-report``: the paper's tables and figures, the held-out comparison),
``plant`` (the plant ladder and the cross-fidelity findings), ``ablation`` (the escapes),
``formation`` (the datalink study), ``aircraft`` (the report on the second airframe) and
``leaderboard`` (the benchmark's answer spliced into the report).
"""
