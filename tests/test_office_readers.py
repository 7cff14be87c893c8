"""Office and PDF documents (issue 12 §2): .xlsx, .docx and text .pdf, written here by the tests.

The same process read from .md, .csv, .xlsx, .docx and .pdf must give the same graph apart from
provenance (source line or location, the text as written, the document node and its file).
"""

from __future__ import annotations

import datetime as dt
import zlib
from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.ingest import ingest_paths, read_document
from assemplanner.knowledge.store import LocalKnowledgeBase
from kbtools import cli, write
from llm_server import scripted_llm  # noqa: F401

TITLE = "Ball valve bv40 (rev. C)"
HEADER = ["Op", "Operation", "Description", "Tools", "Parts", "Time (s)", "After"]
ROWS = [
    [10, "Place body", "Put the body in the fixture.", "general tool", "1 valve body p1 (base)", 5, None],
    [20, "Insert ball", "Drop the ball into the body.", "general tool", "1 ball p2 (assembly); 1 valve body p1 (base)", 6.5, 10],
    [30, "Fit seat", "Press the seat onto the ball.", "pressing tool", "2 seats p3", 12, 20],
    [40, "Mark", "Laser mark the body.", "laser marker", None, 8, 10],
    [50, "Screw cover", "Tighten the cover to torque.", "thread tightening tool; torque wrench", "1 cover p4; 4 screws p5", 21, "30, 40"],
]

# A reading note says where a line of the document was kept as a note ('paragraph 3 above the first step ...'):
# provenance too (the docx and PDF have a line between the title and the table that the others have not).
PROVENANCE = {f"{v.NS}sourceLine", f"{v.NS}sourceLocation", f"{v.NS}sourceText", f"{v.NS}reader", f"{v.NS}sha256",
              f"{v.NS}documentName", f"{v.DCTERMS}source", f"{v.NS}readingNote"}


def _text(value) -> str:
    return "" if value is None else str(value)


