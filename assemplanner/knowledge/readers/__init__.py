"""Readers: process documents in the layouts factories keep, to the document model.

| format     | layout                                                     | module         |
|------------|------------------------------------------------------------|----------------|
| numbered   | 'N. Operation: description. Tool: X. Part: 1 name id'       | numbered.py    |
| prose      | unnumbered 'Operation: description.' lines, roles in prose | prose.py       |
| markdown   | Markdown work instructions, steps in a table               | markdown.py    |
| table      | CSV/TSV routing sheets, one row per step                   | table.py       |
| xlsx       | Excel workbooks: every sheet with a step table             | workbook.py    |
| docx       | Word documents: headings and tables, or paragraphs          | word.py        |
| pdf        | text PDFs: their tables, or their text                     | pdf.py         |
| json, yaml | the document model itself (model.DOCUMENT_SCHEMA)          | structured.py  |
| rdf        | Turtle, N-Triples, N-Quads, TriG, JSON-LD, RDF/XML as is   | ingest.py      |
| llm        | free-form text, extracted by a model (`--extractor llm`)   | llm_extractor  |

`detect_format` picks one from the file suffix and the content; `--format` overrides it.
Office and PDF files are read from their bytes (`read_binary`), the others as text. All
readers are offline and deterministic; the office libraries are imported only when needed.
"""

from __future__ import annotations

import importlib
from pathlib import PurePath
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product

RDF_SUFFIXES = {
    ".ttl": "TURTLE",
    ".turtle": "TURTLE",
    ".nt": "N_TRIPLES",
    ".nq": "N_QUADS",
    ".trig": "TRIG",
    ".jsonld": "JSON_LD",
    ".rdf": "RDF_XML",
    ".owl": "RDF_XML",
}
TEXT_SUFFIXES = {".txt", ".text", ".md", ".markdown", ".csv", ".tsv", ".json", ".yaml", ".yml", ""}
BINARY_SUFFIXES = {".xlsx": "xlsx", ".xlsm": "xlsx", ".docx": "docx", ".pdf": "pdf"}
# Given by name, these get a clear answer; a folder walk leaves them alone.
LEGACY_SUFFIXES = {
    ".xls": "an old binary Excel workbook (.xls): save it as .xlsx",
    ".doc": "an old binary Word document (.doc): save it as .docx",
    ".ods": "an OpenDocument spreadsheet: save it as .xlsx",
    ".odt": "an OpenDocument text: save it as .docx",
}
SUFFIXES = set(RDF_SUFFIXES) | TEXT_SUFFIXES - {""} | set(BINARY_SUFFIXES)

TEXT_FORMATS = ("numbered", "prose", "markdown", "table")
BINARY_FORMATS = ("xlsx", "docx", "pdf")
_BINARY_MODULES = {"xlsx": "workbook", "docx": "word", "pdf": "pdf"}
FORMATS = ("auto", *TEXT_FORMATS, *BINARY_FORMATS, "json", "yaml", "rdf")


def _module(name: str):
    return importlib.import_module(f"assemplanner.knowledge.readers.{name}")


def detect_format(text: Optional[str], source: str) -> str:
    suffix = PurePath(source).suffix.lower()
    if suffix in RDF_SUFFIXES:
        return "rdf"
    if suffix == ".json":
        return "json"
    if suffix in (".yaml", ".yml"):
        return "yaml"
    if text is None:
        return "rdf"
    if suffix in (".csv", ".tsv"):
        return "table"
    scores = {}
    for name in TEXT_FORMATS:
        try:
            scores[name] = _module(name).detect(text)
        except ModuleNotFoundError:
            continue
    if suffix in (".md", ".markdown") and scores.get("markdown", 0) > 0:
        return "markdown"
    best = max(scores, key=lambda k: scores[k]) if scores else None
    if best is None or scores[best] <= 0:
        raise InputError(
            "cannot tell the document's layout (no product heading, step list or step table found); "
            f"use --format {'|'.join(FORMATS[1:])}",
            f"{source}:1",
        )
    return best


def read_products(text: str, source: str, fmt: str) -> list[Product]:
    """Products of a text document in a known format (not rdf)."""
    if fmt == "json":
        return _module("structured").read_json(text, source)
    if fmt == "yaml":
        return _module("structured").read_yaml(text, source)
    if fmt not in TEXT_FORMATS:
        raise InputError(f"unknown format {fmt!r} (expected one of {', '.join(FORMATS)})", "--format")
    if not text.strip():
        raise InputError("the document is empty", f"{source}:1")
    return _module(fmt).read(text, source)


def binary_format(source: str, fmt: str = "auto") -> Optional[str]:
    """'xlsx', 'docx' or 'pdf' when the document is read from its bytes; None for text and RDF documents."""
    if fmt in BINARY_FORMATS:
        return fmt
    if fmt != "auto":
        return None
    suffix = PurePath(source).suffix.lower()
    if suffix in LEGACY_SUFFIXES:
        raise InputError(f"cannot read {LEGACY_SUFFIXES[suffix]}", source)
    return BINARY_SUFFIXES.get(suffix)


def read_binary(data: bytes, source: str, fmt: str, extractor: str = "rules", client=None) -> tuple[str, list[Product]]:
    """(reader, products) of an office or PDF document; with extractor 'llm' its text goes to the model."""
    module = _module(_BINARY_MODULES[fmt])
    if not data.strip():
        raise InputError("the document is empty", source)
    if extractor == "llm":
        from assemplanner.knowledge.readers.llm_extractor import extract

        if client is None:
            raise InputError("--extractor llm needs a model (--model or $ASSEMPLANNER_MODEL)", "--extractor")
        return "llm", extract(module.text(data, source), source, client)
    if extractor != "rules":
        raise InputError(f"unknown extractor {extractor!r} (expected rules or llm)", "--extractor")
    return fmt, module.read(data, source)
