"""Experiment harness: scenarios, gusts, the closed loop on JSBSim, outputs."""
