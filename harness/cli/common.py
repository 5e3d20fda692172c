"""What every ``aapf-*`` command shares: exit codes and a parser whose errors are one line."""

from __future__ import annotations

import argparse
from typing import NoReturn

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit 2, as for any bad input
    (argparse's own print the usage too); every ``aapf-*`` command uses it."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")
