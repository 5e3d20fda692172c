"""Figures of merit: :mod:`.names` (the table, pure), :mod:`.compute` (from a time series),
:mod:`.claims` (the paper's claims as checks). Import the submodule you need; this package
imports nothing heavy."""
