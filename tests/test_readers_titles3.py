"""A plain title line names the product in the numbered and prose layouts where Markdown takes one (issue 12 §1).

Found by two colleagues writing plant documents: a numbered work instruction (.txt) titled
'Print head carriage PHC4 (rev. B) - thermal head carriage for the label printer',
'Print head carriage PHC4 (rev. B)' or 'Cabinet door damper CDD3 - assembly instruction' was stored
as product 'phc4' / 'cdd3' (from the file name) with kind 'product' as soon as a free-text line
stood between the title and step 1, or a letterhead line stood right above the title; only
'Assembly process for print head carriage PHC4' worked. The Markdown reader takes such a title
(tabular.Namer: one that opens the document holds over text down to the table, one right above
the table counts whatever comes before it). In the prose layout a plain title of a later product
was read as a step of the product above it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import read_document
from assemplanner.knowledge.readers import numbered, prose
from kbtools import cli, cli_json, write

TITLES = [
    ("Print head carriage PHC4 (rev. B) - thermal head carriage for the label printer", "PHC4", "print head carriage"),
    ("Print head carriage PHC4 (rev. B)", "PHC4", "print head carriage"),
    ("Cabinet door damper CDD3 - assembly instruction", "CDD3", "cabinet door damper"),
]
IDS = ["PHC4-subtitle", "PHC4-rev", "CDD3-subtitle"]

NUMBERED = (
    "1. Fit carriage: place the carriage p401 on the rail p400. Tool: hand. Part: 1 carriage p401. Time: 10 s.\n"
    "2. Fit head: screw the thermal head p402 to the carriage. Tool: screwdriver. Part: 1 thermal head p402. Time: 20 s.\n"
)
PROSE = (
    "Fit carriage: place the carriage p401 on the rail p400. The rail is the base part.\n"
    "Fit head: screw the thermal head p402 to the carriage p401 using a screwdriver.\n"
)
PROSE2 = (
    "Fit damper: press the damper p501 into the door p500. The door is the base part.\n"
    "Fit cap: snap the cap p502 onto the damper p501.\n"
)
NOTE = "Wear gloves when handling the thermal head."


def one(path: Path):
    doc, _ = read_document(path)
    assert doc.reader == "numbered"
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


@pytest.mark.parametrize("title, pid, kind", TITLES, ids=IDS)
def test_numbered_title_over_a_free_text_line(tmp_path, title, pid, kind):
    # The file is named after the ID in lower case, as the colleagues' were: the fallback would be 'phc4', 'product'.
    for k, text in enumerate((f"{title}\n{NOTE}\n\n{NUMBERED}", f"{title}\n\n{NOTE}\n\n{NUMBERED}")):
        p = one(write(tmp_path / str(k) / f"{pid.lower()}.txt", text))
        assert (p.id, p.kind, p.title, len(p.steps)) == (pid, kind, title, 2), text
        assert [s.operation for s in p.steps] == ["Fit carriage", "Fit head"]
        # The free-text line stays a note of the product, as under an 'Assembly process for ...' heading.
        assert p.notes == [f"line {2 + k} above the first step is read as a note, not a step: {NOTE!r}"]


@pytest.mark.parametrize("title, pid, kind", TITLES, ids=IDS)
def test_numbered_title_below_a_letterhead_line(tmp_path, title, pid, kind):
    for text in (f"ACME plant 3 work instructions\n{title}\n\n{NUMBERED}", f"ACME plant 3 work instructions\n{title}\n{NUMBERED}"):
        p = one(write(tmp_path / f"{pid.lower()}.txt", text))
        assert (p.id, p.kind, p.title, len(p.steps), p.notes) == (pid, kind, title, 2, []), text


def test_numbered_title_with_the_cli(tmp_path):
    doc = write(tmp_path / "docs" / "phc4.txt", f"{TITLES[0][0]}\n{NOTE}\n\n{NUMBERED}")
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(doc), "--kb", kb, "--json")
    assert res.returncode == 0, res.stderr
    shown = cli_json("kb", "show", "PHC4", "--kb", kb)
    assert (shown["id"], shown["kind"], len(shown["steps"])) == ("PHC4", "print head carriage", 2)


def test_numbered_title_precision(tmp_path):
    """A step line and a 'Note:' line never name the product, nor does a free-text line with an ID below the title;
    a title with no ID token keeps today's reading (the file name, or an error that says where and how)."""
    text = (f"{TITLES[1][0]}\nNote: see drawing PHC3-07 for the rail.\nReplaces carriage PHC3\n\n{NUMBERED}")
    p = one(write(tmp_path / "a" / "phc4.txt", text))
    assert (p.id, p.kind, len(p.steps)) == ("PHC4", "print head carriage", 2)
    assert [n.split(":", 1)[0] for n in p.notes] == ["line 2 above the first step is read as a note, not a step",
                                                     "line 3 above the first step is read as a note, not a step"]
    # Step lines stay steps: the first step names the product only by its file.
    p = one(write(tmp_path / "b" / "phc4.txt", NUMBERED))
    assert (p.id, p.kind, len(p.steps)) == ("phc4", "product", 2)
    # The same title without its ID token: no product heading.
    bare = f"Print head carriage (rev. B) - thermal head carriage for the label printer\n{NOTE}\n\n{NUMBERED}"
    p = one(write(tmp_path / "c" / "phc4.txt", bare))
    assert (p.id, p.kind, len(p.steps), p.notes) == ("phc4", "product", 2, [])
    with pytest.raises(InputError) as err:
        numbered.read(bare, "wi.txt")
    assert err.value.where == "wi.txt:4" and "name the product on a line above its steps" in str(err.value)


