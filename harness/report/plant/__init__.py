"""The plant study (``python -m harness.report.plant``, docs/reproduction/plant.md).

``study`` flies the ladder of plants and the Figure 11 boundaries; ``render`` writes the page,
its tables and plots from the measured data; ``fidelity`` compares the point mass with JSBSim
run for run (also read by the ablation).
"""
