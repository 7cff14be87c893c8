"""A small SVG writer: escaped text, rounded coordinates, and text boxes that are estimated, not measured.

Charts decide whether a label fits (and the tests check that no two labels overlap) with
one estimate of a label's width: `CHAR_WIDTH` x font size per character, generous for the
sans-serif fonts a browser picks (DejaVu Sans digits are 0.64 em, most letters narrower).
Text is never rotated or transformed, so a text element's box follows from its x, y,
font size and anchor alone.
"""

from __future__ import annotations

import html
from typing import Iterable, Optional

CHAR_WIDTH = 0.64  # em per character, an upper estimate for the page's sans-serif font
ASCENT = 0.8  # em above the baseline
DESCENT = 0.25  # em below it


def esc(value: object) -> str:
    return html.escape("" if value is None else str(value), quote=True)


def num(value: float) -> str:
    """A coordinate: at most one decimal, no trailing zeros (keeps a 300-step page small)."""
    text = f"{value:.1f}"
    return text[:-2] if text.endswith(".0") else text


def text_width(text: str, size: float) -> float:
    return len(text) * size * CHAR_WIDTH


def text_box(x: float, y: float, text: str, size: float, anchor: str = "start") -> tuple[float, float, float, float]:
    """(left, top, right, bottom) of a text element as the charts and the tests estimate it."""
    w = text_width(text, size)
    left = x - w / 2 if anchor == "middle" else x - w if anchor == "end" else x
    return (left, y - ASCENT * size, left + w, y + DESCENT * size)


class Svg:
    """Collects elements; `render()` wraps them in an <svg> with a title and description."""

    def __init__(self, width: float, height: float, title: str, desc: str = "", cls: str = "chart", ident: str = ""):
        self.width = width
        self.height = height
        self.title = title
        self.desc = desc
        self.cls = cls
        self.ident = ident
        self.parts: list[str] = []

    def add(self, markup: str) -> None:
        self.parts.append(markup)

    def rect(self, x: float, y: float, w: float, h: float, cls: str = "", title: Optional[str] = None, extra: str = "") -> None:
        attrs = f'x="{num(x)}" y="{num(y)}" width="{num(max(w, 0))}" height="{num(max(h, 0))}"'
        if cls:
            attrs += f' class="{cls}"'
        if extra:
            attrs += " " + extra
        if title:
            self.parts.append(f"<rect {attrs}><title>{esc(title)}</title></rect>")
        else:
            self.parts.append(f"<rect {attrs}/>")

    def line(self, x1: float, y1: float, x2: float, y2: float, cls: str = "", extra: str = "") -> None:
        c = f' class="{cls}"' if cls else ""
        e = f" {extra}" if extra else ""
        self.parts.append(f'<line x1="{num(x1)}" y1="{num(y1)}" x2="{num(x2)}" y2="{num(y2)}"{c}{e}/>')

    def circle(self, x: float, y: float, r: float, cls: str = "", title: Optional[str] = None) -> None:
        c = f' class="{cls}"' if cls else ""
        body = f"<title>{esc(title)}</title>" if title else ""
        self.parts.append(f'<circle cx="{num(x)}" cy="{num(y)}" r="{num(r)}"{c}>{body}</circle>')

    def path(self, points: Iterable[tuple[float, float]], cls: str = "", title: Optional[str] = None, extra: str = "") -> None:
        pts = list(points)
        d = "M" + " L".join(f"{num(x)} {num(y)}" for x, y in pts)
        c = f' class="{cls}"' if cls else ""
        e = f" {extra}" if extra else ""
        body = f"<title>{esc(title)}</title>" if title else ""
        self.parts.append(f'<path d="{d}"{c}{e}>{body}</path>')

    def text(self, x: float, y: float, text: str, size: float = 12, anchor: str = "start", cls: str = "",
             weight: str = "") -> None:
        attrs = f'x="{num(x)}" y="{num(y)}" font-size="{num(size)}"'
        if anchor != "start":
            attrs += f' text-anchor="{anchor}"'
        if cls:
            attrs += f' class="{cls}"'
        if weight:
            attrs += f' font-weight="{weight}"'
        self.parts.append(f"<text {attrs}>{esc(text)}</text>")

    def render(self) -> str:
        ident = self.ident or "svg"
        desc = f'<desc id="{ident}-desc">{esc(self.desc)}</desc>' if self.desc else ""
        labelled = f"{ident}-title {ident}-desc" if self.desc else f"{ident}-title"
        return (f'<svg xmlns="http://www.w3.org/2000/svg" class="{self.cls}" id="{ident}" role="img" '
                f'aria-labelledby="{labelled}" width="{num(self.width)}" height="{num(self.height)}" '
                f'viewBox="0 0 {num(self.width)} {num(self.height)}">'
                f'<title id="{ident}-title">{esc(self.title)}</title>{desc}' + "".join(self.parts) + "</svg>")


def nice_ticks(top: float, count: int = 5) -> list[float]:
    """Round tick values from 0 to at least `top` (1, 2 or 5 times a power of ten apart)."""
    import math

    if top <= 0:
        return [0.0, 1.0]
    raw = top / count
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    n = math.ceil(top / step - 1e-9)
    return [round(k * step, 10) for k in range(n + 1)]


def fmt(value: object, unit: str = "") -> str:
    """A number as a person reads it: 240, 94.6, no trailing .0."""
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        if isinstance(value, int) or float(value).is_integer():
            text = str(int(value))
        elif abs(value) >= 100:
            text = f"{value:.1f}"
        else:
            text = f"{value:.4g}"  # 39.99, 0.005, 0.0012: tolerances keep their digits
        return f"{text} {unit}".strip()
    return str(value)
