"""Every relative Markdown link of README.md and docs/ resolves: the file exists and, where the
link names an anchor, a heading of that file makes it (GitHub's rule: lower case, punctuation
dropped, spaces to hyphens). A page split or a heading renamed breaks this, not a reader."""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def slug(heading: str) -> str:
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def anchors(page: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    return {slug(m.group(1)) for m in re.finditer(r"^#{1,6} (.*)$", text, flags=re.M)}


def broken_links(page: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    bad = []
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z][a-z0-9+.-]*:", target):
            continue  # https:, mailto:
        path, _, anchor = target.partition("#")
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            bad.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            bad.append(f"{target}: no such heading")
    return bad


def test_every_relative_link_resolves():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
    bad = {str(p.relative_to(ROOT)): b for p in pages if (b := broken_links(p))}
    assert not bad, bad


def test_a_missing_heading_is_found(tmp_path):
    (tmp_path / "a.md").write_text("# Title\n\n## The point mass (`like: <name>`)\n")
    (tmp_path / "b.md").write_text("[ok](a.md#the-point-mass-like-name) [bad](a.md#nope) [gone](c.md)\n")
    assert broken_links(tmp_path / "b.md") == ["a.md#nope: no such heading", "c.md: no such file"]
