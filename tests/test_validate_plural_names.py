"""`kb validate` reads a part's name in the singular word by word (blind672, blind694 observations): 'micro switches'
and 'micro switch', 'hex bolts M6' and 'hex bolt M6' are one name, so one part number under both is no conflict; two
different names still are."""

from __future__ import annotations

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.store import LocalKnowledgeBase
from assemplanner.knowledge.validate import _singular, validate
from kbtools import write

HEAD = "| Step | Operation | Description | Tool | Parts | Time |\n|---|---|---|---|---|---|\n"


def test_plural_words_anywhere_in_a_name_are_one_name(tmp_path):
    write(tmp_path / "docs" / "lsk4.md", "# Routing: limit switch bracket LSK4\n\n" + HEAD
          + "| 1 | Fit switches | Fit the two switches. | driver | 2 micro switches p9951; 2 hex bolts M6 p9952; 1 spring p9953 | 20 s |\n")
    write(tmp_path / "docs" / "lsc2.md", "# Routing: cam limit switch bracket LSC2\n\n" + HEAD
          + "| 1 | Fit switch | Fit the switch. | driver | 1 micro switch p9951; 1 hex bolt M6 p9952; 1 washer p9953 | 20 s |\n")
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        ingest_paths(kb, [tmp_path / "docs"])
        conflicts = [f.message for f in validate(kb) if f.code == "part-names"]
    assert len(conflicts) == 1 and "p9953" in conflicts[0], conflicts


def test_singular_forms():
    assert _singular("micro switches") == _singular("micro switch")
    assert _singular("hex bolts m6") == _singular("hex bolt m6")
    assert _singular("assemblies") == "assembly"
    assert _singular("brass bushes") == "brass bush"
    assert _singular("brass gland") == "brass gland"  # no plural: -ss
    assert _singular("pressure spring") != _singular("spring seat")
