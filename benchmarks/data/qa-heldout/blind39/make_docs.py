"""Write the blind39 Word document into docs/ (needs python-docx).

The Markdown, CSV and prose documents are plain text and kept as they are; this script writes the
LC fibre connector work instruction (FCL7) as a .docx with one step table.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"


def instruction() -> None:
    from docx import Document

    doc = Document()
    doc.add_heading("LC fibre connector FCL7 (rev. A)", level=1)
    doc.add_paragraph("Work instruction WI-207. Single-mode LC termination. Dispose of fibre offcuts in the shard bin.")
    rows = [
        ("1", "Strip fibre", "Strip the jacket and the buffer of the fibre pigtail", "fibre stripper",
         "1 fibre pigtail p4510 (base)", "30 s", ""),
        ("2", "Thread boot and crimp sleeve", "Slide the strain relief boot and the crimp sleeve over the fibre", "",
         "1 strain relief boot p4540; 1 crimp sleeve p4541", "15 s", "1"),
        ("3", "Fill ferrule with adhesive", "Fill the ferrule assembly with UV adhesive from the back", "dispensing syringe",
         "1 ferrule assembly p4542; 1 UV adhesive p4543", "25 s", ""),
        ("4", "Insert fibre into ferrule", "Push the stripped fibre through the ferrule until it protrudes", "tweezers",
         "", "20 s", "2, 3"),
        ("5", "Cure adhesive", "Cure the adhesive in the ferrule", "UV curing lamp", "", "60 s", "4"),
        ("6", "Crimp sleeve", "Crimp the sleeve onto the connector body", "crimp tool",
         "1 connector body p4544", "20 s", "5"),
        ("7", "Cleave and polish end face", "Cleave the protruding fibre and polish the ferrule end face", "polishing machine",
         "", "90 s", "5"),
        ("8", "Snap on housing", "Snap the LC housing on and push the boot over the crimp", "",
         "1 LC housing p4546", "15 s", "6, 7"),
        ("9", "End-face inspection", "Inspect the end face for scratches and pits", "fibre microscope", "", "45 s", "8"),
    ]
    header = ["Step", "Operation", "Description", "Tools", "Parts", "Duration", "After"]
    table = doc.add_table(rows=1, cols=len(header))
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, header):
        cell.text = text
    for r in rows:
        cells = table.add_row().cells
        for cell, text in zip(cells, r):
            cell.text = text
    doc.add_paragraph("Released by process engineering, line 5.")
    doc.save(DOCS / "WI-207_fcl7.docx")


if __name__ == "__main__":
    instruction()