def write_md(path: Path) -> Path:
    lines = [f"# {TITLE}", "", "| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(_text(c) for c in row) + " |" for row in ROWS]
    return write(path, "\n".join(lines) + "\n")


def write_csv(path: Path) -> Path:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow([TITLE])
    w.writerow(HEADER)
    for row in ROWS:
        w.writerow([_text(c) for c in row])
    return write(path, buf.getvalue())


def write_xlsx(path: Path, rows=ROWS, title=TITLE, sheet="Routing") -> Path:
    import openpyxl

    wb = openpyxl.Workbook()
    cover = wb.active
    cover.title = "Cover"
    cover["A1"] = "Plant 3 routings"
    cover["A2"] = "Approved by: QA"
    ws = wb.create_sheet(sheet)
    ws.append([title])
    ws.merge_cells(start_row=1, start_column=1, end_row=1, end_column=len(HEADER))
    ws.append([])
    ws.append(HEADER)
    for row in rows:
        ws.append(row)  # numbers stay numbers: 10, 6.5
    wb.save(path)
    return path


def write_docx(path: Path) -> Path:
    import docx

    d = docx.Document()
    d.add_paragraph("Plant 3 — work instructions")
    d.add_heading(TITLE, 1)
    d.add_paragraph("Read the whole instruction before you start.")
    table = d.add_table(rows=len(ROWS) + 1, cols=len(HEADER))
    for r, row in enumerate([HEADER, *ROWS]):
        for c, value in enumerate(row):
            table.cell(r, c).text = _text(value)
    d.add_heading("Safety", 2)
    d.add_paragraph("Wear gloves.")
    d.save(path)
    return path


def write_pdf(path: Path, pages_break_after: int | None = None) -> Path:
    from fpdf import FPDF

    pdf = FPDF()
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 16)
    pdf.cell(0, 10, TITLE, new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", size=9)
    pdf.cell(0, 8, "Plant 3, line 2", new_x="LMARGIN", new_y="NEXT")
    chunks = [ROWS] if pages_break_after is None else [ROWS[:pages_break_after], ROWS[pages_break_after:]]
    for k, chunk in enumerate(chunks):
        if k:
            pdf.add_page()
        with pdf.table(col_widths=(8, 20, 34, 26, 36, 10, 10)) as table:
            if k == 0:
                row = table.row()
                for c in HEADER:
                    row.cell(c)
            for values in chunk:
                row = table.row()
                for c in values:
                    row.cell(_text(c))
    pdf.output(str(path))
    return path


WRITERS = {"md": write_md, "csv": write_csv, "xlsx": write_xlsx, "docx": write_docx, "pdf": write_pdf}


def graph_without_provenance(path: Path) -> set[str]:
    doc, graphs = read_document(path)
    [statements] = graphs.values()
    doc_iri = f"<{v.document_iri(doc.name)}>"
    out = set()
    for s in statements:
        subject, predicate, rest = s.split(" ", 2)
        if predicate.strip("<>") in PROVENANCE:
            continue
        out.add(" ".join((subject, predicate, rest)).replace(doc_iri, "<document>"))
    return out


def test_same_process_from_every_format_gives_the_same_graph(tmp_path):
    graphs = {}
    for ext, writer in WRITERS.items():
        path = writer(tmp_path / f"instruction.{ext}")
        doc, _ = read_document(path)
        assert doc.reader == {"md": "markdown", "csv": "table"}.get(ext, ext)
        graphs[ext] = graph_without_provenance(path)
    reference = graphs["md"]
    assert any("Ball valve bv40 (rev. C)" in s for s in reference) and len(reference) > 80
    for ext, g in graphs.items():
        assert g == reference, (ext, sorted(g ^ reference)[:6])


def test_office_provenance_names_sheet_cell_table_row_page(tmp_path):
    xlsx = read_document(write_xlsx(tmp_path / "r.xlsx"))[0].products[0]
    assert (xlsx.id, xlsx.kind, xlsx.location) == ("bv40", "ball valve", "Routing!A1")
    assert [s.location for s in xlsx.steps] == [f"Routing!A{r}" for r in range(4, 9)]
    assert xlsx.steps[0].line is None and xlsx.steps[1].duration == 6.5 and xlsx.steps[0].op_code == "op 10"
    docx = read_document(write_docx(tmp_path / "w.docx"))[0].products[0]
    assert docx.location == "paragraph 2" and docx.steps[4].location == "table 1 row 6"
    pdf = read_document(write_pdf(tmp_path / "p.pdf"))[0].products[0]
    assert pdf.location == "page 1 line 1" and pdf.steps[0].location == "page 1 table 1 row 2"
    # In the store: ap:sourceLocation, as a QA answer or a planner can cite it.
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        ingest_paths(kb, [tmp_path / "r.xlsx"])
        rows = kb.select(v.SPARQL_PREFIXES + "SELECT ?loc WHERE { GRAPH ?g { ?s ap:stepIndex 5 ; ap:sourceLocation ?loc } }")
    assert [r["loc"].value for r in rows] == ["Routing!A8"]


def test_workbook_several_sheets_merged_cells_numbers_and_cell_errors(tmp_path):
    import openpyxl

    wb = openpyxl.Workbook()
    notes = wb.active
    notes.title = "Notes"
    notes["A1"] = "Routing sheets of line 2; HC2 is the new cylinder."
    hc = wb.create_sheet("Cylinders")
    hc.append(["Hydraulic cylinder HC2"])
    hc.append(["Product family:", "hydraulic cylinders"])
    hc.append(["Step", "Operation", "Time", "Tools"])
    hc.append([1, "Insert piston", dt.time(0, 0, 31), "general tool"])  # a duration typed as a clock time
    hc.append([2, "Fit seal", 12.0, "O-ring tool"])
    hc.append([])
    hc.append(["Product: HC3"])
    hc.append(["Step", "Operation", "Time"])
    hc.append([1, "Insert piston", 40])
    valves = wb.create_sheet("Valves")
    valves.append(["Product", "Type", "Op", "Operation", "Time (s)", "After"])
    valves.append(["ball valve bv40", None, 10, "Place body", 5, None])
    valves.append([None, None, 20, "Insert ball", 6, 10])
    valves.append(["GV1", "Gate valve", 10, "Place body", 4, None])
    valves.merge_cells("A2:A3")
    gv = wb.create_sheet("gv2")
    gv.append(["Operation", "Time"])
    gv.append(["Mount", 3])
    hidden = wb.create_sheet("Old")
    hidden.append(["Product", "Operation", "Time"])
    hidden.append(["zz1", "Obsolete", 1])
    hidden.sheet_state = "hidden"
    path = tmp_path / "line2.xlsx"
    wb.save(path)
    doc, _ = read_document(path)
    got = {p.id: p for p in doc.products}
    assert list(got) == ["HC2", "HC3", "bv40", "GV1", "gv2"]
    assert got["HC2"].kind == "hydraulic cylinder" and [s.duration for s in got["HC2"].steps] == [31, 12]
    assert got["HC3"].steps[0].location == "Cylinders!A9"
    assert (got["bv40"].kind, len(got["bv40"].steps), got["bv40"].steps[1].predecessors) == ("ball valve", 2, [1])
    assert got["GV1"].kind == "gate valve" and got["gv2"].steps[0].operation == "Mount"

    bad = openpyxl.Workbook()
    ws = bad.active
    ws.title = "Line 2"
    ws.append(["Product", "Operation", "Time"])
    ws.append(["hc9", "Insert", "soon"])
    bad.save(tmp_path / "bad.xlsx")
    with pytest.raises(InputError, match="cannot read the time") as err:
        read_document(tmp_path / "bad.xlsx")
    assert err.value.where.endswith("bad.xlsx:'Line 2'!C2")
    ws["C2"] = "=B2*2"
    bad.save(tmp_path / "formula.xlsx")
    with pytest.raises(InputError, match="formula") as err:
        read_document(tmp_path / "formula.xlsx")
    assert err.value.where.endswith("formula.xlsx:'Line 2'!C2")
    ws["C2"] = 3
    ws.append(["hc9", "Again", 4])
    ws.insert_cols(2)
    ws["B1"] = "Op"
    ws["B2"] = 10
    ws["B3"] = 10
    bad.save(tmp_path / "dup.xlsx")
    with pytest.raises(InputError, match="given twice") as err:
        read_document(tmp_path / "dup.xlsx")
    assert err.value.where.endswith("dup.xlsx:'Line 2'!B3")


def test_docx_with_merged_product_cells_and_docx_in_prose_and_numbered(tmp_path):
    import docx

    d = docx.Document()
    d.add_paragraph("Product family: ball valves")
    t = d.add_table(rows=4, cols=3)
    for r, row in enumerate([["Product", "Operation", "Time"], ["bv40", "Place body", "5"], ["", "Insert ball", "6"], ["BV41", "Place body", "4"]]):
        for c, value in enumerate(row):
            t.cell(r, c).text = value
    t.cell(1, 0).merge(t.cell(2, 0))
    d.save(tmp_path / "merged.docx")
    doc, _ = read_document(tmp_path / "merged.docx")
    assert [(p.id, len(p.steps)) for p in doc.products] == [("bv40", 2), ("BV41", 1)]

    d = docx.Document()
    d.add_paragraph("Plant 3")
    d.add_heading("Assembly process for connector cm1", 1)
    d.add_heading("Steps", 2)
    d.add_paragraph(
        "Install socket part: single positive sheet-type socket part p44 sequentially into insulator core p76. "
        "The insulator core is the base part, and the positive sheet-type socket part is the assembly part."
    )
    d.add_paragraph("High-pressure air blow.")
    d.save(tmp_path / "cm1.docx")
    doc, _ = read_document(tmp_path / "cm1.docx")
    [cm1] = doc.products
    assert doc.reader == "docx" and (cm1.id, cm1.kind, cm1.location) == ("cm1", "connector", "paragraph 2")
    assert [s.operation for s in cm1.steps] == ["Install socket part", "High-pressure air blow"]
    assert [(u.part_number, u.role) for u in cm1.steps[0].parts] == [("p44", "assembly"), ("p76", "base")]
    assert cm1.steps[0].location == "paragraph 4"

    d = docx.Document()
    d.add_heading("Check valve cn1", 1)
    d.add_paragraph("Install O-ring: push O-ring p175 into the plug groove. Tool: O-ring tool. Part: 1 O-ring p175.", style="List Number")
    d.add_paragraph("Install valve core: insert the core. Tool: general tool. Time: 31 s. After: 1.", style="List Number")
    d.add_paragraph("Test: leak test. Time: 9 s. After: 7.", style="List Number")
    d.save(tmp_path / "cn1.docx")
    with pytest.raises(InputError, match="step 7, which does not exist") as err:
        read_document(tmp_path / "cn1.docx")
    assert err.value.where.endswith("cn1.docx:paragraph 4")


def test_pdf_table_over_two_pages_and_prose_text_with_wrapped_lines(tmp_path):
    split = read_document(write_pdf(tmp_path / "two.pdf", pages_break_after=2))[0].products[0]
    assert [s.op_code for s in split.steps] == ["op 10", "op 20", "op 30", "op 40", "op 50"]
    assert split.steps[2].location == "page 2 table 1 row 1" and split.steps[4].predecessors == [3, 4]
    assert graph_without_provenance(tmp_path / "two.pdf") == graph_without_provenance(write_md(tmp_path / "two.md"))

    from fpdf import FPDF

    prose_text = [
        "Install socket part: single positive sheet-type socket part p44 sequentially into insulator core p76. The insulator "
        "core is the base part, and the positive sheet-type socket part is the assembly part.",
        "Install insulator: rectangular insulator p55 onto previous step assembly. The previous step assembly is the base part.",
        "Install screws: place 6 assemblies into screw bottoming tooling p65, tighten each M4 composite slot screw p17 using "
        "an electric screwdriver. The screw bottoming tooling is the base part.",
        "High-pressure air blow.",
    ]
    pdf = FPDF()
    pdf.add_page()
    pdf.set_font("Helvetica", size=11)
    pdf.multi_cell(0, 6, "Assembly process for connector cm1", new_x="LMARGIN", new_y="NEXT")
    for t in prose_text:
        pdf.multi_cell(0, 6, t, new_x="LMARGIN", new_y="NEXT")
    pdf.output(str(tmp_path / "cm1.pdf"))
    txt = write(tmp_path / "cm1.txt", "Assembly process for connector cm1\n" + "\n".join(prose_text) + "\n")
    from_pdf, from_txt = read_document(tmp_path / "cm1.pdf")[0].products[0], read_document(txt)[0].products[0]
    assert len(from_pdf.steps) == 4 and from_pdf.steps[2].tools == ["electric screwdriver"]
    assert [s.to_dict() | {"line": 0, "location": 0} for s in from_pdf.steps] == [
        s.to_dict() | {"line": 0, "location": 0} for s in from_txt.steps
    ]
    assert graph_without_provenance(tmp_path / "cm1.pdf") == graph_without_provenance(txt)


def _scanned_pdf(path: Path) -> Path:
    """A one-page PDF whose only content is an image (what a scanner makes): no text layer."""
    pixels = zlib.compress(bytes([255, 0, 0] * 4))
    objects = [
        b"<< /Type /Catalog /Pages 2 0 R >>",
        b"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
        b"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 200 200] /Resources << /XObject << /Im1 5 0 R >> >> /Contents 4 0 R >>",
    ]
    content = b"q 200 0 0 200 0 0 cm /Im1 Do Q"
    objects.append(b"<< /Length %d >>\nstream\n" % len(content) + content + b"\nendstream")
    objects.append(b"<< /Type /XObject /Subtype /Image /Width 2 /Height 2 /ColorSpace /DeviceRGB /BitsPerComponent 8 "
                   b"/Filter /FlateDecode /Length %d >>\nstream\n" % len(pixels) + pixels + b"\nendstream")
    out = bytearray(b"%PDF-1.4\n")
    offsets = []
    for n, body in enumerate(objects, start=1):
        offsets.append(len(out))
        out += b"%d 0 obj\n" % n + body + b"\nendobj\n"
    xref = len(out)
    out += b"xref\n0 %d\n0000000000 65535 f \n" % (len(objects) + 1)
    out += b"".join(b"%010d 00000 n \n" % o for o in offsets)
    out += b"trailer\n<< /Size %d /Root 1 0 R >>\nstartxref\n%d\n%%%%EOF\n" % (len(objects) + 1, xref)
    path.write_bytes(bytes(out))
    return path


def test_broken_empty_and_hostile_office_files_give_one_clear_error(tmp_path):
    cases = {
        "scan.pdf": (_scanned_pdf(tmp_path / "scan.pdf"), r"no text layer \(only 1 image: a scanned document\?\)"),
        "empty.xlsx": (write(tmp_path / "empty.xlsx", ""), "empty"),
        "junk.xlsx": (write(tmp_path / "junk.xlsx", "this is no workbook"), "not an .xlsx workbook"),
        "junk.docx": (write(tmp_path / "junk.docx", "PK\x03\x04 nothing"), "not a .docx document"),
        "junk.pdf": (write(tmp_path / "junk.pdf", "hello"), "not a PDF file"),
        "cut.pdf": (tmp_path / "cut.pdf", "cannot read the PDF|no text layer|cannot find"),
        "old.xls": (write(tmp_path / "old.xls", "x"), "old binary Excel workbook"),
        "notes.xlsx": (tmp_path / "notes.xlsx", "no sheet holds a step table"),
        "letter.docx": (tmp_path / "letter.docx", "cannot find a step table or a process"),
    }
    full = write_pdf(tmp_path / "full.pdf").read_bytes()
    (tmp_path / "cut.pdf").write_bytes(full[: len(full) // 3])
    import docx
    import openpyxl

    wb = openpyxl.Workbook()
    wb.active["A1"] = "Minutes of the meeting"
    wb.save(tmp_path / "notes.xlsx")
    d = docx.Document()
    d.add_paragraph("Dear supplier, thank you for the parts.")
    d.save(tmp_path / "letter.docx")
    for name, (path, message) in cases.items():
        with pytest.raises(InputError, match=message) as err:
            read_document(path)
        assert err.value.where and err.value.where.startswith(str(path)), (name, err.value.where)
    # Through the CLI: exit 2, one line, no traceback; the store keeps nothing of them.
    kb = tmp_path / "kb"
    res = cli("kb", "ingest", str(tmp_path / "scan.pdf"), str(tmp_path / "junk.xlsx"), "--kb", str(kb))
    assert res.returncode == 2 and "Traceback" not in res.stderr and "no text layer" in res.stdout + res.stderr
    assert cli("kb", "stats", "--kb", str(kb), "--json").stdout.count('"products": 0') == 1


def test_office_files_in_a_folder_and_through_the_cli(tmp_path):
    folder = tmp_path / "docs"
    folder.mkdir()
    write_xlsx(folder / "routing.xlsx")
    write_docx(folder / "cn.docx")  # the same product bv40: validate reports it, ingest keeps both
    res = cli("kb", "ingest", str(folder), "--kb", str(tmp_path / "kb"), "--json")
    assert res.returncode == 0, res.stderr
    assert '"reader": "xlsx"' in res.stdout and '"reader": "docx"' in res.stdout
    again = cli("kb", "ingest", str(folder), "--kb", str(tmp_path / "kb"), "--json")
    assert again.stdout.count('"unchanged"') == 2
    shown = cli("kb", "validate", "--kb", str(tmp_path / "kb"), "--json")
    assert shown.returncode == 1 and "product-twice" in shown.stdout


@pytest.mark.parametrize("ext", ["xlsx", "docx", "pdf"])
def test_mutated_office_files_read_or_fail_as_input_errors(tmp_path, ext):
    """Bytes flipped, cut out or cut off: the reader answers, or names the file in one input error."""
    import random

    base = WRITERS[ext](tmp_path / f"base.{ext}").read_bytes()
    rng = random.Random(12)
    outcomes = set()
    for case in range(25):
        data = bytearray(base)
        if case % 3 == 0:
            for _ in range(rng.randint(1, 20)):
                data[rng.randrange(len(data))] = rng.randrange(256)
        elif case % 3 == 1:
            at = rng.randrange(len(data))
            del data[at:at + rng.randint(1, 2000)]
        else:
            data = data[: rng.randrange(len(data))]
        path = tmp_path / f"m{case}.{ext}"
        path.write_bytes(bytes(data))
        try:
            doc, _ = read_document(path)
            outcomes.add("read")
        except InputError as exc:
            assert exc.where and exc.where.startswith(str(path)), exc
            outcomes.add("refused")
    assert "refused" in outcomes


@pytest.mark.parametrize("name", ["data_valve.txt", "data_connector.txt"])
def test_the_papers_documents_as_pdf_and_docx_read_as_their_text(tmp_path, paper_dir, name):
    """The paper's 38 products typeset (wrapped lines, page breaks) or put in Word read exactly as the text does."""
    import docx
    from fpdf import FPDF

    text = (paper_dir / "QA" / name).read_text(encoding="utf-8")
    text = text.encode("latin-1", "replace").decode("latin-1")  # the PDF core fonts are Latin-1
    pdf = FPDF()
    pdf.add_page()
    pdf.set_font("Helvetica", size=11)
    word = docx.Document()
    for line in text.splitlines():
        if line.strip():
            pdf.multi_cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
            word.add_paragraph(line)
        else:
            pdf.ln(4)
    pdf.output(str(tmp_path / "doc.pdf"))
    word.save(tmp_path / "doc.docx")
    reference = graph_without_provenance(write(tmp_path / "doc.txt", text))
    assert graph_without_provenance(tmp_path / "doc.pdf") == reference
    assert graph_without_provenance(tmp_path / "doc.docx") == reference


def test_free_form_word_memo_goes_to_the_llm_extractor_as_text(tmp_path, scripted_llm):
    import json

    import docx

    d = docx.Document()
    d.add_paragraph("Shift memo, line 3, housing hx1.")
    d.add_paragraph("First the operator fits O-ring p501 into housing p500 (20 s) with the O-ring tool.")
    d.save(tmp_path / "memo.docx")
    scripted_llm.push(json={"products": [{"id": "hx1", "kind": "housing", "steps": [
        {"operation": "Fit O-ring", "duration": 20, "tools": ["O-ring tool"],
         "parts": [{"name": "O-ring", "part_number": "p501"}, {"name": "housing", "part_number": "p500", "role": "base"}]}]}]})
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(tmp_path / "memo.docx"), "--extractor", "llm", "--kb", kb, "--json", env=scripted_llm.env)
    assert res.returncode == 0, res.stdout + res.stderr
    assert '"reader": "llm"' in res.stdout
    sent = json.dumps(scripted_llm.chat_requests[0])
    assert "fits O-ring p501 into housing p500" in sent
