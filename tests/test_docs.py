"""The docs' cross-references resolve.

Code, tests, experiment files and the READMEs cite sections of ``grasp_library/README.md`` (the
reference) and ``grasp_library/JOURNAL.md`` (the dated journal) as ``FILE, "Section name"``.
Each cited name must begin a heading of that file or a paragraph (a bold title, or plain text at
the start of a paragraph), so moving a section without its citations fails here; and every
relative Markdown link of the READMEs and the journal must name a file of the repository.
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ("grasp_library/README.md", "grasp_library/JOURNAL.md")
# FILE, then optional closing backticks/parenthesis and a comma, then "name" (possibly wrapped
# over comment lines).
CITE = re.compile(r"(grasp_library/(?:README|JOURNAL)\.md)`*\)?,?\s+\"([^\"]+)\"")
COMMENT_WRAP = re.compile(r"\s*\n\s*(?:#:?|//)?\s*")


def _tracked(suffixes=(".py", ".md", ".yaml", ".toml")) -> list[Path]:
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:                      # not a git checkout: walk the tree instead
        return [p for p in ROOT.rglob("*") if p.suffix in suffixes and ".venv" not in p.parts]
    return [ROOT / f for f in out.stdout.split() if f.endswith(suffixes)]


def _starts(doc: str) -> list[str]:
    """What a citation may name in ``doc``: headings, bold titles, paragraph openings."""
    text = (ROOT / doc).read_text()
    starts = [m.group(1) for m in re.finditer(r"^#{1,4} (.+)$", text, re.M)]
    starts += [m.group(1) for m in re.finditer(r"\*\*([^*]+)\*\*", text)]
    starts += [p.strip().replace("\n", " ") for p in re.split(r"\n\s*\n", text) if p.strip()]
    return [re.sub(r"\s+", " ", s) for s in starts]


def _citations():
    for path in _tracked():
        text = path.read_text(errors="replace")
        for m in CITE.finditer(text):
            name = COMMENT_WRAP.sub(" ", m.group(2)).strip()
            line = text.count("\n", 0, m.start()) + 1
            yield path.relative_to(ROOT), line, m.group(1), name
    # the journal cites its own sections as: section "Name"
    journal = ROOT / "grasp_library/JOURNAL.md"
    text = journal.read_text()
    for m in re.finditer(r"\bsection\s+\"([^\"]+)\"", text):
        yield (journal.relative_to(ROOT), text.count("\n", 0, m.start()) + 1,
               "grasp_library/JOURNAL.md", re.sub(r"\s+", " ", m.group(1)).strip())


def test_there_are_citations_to_check():
    found = {doc for _, _, doc, _ in _citations()}
    assert set(DOCS) <= found


@pytest.mark.parametrize("doc", DOCS)
def test_every_cited_section_exists(doc):
    starts = [s.lower() for s in _starts(doc)]
    missing = [f"{p}:{line}: \"{name}\"" for p, line, d, name in _citations() if d == doc
               and not any(s.startswith(name.lower().rstrip(".,")) for s in starts)]
    assert not missing, f"sections cited but not in {doc}:\n" + "\n".join(missing)


@pytest.mark.parametrize("doc", ["README.md", *DOCS, "objects/README.md"])
def test_relative_links_resolve(doc):
    path = ROOT / doc
    bad = []
    for m in re.finditer(r"\]\(([^)#\s]+)(#[^)]*)?\)", path.read_text()):
        target = m.group(1)
        if re.match(r"[a-z]+://", target):
            continue
        if not (path.parent / target).exists():
            bad.append(target)
    assert not bad, f"{doc} links to missing files: {bad}"


def test_journal_contents_match_its_headings():
    text = (ROOT / "grasp_library/JOURNAL.md").read_text()
    heads = re.findall(r"^#{2,3} (.+)$", text, re.M)

    def anchor(h):      # GitHub's rule: lower case, punctuation dropped, spaces to hyphens
        return re.sub(r"[^\w\- ]", "", h.lower().strip()).replace(" ", "-")

    anchors = {anchor(h) for h in heads}
    linked = re.findall(r"^\s*- \[[^\]]+\]\(#([^)]+)\)", text, re.M)
    assert linked, "the journal has no contents list"
    assert set(linked) <= anchors, sorted(set(linked) - anchors)
    assert anchors - {"contents"} <= set(linked), sorted(anchors - {"contents"} - set(linked))
