"""The reproduction report (``aapf-report``: Tables 2-3, the figures, the baselines) and the held-out comparison.

``build`` flies the report and writes docs/reproduction/README.md; ``findings`` holds the rules
that make its sentences (the other studies' pages use them too); ``compare`` writes the held-out
comparison of ``aapf-tune --evaluate`` (docs/reproduction/which_controller.md).
"""
