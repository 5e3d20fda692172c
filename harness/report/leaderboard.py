"""The fair race's answer in the reproduction report's first screen.

``docs/reproduction/README.md`` opens with the answer of the committed leaderboard
(docs/reproduction/leaderboard/leaderboard.md, written by ``aapf-bench``): the sentences
between its answer markers, quoted as they are, so the report states no finding of its own
about the race. :func:`section` makes the block; ``aapf-report`` writes it at the top of the
report and ``python -m harness.report.leaderboard docs/reproduction`` (run by ``make
leaderboard``) puts it in place in an existing report.
"""

from __future__ import annotations

import sys
from pathlib import Path

from harness.bench.render import ANSWER_CLOSE, ANSWER_OPEN

OPEN, CLOSE = "<!-- leaderboard -->", "<!-- /leaderboard -->"
LEADERBOARD = Path("leaderboard") / "leaderboard.md"


def answer_lines(leaderboard_md: str) -> list[str]:
    """The lines between the leaderboard's answer markers (none if it has none)."""
    lines = leaderboard_md.splitlines()
    if ANSWER_OPEN not in lines or ANSWER_CLOSE not in lines:
        return []
    return lines[lines.index(ANSWER_OPEN) + 1: lines.index(ANSWER_CLOSE)]


def section(report_dir: Path) -> str:
    """The block the report opens with, from ``report_dir/leaderboard/leaderboard.md``."""
    md = report_dir / LEADERBOARD
    head = [OPEN, "## Read first: the fair race", ""]
    if not md.is_file():
        body = ["No leaderboard has been written here yet: `make leaderboard` runs "
                "`aapf-bench suites/gusttrack.yaml` (docs/benchmark.md)."]
    else:
        body = ["Every controller tuned with the same budget on the same training flights, then flown on "
                "held-out test cases no entry was tuned on, on both aircraft "
                f"([the leaderboard]({LEADERBOARD.as_posix()}), `aapf-bench suites/gusttrack.yaml`, "
                "docs/benchmark.md). Is there a test family where an AAPF-PID entry beats the best "
                "non-AAPF entry given the same information? The leaderboard's rule answers:", "",
                *answer_lines(md.read_text(encoding="utf-8"))]
    return "\n".join([*head, *body, "", CLOSE]) + "\n"


def splice(report: str, block: str) -> str:
    """``report`` with its leaderboard block replaced by ``block`` (or inserted after the title's paragraph)."""
    if OPEN in report and CLOSE in report:
        start = report.index(OPEN)
        end = report.index(CLOSE) + len(CLOSE)
        return report[:start] + block.rstrip("\n") + report[end:]
    lines = report.split("\n")
    at = next((i for i, line in enumerate(lines) if i > 0 and line.startswith("## ")), len(lines))
    return "\n".join(lines[:at]) + "\n" + block + "\n" + "\n".join(lines[at:])


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m harness.report.leaderboard REPORT_DIR", file=sys.stderr)
        return 2
    from harness.outputs.owned import write_text

    folder = Path(args[0])
    readme = folder / "README.md"
    write_text(readme, splice(readme.read_text(encoding="utf-8"), section(folder)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
