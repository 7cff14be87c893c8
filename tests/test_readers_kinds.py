"""A product's kind and ID as a title names them, the same in every layout (issue 12 §1).

Found by people writing documents: "DC isolator switch DCS5" lost its "DC" (read as a rating),
"Assembly steps for charge inlet CIN3" kept its lead-in as the kind, "tiller tine assembly TTA2"
lost its "assembly", and a routing sheet 'pgr5-routing.csv' whose product column says PGR5 stored
the file name's spelling. Each test writes its documents, ingests them into a knowledge base and
checks what the knowledge base holds (product ID and kind).

The rule for a kind's case: lower case, but a word written in capitals (an acronym or a formula:
DC, LED, AC/DC, CO2) stays as written; a kind written all in capitals is lower-cased as a whole.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.store import LocalKnowledgeBase
from kbtools import write

NUMBERED = (
    "1. Fit cover: place the cover p1 onto the base p2. Tool: hand. Part: 1 base p2 (base), 1 cover p1. Time: 10 s.\n"
    "2. Fit screw: screw the screw p3 in. Tool: screwdriver. Part: 1 screw p3. Time: 5 s. After: 1.\n"
)
PROSE = (
    "Fit cover: place the cover p1 onto the base p2. The base is the base part.\n"
    "Fit screw: screw the screw p3 into the cover p1 using a screwdriver.\n"
)
TABLE = (
    "| Op | Operation | Tools | Time (s) | After |\n|---|---|---|---|---|\n"
    "| 10 | Fit cover | hand | 10 | |\n| 20 | Fit screw | screwdriver | 5 | 10 |\n"
)


def _docx(path: Path, title: str) -> Path:
    import docx

    d = docx.Document()
    d.add_heading(title, level=1)
    for line in PROSE.splitlines():
        d.add_paragraph(line)
    d.save(path)
    return path


def layouts(folder: Path, title: str) -> list[Path]:
    """One document per layout, each titled `title`: numbered steps, prose, a Markdown heading over a table,
    a plain line over a table, a Word heading over prose."""
    return [
        write(folder / "numbered.txt", f"{title}\n{NUMBERED}"),
        write(folder / "prose.txt", f"{title}\n\n{PROSE}"),
        write(folder / "heading.md", f"# {title}\n\n{TABLE}"),
        write(folder / "plain.md", f"{title}\n\n{TABLE}"),
        _docx(folder / "word.docx", title),
    ]


def kb_products(tmp_path: Path, paths: list[Path]) -> dict[str, list[tuple[str, str]]]:
    """{document name: [(product ID, kind)]} as the knowledge base holds them."""
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        results = ingest_paths(kb, paths)
        assert [r.status for r in results] == ["added"] * len(paths), [(r.status, r.error) for r in results]
        rows = kb.products()
    out: dict[str, list[tuple[str, str]]] = {}
    for row in rows:
        out.setdefault(row["document"], []).append((row["id"], row["kind"]))
    return out


def assert_every_layout(tmp_path: Path, title: str, pid: str, kind: str) -> None:
    docs = tmp_path / "docs"
    paths = layouts(docs, title)
    found = kb_products(tmp_path, paths)
    assert found == {p.name: [(pid, kind)] for p in paths}


# ---------------------------------------------------------------------------- 1. an acronym in the kind


@pytest.mark.parametrize(
    "title, pid, kind",
    [
        ("DC isolator switch DCS5", "DCS5", "DC isolator switch"),
        ("Assembly process for DC isolator switch DCS5", "DCS5", "DC isolator switch"),
        ("Assembly process for LED curing light LCL4", "LCL4", "LED curing light"),
        ("AC/DC power supply PS4", "PS4", "AC/DC power supply"),
        ("Assembly process for AC motor ACM2 (rev. B)", "ACM2", "AC motor"),
    ],
)
def test_an_acronym_of_the_kind_is_kept_as_written(tmp_path, title, pid, kind):
    assert_every_layout(tmp_path, title, pid, kind)


@pytest.mark.parametrize(
    "title, pid, kind",
    [
        ("Safety relay, 24 V DC SR2", "SR2", "safety relay"),  # a rating after a comma is no kind
        ("Relay DC RK2", "RK2", "relay"),  # a bare DC after the kind is a rating
        ("Assembly process for HYDRAULIC CYLINDER HC2", "HC2", "hydraulic cylinder"),  # all capitals: lower case
        ("Assembly process for Ball Valve BV40", "BV40", "ball valve"),
    ],
)
def test_ratings_and_capitalised_titles_still_give_a_lower_case_kind(tmp_path, title, pid, kind):
    assert_every_layout(tmp_path, title, pid, kind)


# ---------------------------------------------------------------------------- 2. lead-ins are decoration


@pytest.mark.parametrize(
    "lead",
    ["Assembly steps for", "Assembly instructions for", "Work steps for", "Steps to assemble", "Steps to assemble the",
     "Steps for", "Assembly procedure for", "Assembly process for", "How to assemble the", "Assembly steps:"],
)
def test_a_lead_in_is_no_part_of_the_kind(tmp_path, lead):
    assert_every_layout(tmp_path, f"{lead} charge inlet CIN3", "CIN3", "charge inlet")


# ---------------------------------------------------------------------------- 3. a kind may end in "assembly"


@pytest.mark.parametrize(
    "title",
    ["Assembly process for tiller tine assembly TTA2", "Tiller tine assembly TTA2", "Assembly steps for tiller tine assembly TTA2",
     "Tiller tine assembly TTA2 (rev. C)"],
)
def test_a_kind_may_end_in_assembly(tmp_path, title):
    assert_every_layout(tmp_path, title, "TTA2", "tiller tine assembly")


def test_assembly_after_the_id_or_alone_is_no_kind(tmp_path):
    docs = tmp_path / "docs"
    after = write(docs / "after.md", f"# Hydraulic cylinder HC2 assembly\n\n{TABLE}")
    alone = write(docs / "alone.md", f"# Assembly process for HC3 assembly\n\n{TABLE}")
    assert kb_products(tmp_path, [after, alone]) == {"after.md": [("HC2", "hydraulic cylinder")],
                                                     "alone.md": [("HC3", "product")]}


# ---------------------------------------------------------------------------- the same rule in a product column


def test_a_product_column_splits_kind_and_id_like_a_title(tmp_path):
    rows = ["DC isolator switch DCS5", "Tiller tine assembly TTA2", "Assembly steps for charge inlet CIN3"]
    body = "".join(f"{cell},10,Fit cover,hand,10,\n{cell},20,Fit screw,screwdriver,5,10\n" for cell in rows)
    sheet = write(tmp_path / "docs" / "routing.csv", "Product,Op,Operation,Tools,Time (s),After\n" + body)
    assert kb_products(tmp_path, [sheet]) == {
        "routing.csv": [("CIN3", "charge inlet"), ("DCS5", "DC isolator switch"), ("TTA2", "tiller tine assembly")]
    }


# ---------------------------------------------------------------------------- 4. the ID as the column writes it


@pytest.mark.parametrize(
    "file, cell, pid, kind",
    [
        ("pgr5-routing.csv", "PGR5", "PGR5", "product"),
        ("pgr5.csv", "PGR5", "PGR5", "product"),
        ("PGR5-routing.csv", "pgr5", "pgr5", "product"),
        ("planetary_gear_reducer_pgr5.csv", "PGR5", "PGR5", "planetary gear reducer"),  # the file still gives the kind
        ("pgr5-routing.csv", "Planetary gear reducer PGR5", "PGR5", "planetary gear reducer"),
    ],
)
def test_the_product_column_spells_the_id_not_the_file_name(tmp_path, file, cell, pid, kind):
    sheet = write(
        tmp_path / "docs" / file,
        f"Product,Op,Operation,Tools,Time (s),After\n{cell},10,Fit housing,hand,10,\n{cell},20,Fit gear,hand,5,10\n",
    )
    assert kb_products(tmp_path, [sheet]) == {file: [(pid, kind)]}


def test_the_file_name_still_names_a_sheet_without_a_product_column(tmp_path):
    sheet = write(tmp_path / "docs" / "pgr5-routing.csv",
                  "Op,Operation,Tools,Time (s),After\n10,Fit housing,hand,10,\n20,Fit gear,hand,5,10\n")
    assert kb_products(tmp_path, [sheet]) == {"pgr5-routing.csv": [("pgr5", "product")]}


def test_a_heading_still_spells_the_id_over_the_column(tmp_path):
    doc = write(tmp_path / "docs" / "valve.md", "# Ball valve BV40\n\n| Product | Operation |\n|---|---|\n| bv40 | A |\n| bv40 | B |\n")
    assert kb_products(tmp_path, [doc]) == {"valve.md": [("BV40", "ball valve")]}
