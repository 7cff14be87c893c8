"""Text layouts (numbered, prose) inside office and PDF documents: lines with locations.

Word paragraphs and PDF text lines become one text line each; the numbered or prose reader
(whichever fits better) reads them, and every line number it reports (in a step, a product
an error or a note) is turned back into the place in the document ('paragraph 12', 'page 2 line 7').
"""

from __future__ import annotations

import importlib
import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product


def read_lines(lines: list[tuple[str, str]], source: str, what: str) -> list[Product]:
    """`lines`: (text, location) in document order; `what` names the document kind for errors ('Word document')."""
    text = "\n".join(t.replace("\n", " ") for t, _ in lines)
    if not text.strip():
        raise InputError(f"the {what} has no text", source)
    locations = [loc for _, loc in lines]
    modules = {name: importlib.import_module(f"assemplanner.knowledge.readers.{name}") for name in ("numbered", "prose")}
    scores = {name: m.detect(text) for name, m in modules.items()}
    best = max(scores, key=lambda k: scores[k])
    if scores[best] <= 0:
        first = next((loc for t, loc in lines if t.strip()), locations[0] if locations else "")
        raise InputError(
            f"cannot find a step table or a process in the text of this {what} (no product heading, numbered steps or "
            "step table); name the product in a heading, e.g. 'Assembly process for ball valve bv40', above its steps",
            f"{source}:{first}" if first else source,
        )
    def at(lineno: int) -> str:  # a line as a note names it: the place in the document ('paragraph 2'), not a line
        return _at(lineno, locations) or f"line {lineno}"

    try:
        products = modules[best].read(text, source, at)
    except InputError as exc:
        raise InputError(exc.message, _relocate(exc.where, source, locations)) from None
    for product in products:
        product.location, product.line = _at(product.line, locations), None
        for step in product.steps:
            step.location, step.line = _at(step.line, locations), None
    return products


def _at(line, locations: list[str]):
    if line and 1 <= line <= len(locations):
        return locations[line - 1]
    return None


def _relocate(where, source: str, locations: list[str]):
    if where and where.startswith(source + ":"):
        m = re.fullmatch(r"(\d+)", where[len(source) + 1:])
        if m and _at(int(m.group(1)), locations):
            return f"{source}:{_at(int(m.group(1)), locations)}"
    return where
