"""The escapes' ablation (``python -m harness.report.ablation``, docs/reproduction/ablation.md).

``study`` plans, tunes and flies every escape set on every JSBSim aircraft; ``render`` writes
the page and its data from the runs; ``findings`` holds the rules that make its sentences.
"""
