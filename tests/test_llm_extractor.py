"""`--extractor llm` (assemplanner.knowledge.readers.llm_extractor) through the scripted server."""

from __future__ import annotations

import json

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.readers.llm_extractor import extract, number_lines
from assemplanner.llm import LLMClient
from llm_server import scripted_llm  # noqa: F401

DOC = """Work instruction, pump pm7 (rev B)

First the operator seats the pump housing p301 in the fixture; this takes about 30 seconds.
Then the impeller p302 goes onto the shaft of the housing, pressed with the arbor press (45 s).
Finally two screws p303 close the cover, tightened with the torque driver.
"""

GOOD = {
    "products": [
        {
            "id": "pm7",
            "kind": "pump",
            "line": 1,
            "steps": [
                {"index": 1, "operation": "Seat pump housing", "duration": 30, "line": 3,
                 "parts": [{"name": "pump housing", "part_number": "p301", "quantity": 1, "role": "base"}]},
                {"index": 2, "operation": "Press impeller", "duration": 45, "line": 4, "tools": ["arbor press"],
                 "parts": [{"name": "impeller", "part_number": "p302", "quantity": 1, "role": "assembly"},
                           {"name": "previous step assembly", "previous_assembly": True, "role": "base"}]},
                {"index": 3, "operation": "Close cover", "line": 5, "tools": ["torque driver"],
                 "parts": [{"name": "screw", "part_number": "p303", "quantity": 2, "role": "assembly"}]},
            ],
        }
    ]
}


def invented(part_number: str) -> dict:
    data = json.loads(json.dumps(GOOD))
    data["products"][0]["steps"][2]["parts"][0]["part_number"] = part_number
    return data


def client_for(server) -> LLMClient:
    client = LLMClient(server.model, api_base=server.url, timeout=10)
    client.backoff = 0.01
    return client


def test_extracts_products_from_free_text(scripted_llm):
    scripted_llm.push(json=GOOD)
    [product] = extract(DOC, "pm7.txt", client_for(scripted_llm))
    assert product.id == "pm7" and product.kind == "pump"
    assert [s.operation for s in product.steps] == ["Seat pump housing", "Press impeller", "Close cover"]
    second = product.steps[1]
    assert second.tools == ["arbor press"] and second.duration == 45 and second.line == 4
    assert [(p.part_number, p.role) for p in second.parts] == [("p302", "assembly"), (None, "base")]
    assert second.parts[1].previous_assembly is True
    # The step's text is the document's own line, not something the model wrote.
    assert second.text == DOC.splitlines()[3].strip()
    assert product.steps[0].op_type  # classified by the same rules as the other readers
    [request] = scripted_llm.chat_requests
    prompt = request["messages"][-1]["content"]
    assert "4| Then the impeller p302" in prompt  # numbered lines
    schema_message = request["messages"][0]["content"]
    assert "AssemPlanner process document" in schema_message  # DOCUMENT_SCHEMA is in the request


def test_invented_part_is_reasked(scripted_llm):
    scripted_llm.push(json=invented("p999"))
    scripted_llm.push(json=GOOD)
    [product] = extract(DOC, "pm7.txt", client_for(scripted_llm))
    assert [u.part_number for u in product.steps[2].parts] == ["p303"]
    reask = scripted_llm.chat_requests[1]["messages"][-1]["content"]
    assert "'p999'" in reask and "does not occur in the document" in reask


def test_persistent_invention_raises_input_error_naming_the_part(scripted_llm):
    for _ in range(3):
        scripted_llm.push(json=invented("p999"))
    with pytest.raises(InputError) as err:
        extract(DOC, "pm7.txt", client_for(scripted_llm))
    assert "part p999" in err.value.message and err.value.where == "pm7.txt"
    assert len(scripted_llm.chat_requests) == 3


def test_part_number_must_be_a_whole_token(scripted_llm):
    # "p30" is a prefix of p301 in the text, but no part is numbered p30.
    scripted_llm.push(json=invented("p30"))
    scripted_llm.push(json=GOOD)
    extract(DOC, "pm7.txt", client_for(scripted_llm))
    assert "'p30'" in scripted_llm.chat_requests[1]["messages"][-1]["content"]


def test_schema_violation_and_bad_line_are_reasked(scripted_llm):
    scripted_llm.push(json={"products": [{"id": "pm7"}]})  # no steps
    bad_line = json.loads(json.dumps(GOOD))
    bad_line["products"][0]["steps"][0]["line"] = 40
    scripted_llm.push(json=bad_line)
    scripted_llm.push(json=GOOD)
    products = extract(DOC, "pm7.txt", client_for(scripted_llm))
    assert products[0].steps[0].line == 3
    assert "'steps' is a required property" in scripted_llm.chat_requests[1]["messages"][-1]["content"]
    assert "cites line 40" in scripted_llm.chat_requests[2]["messages"][-1]["content"]


def test_invented_product_id_is_reasked(scripted_llm):
    wrong = json.loads(json.dumps(GOOD))
    wrong["products"][0]["id"] = "pump-7"
    scripted_llm.push(json=wrong)
    scripted_llm.push(json=GOOD)
    assert extract(DOC, "pm7.txt", client_for(scripted_llm))[0].id == "pm7"


def test_empty_document_needs_no_model(scripted_llm):
    with pytest.raises(InputError, match="empty"):
        extract("\n  \n", "blank.txt", client_for(scripted_llm))
    assert scripted_llm.requests == []


def test_number_lines():
    assert number_lines("a\nb") == "1| a\n2| b"
    assert number_lines("\n".join("x" * 10)).splitlines()[9] == "10| x"


def test_ingest_read_document_with_llm_extractor(scripted_llm, tmp_path):
    from assemplanner.knowledge.ingest import read_document

    path = tmp_path / "pm7.txt"
    path.write_text(DOC, encoding="utf-8")
    scripted_llm.push(json=GOOD)
    doc, graphs = read_document(path, extractor="llm", client=client_for(scripted_llm))
    assert doc.reader == "llm" and [p.id for p in doc.products] == ["pm7"]
    [statements] = graphs.values()
    assert any("p302" in s for s in statements)