@pytest.mark.parametrize("title, pid, kind", TITLES, ids=IDS)
def test_prose_title_of_a_later_product(tmp_path, title, pid, kind):
    first = "Label printer carriage LPC1 (rev. A)"
    for text in (f"{first}\n\n{PROSE}\n{title}\n\n{PROSE2}", f"{first}\n\n{PROSE}\n{title}\n{PROSE2}"):
        doc, _ = read_document(write(tmp_path / "line3.txt", text))
        assert doc.reader == "prose"
        got = [(p.id, p.kind, [s.operation for s in p.steps]) for p in doc.products]
        assert got == [("LPC1", "label printer carriage", ["Fit carriage", "Fit head"]),
                       (pid, kind, ["Fit damper", "Fit cap"])], text
    # As the first product's title it already was one (and still is).
    doc, _ = read_document(write(tmp_path / "one" / f"{pid.lower()}.txt", f"{title}\n\n{PROSE}"))
    assert [(p.id, p.kind, len(p.steps)) for p in doc.products] == [(pid, kind, 2)]


def test_prose_step_lines_stay_steps_below_a_product():
    """A step after a blank line that holds an ID but starts with an instruction verb, or an ID alone, is a step;
    a plain title there names the next product."""
    head = "Assembly process for print head carriage PHC4\n\n" + PROSE + "\n"
    for line in ("Check continuity with tester T5", "Tighten screws M4 with torque wrench TW2", "PHC5"):
        got = [(p.id, len(p.steps)) for p in prose.read(head + line + "\n" + PROSE, "x.txt")]
        assert got == [("PHC4", 5)], line
    got = [(p.id, p.kind, len(p.steps)) for p in prose.read(head + TITLES[2][0] + "\n" + PROSE2, "x.txt")]
    assert got == [("PHC4", "print head carriage", 2), ("CDD3", "cabinet door damper", 2)]


def test_numbered_document_number_is_no_title_over_notes(tmp_path):
    """A document's number opening the file ('Work instruction WI-114') does not take the product from the file name
    over a note line or below a letterhead line; the product's own title there does."""
    for head in ("Work instruction WI-114\nPlant 3, line 2 assembly\n\n", "ACME plant 3\nSOP-0042\n"):
        p = one(write(tmp_path / "a" / "phc4.txt", head + NUMBERED))
        assert (p.id, p.kind) == ("phc4", "product"), head
    p = one(write(tmp_path / "b" / "phc4.txt", f"ACME plant 3\n{TITLES[1][0]}\n{NUMBERED}"))
    assert (p.id, p.kind) == ("PHC4", "print head carriage")
