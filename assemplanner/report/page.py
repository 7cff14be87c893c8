"""The page: one self-contained HTML document (inline CSS, SVG, a few lines of script).

Sections follow the paper's web interface (Fig. 6: product information, line-balancing
result, scene graph) plus the task list and, when given, the robot programs and the replay:
Summary, Missing resources (a blocked plan), Product (steps table, precedence graph),
Line balance (metrics, loads, stations, Gantt chart), Subtasks (filter by station), Scene
(top view with the plan's paths), Robot programs, Replay, Notes, Sources (the document
lines each step came from, so a step's source link works offline).

Accessibility basics: real headings and tables with header cells, charts with a title and a
description and their data in a table beside them, text in SVGs as text, status words
(complete, blocked, pass, fail, missing) written out and not carried by colour alone, the
station filter a labelled native <select>. Nothing on the page is fetched: images are data
URIs and links are in-page anchors or file: links to the source documents.
"""

from __future__ import annotations

import base64
import html
import json
import re
from pathlib import Path
from typing import Any, Optional, Sequence

from assemplanner.report.charts import balance_svg, gantt_svg, precedence_svg, scene_svg, station_class, tool_loads
from assemplanner.report.svg import esc, fmt

IMAGE_BUDGET = 1_200_000  # bytes of base64 for replay frames and GIF, to keep a page mailable
ROW_BUDGET = 3000  # program / replay instruction rows shown in full; the rest are counted

CSS = """
:root{--fg:#1b1b1b;--muted:#555;--bg:#fff;--line:#d0d0d0;--head:#f2f2f2;--bad:#b00020;--good:#1b6e20}
*{box-sizing:border-box}
.skip{position:absolute;left:-9999px}.skip:focus{left:8px;top:8px;background:#fff;padding:.3em}
body{margin:0;color:var(--fg);background:var(--bg);font:14px/1.45 "DejaVu Sans",system-ui,-apple-system,"Segoe UI",Roboto,Arial,sans-serif}
header,main,footer{max-width:1240px;margin:0 auto;padding:0 18px}
header{padding-top:14px;border-bottom:1px solid var(--line)}
h1{font-size:1.55em;margin:.3em 0}
h2{font-size:1.3em;margin:1.6em 0 .5em;border-bottom:2px solid var(--fg);padding-bottom:.15em}
h3{font-size:1.08em;margin:1.2em 0 .4em}
a{color:#0b4f9c}
a:focus,select:focus{outline:3px solid #f0a000;outline-offset:1px}
nav ul{list-style:none;padding:0;margin:.6em 0;display:flex;flex-wrap:wrap;gap:.3em 1.2em}
.summary{display:grid;grid-template-columns:max-content 1fr;gap:.15em 1em;margin:.6em 0}
.summary dt{font-weight:bold}.summary dd{margin:0}
.status{display:inline-block;padding:.1em .6em;border:2px solid;border-radius:3px;font-weight:bold}
.status.ok{color:var(--good)}.status.bad{color:var(--bad)}
.bad{color:var(--bad);font-weight:bold}.good{color:var(--good);font-weight:bold}
.muted{color:var(--muted);fill:var(--muted)}
table{border-collapse:collapse;font-size:13px;margin:.4em 0}
th,td{border:1px solid var(--line);padding:3px 7px;text-align:left;vertical-align:top}
thead th{background:var(--head);position:sticky;top:0;z-index:1}
td.n,th.n{text-align:right;font-variant-numeric:tabular-nums}
tr.flagged td{background:#fdecee}
tr.flagged td:first-child{border-left:4px solid var(--bad)}
.scroll{overflow:auto;max-height:72vh;border:1px solid var(--line);margin:.4em 0}
.wide{overflow-x:auto}
figure{margin:.8em 0}
figcaption{color:var(--muted);font-size:.92em;margin:.3em 0}
.metrics{display:flex;flex-wrap:wrap;gap:.6em;margin:.5em 0;padding:0;list-style:none}
.metrics li{border:1px solid var(--line);border-radius:4px;padding:.35em .8em;min-width:9em}
.metrics b{display:block;font-size:1.35em}
.legend{display:flex;flex-wrap:wrap;gap:.3em 1.2em;font-size:.92em;color:var(--muted);padding:0;list-style:none}
.key{display:inline-block;width:1.6em;height:.8em;border:1px solid #333;vertical-align:middle;margin-right:.3em}
.filter{margin:.5em 0}
select{font:inherit;padding:.15em .3em}
pre.src{margin:0;font-size:12px;white-space:pre;overflow-x:auto;border:1px solid var(--line);padding:.3em}
pre.src span{display:block}
pre.src span:target,tr:target td{background:#fff3b0}
details{margin:.4em 0}
img.frame{max-width:100%;border:1px solid var(--line)}
.frames{display:grid;grid-template-columns:repeat(auto-fill,minmax(260px,1fr));gap:.8em}
svg{display:block}
svg text{fill:var(--fg);font-family:inherit}
svg .grid{stroke:#e3e3e3}svg .axis{stroke:#333}
svg .ref{stroke-width:2}svg .ref.ct{stroke:#1b1b1b;stroke-dasharray:7 4}
svg .ref.lb{stroke:#0b4f9c;stroke-dasharray:2 3}svg .ref.limit{stroke:#7a4b00;stroke-dasharray:10 3 2 3}
svg .bar,svg .task,svg .node{stroke:#333;stroke-width:1}
svg .node.flagged{stroke:var(--bad);stroke-width:3;stroke-dasharray:5 2}
svg .edge{fill:none;stroke:#7d7d7d;stroke-width:1.2}
svg .arrowhead{fill:#555}
svg .toolchange{fill:#1b1b1b}
svg .room{fill:#f7f7f2;stroke:#8a8a80}
svg .shelf{fill:#d9c7a5;stroke:#6b5a3a}
svg .slot{fill:#6b5a3a}svg .slot.flagged{fill:var(--bad)}
svg .ws{fill:#e6e6e6;stroke:#444}svg .ws.unused{fill:#fafafa;stroke:#aaa;stroke-dasharray:4 3}
svg .fixture{fill:#555}svg .tray{fill:#fff;stroke:#444}svg .rack{fill:#999;stroke:#444}
svg .robot{fill:#fff;stroke:#1b1b1b;stroke-width:1.5}
svg .route{fill:none;stroke-width:1.6;opacity:.75}svg .route.tool{stroke-dasharray:6 3}
svg .transfer{fill:none;stroke:#1b1b1b;stroke-width:2}
svg .missing-box{fill:#fdecee;stroke:var(--bad);stroke-width:1.5}
svg .ws-flag{fill:none;stroke:var(--bad);stroke-width:3;stroke-dasharray:6 3}
svg text.bad{fill:var(--bad)}
.c0{fill:#eee}
.c1{fill:#f6cf7f}.c2{fill:#a6d5f2}.c3{fill:#8fd5bf}.c4{fill:#f2ea8c}.c5{fill:#93bde0}.c6{fill:#e7b6d3}.c7{fill:#d2d2d2}
svg .route.c1{stroke:#b07a00}svg .route.c2{stroke:#2a87c0}svg .route.c3{stroke:#00785a}svg .route.c4{stroke:#8e8400}
svg .route.c5{stroke:#0a5a94}svg .route.c6{stroke:#a24f86}svg .route.c7{stroke:#555}
span.c1,span.c2,span.c3,span.c4,span.c5,span.c6,span.c7{background:currentColor}
.key.c1{background:#f6cf7f}.key.c2{background:#a6d5f2}.key.c3{background:#8fd5bf}.key.c4{background:#f2ea8c}
.key.c5{background:#93bde0}.key.c6{background:#e7b6d3}.key.c7{background:#d2d2d2}
@media print{.scroll{max-height:none;overflow:visible}thead th{position:static}}
"""

SCRIPT = """
(function(){
  var select=document.getElementById('station-filter');
  if(!select){return;}
  var rows=document.querySelectorAll('#subtask-table tbody tr');
  var count=document.getElementById('subtask-count');
  select.addEventListener('change',function(){
    var v=select.value, shown=0;
    for(var i=0;i<rows.length;i++){
      var on=(v==='all'||rows[i].getAttribute('data-station')===v);
      rows[i].hidden=!on; if(on){shown++;}
    }
    count.textContent=shown+' of '+rows.length+' subtasks shown';
  });
})();
"""


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower() or "x"


def source_anchor(doc: str, line: Any) -> str:
    return f"src-{slug(doc)}-{line}"


def _cell(value: Any) -> str:
    return esc(fmt(value)) if value is not None and value != "" else "–"


def _pos(p: Any) -> str:
    if isinstance(p, (list, tuple)) and all(isinstance(v, (int, float)) for v in p):
        return "(" + ", ".join(f"{v:.2f}" for v in p) + ")"
    return ""


def _where(place: Any) -> str:
    if not isinstance(place, dict):
        return "–"
    if "slot" in place or "shelf" in place:
        text = " / ".join(str(place[k]) for k in ("room", "shelf", "slot") if place.get(k))
    else:
        text = f"WS {place.get('station', '?')}" + (f" {str(place['target']).replace('_', ' ')}" if place.get("target") else "")
    return f"{esc(text)} <span class=\"muted\">{esc(_pos(place.get('position')))}</span>"


class Page:
    def __init__(self) -> None:
        self.parts: list[str] = []
        self.toc: list[tuple[str, str]] = []

    def section(self, ident: str, title: str) -> None:
        if self.toc:
            self.parts.append("</section>")
        self.toc.append((ident, title))
        self.parts.append(f'<section id="{ident}" aria-labelledby="{ident}-h"><h2 id="{ident}-h">{esc(title)}</h2>')

    def add(self, markup: str) -> None:
        self.parts.append(markup)

    def close(self) -> str:
        if self.toc:
            self.parts.append("</section>")
        return "".join(self.parts)


def table(caption: str, head: Sequence[str], rows: Sequence[str], ident: str = "", numeric: Sequence[int] = (),
          scroll: bool = False) -> str:
    num_cls = ' class="n"'
    ths = "".join(f'<th scope="col"{num_cls if i in numeric else ""}>{esc(h)}</th>' for i, h in enumerate(head))
    idattr = f' id="{ident}"' if ident else ""
    out = f"<table{idattr}><caption>{esc(caption)}</caption><thead><tr>{ths}</tr></thead><tbody>{''.join(rows)}</tbody></table>"
    return f'<div class="scroll">{out}</div>' if scroll else out


def tr(cells: Sequence[str], numeric: Sequence[int] = (), attrs: str = "", header_first: bool = False) -> str:
    out = []
    for i, c in enumerate(cells):
        tag = "th" if header_first and i == 0 else "td"
        scope = ' scope="row"' if tag == "th" else ""
        cls = ' class="n"' if i in numeric else ""
        out.append(f"<{tag}{scope}{cls}>{c}</{tag}>")
    return f"<tr{(' ' + attrs) if attrs else ''}>{''.join(out)}</tr>"


def _metric(plan: dict[str, Any], *keys: str) -> Any:
    m = plan.get("metrics") or {}
    for k in keys:
        if isinstance(m, dict) and m.get(k) is not None:
            return m[k]
    return None


def _percent(v: Any) -> str:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return f"{v * 100:.1f} %" if v <= 1.0 else f"{v:.1f} %"
    return "–"


def _image(path: Path, budget: list[int]) -> tuple[Optional[str], str]:
    """(data URI or None, why not) for an image file, within the page's image budget."""
    mime = {".png": "image/png", ".gif": "image/gif", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}.get(path.suffix.lower())
    if mime is None:
        return None, "not an image the page embeds (PNG, GIF, JPEG)"
    try:
        data = path.read_bytes()
    except OSError:
        return None, "file not found"
    encoded = base64.b64encode(data).decode("ascii")
    if len(encoded) > budget[0]:
        return None, f"not embedded: {len(data) // 1024} KB would pass the page's image budget"
    budget[0] -= len(encoded)
    return f"data:{mime};base64,{encoded}", ""


def render(plan: dict[str, Any], *, plan_name: str = "plan.json", scene: Optional[dict[str, Any]] = None,
           scene_note: str = "", sources: Optional[dict[str, dict[str, Any]]] = None,
           links: Optional[dict[int, tuple[str, int]]] = None,
           program: Optional[dict[str, Any]] = None, replay: Optional[dict[str, Any]] = None,
           version: str = "") -> str:
    """The report page for `plan` (a checked plan dict) as one HTML string."""
    sources = sources or {}
    links = links or {}
    steps: list[dict[str, Any]] = list(plan.get("steps") or [])
    by_index = {s["index"]: s for s in steps}
    stations: list[dict[str, Any]] = [st for st in plan.get("stations") or [] if isinstance(st, dict)]
    subtasks: list[dict[str, Any]] = list(plan.get("subtasks") or [])
    missing: list[dict[str, Any]] = [m for m in plan.get("missing") or [] if isinstance(m, dict)]
    blocked = plan.get("status") == "blocked" or bool(missing)
    station_of = {i: st.get("index", k + 1) for k, st in enumerate(stations) for i in st.get("steps", [])}
    flagged = {s for m in missing for s in (m.get("steps") or []) if isinstance(s, int)}
    # Steps that need a missing item, also when the plan's missing entries carry no step list.
    keys = {str(m.get("item", "")).casefold() for m in missing}
    for s in steps:
        names = [t.casefold() for t in s.get("tools") or []] + [str(p.get("part_number", "")).casefold()
                                                                  for p in s.get("parts") or [] if isinstance(p, dict)]
        if keys & set(names):
            flagged.add(s["index"])
    lacking: dict[int, list[str]] = {}  # station -> missing items its steps need
    for m in missing:
        for s in m.get("steps") or []:
            k = station_of.get(s)
            if isinstance(k, int) and str(m.get("item")) not in lacking.setdefault(k, []):
                lacking[k].append(str(m.get("item")))
    product = plan.get("product") or "?"
    kind = plan.get("product_kind") or ""
    title = f"Assembly plan: {product}" + (f" ({kind})" if kind else "")

    page = Page()
    # ------------------------------------------------------------ summary
    page.section("summary", "Summary")
    status = ('<span class="status bad">✗ BLOCKED</span>' if blocked else
              f'<span class="status ok">✓ {esc(plan.get("status") or "complete")}</span>')
    scene_info = plan.get("scene") or {}
    rows = [
        ("Instruction", esc(plan.get("instruction") or "–")),
        ("Status", status + (f" — {len(missing)} missing resource{'s' if len(missing) != 1 else ''}, "
                             '<a href="#missing">see below</a>' if missing else "")),
        ("Product", f"{esc(product)} {esc(kind)}"),
        ("Quantity", _cell(plan.get("quantity"))),
        ("Steps / stations / subtasks", f"{len(steps)} / {len(stations)} / {len(subtasks)}"),
        ("Cycle time", esc(fmt(plan.get("cycle_time"), "s")) + (" (proven optimal)" if plan.get("optimal") else "")),
        ("Policy", _cell(plan.get("policy"))),
        ("Knowledge base", _cell(plan.get("kb"))),
        ("Scene", esc(f"{scene_info.get('name', '–')} ({scene_info.get('workstations', '?')} workstations)")
         + (f' <span class="muted">{esc(scene_info.get("source", ""))}</span>' if scene_info.get("source") else "")),
        ("Plan file", esc(plan_name)),
    ]
    page.add('<dl class="summary">' + "".join(f"<dt>{k}</dt><dd>{v}</dd>" for k, v in rows) + "</dl>")

    # ------------------------------------------------------------ missing
    if blocked:
        page.section("missing", "Missing resources")
        if missing:
            page.add('<p class="bad">✗ The plan is blocked: the scene lacks what these steps need. '
                     "Steps that need them are marked ✗ and outlined in red below.</p>")
            page.add(table("Resources the scene lacks", ["Item", "Kind", "Steps", "Needed", "Available", "Reason"], [
                tr([f'<span class="bad">✗ {esc(m.get("item"))}</span>', _cell(m.get("kind")),
                    ", ".join(f'<a href="#step-{s}">{s}</a>' for s in m.get("steps") or []) or "–",
                    _cell(m.get("needed")), _cell(m.get("available")), esc(m.get("reason") or "")],
                   numeric=(3, 4), attrs='class="flagged"')
                for m in missing], ident="missing-table", numeric=(3, 4)))
        else:
            page.add('<p class="bad">✗ The plan is blocked; it names no missing resource (see Notes).</p>')

    # ------------------------------------------------------------ product
    page.section("product", "Product")
    page.add(f"<p>{esc(product)}: {len(steps)} steps, "
             f"{esc(fmt(sum(float(s.get('duration') or 0) for s in steps), 's'))} of work in total"
             + (" (some times are standard-time estimates, marked *)" if plan.get("estimated_times") else "") + ".</p>")
    page.add('<h3 id="steps-h">Steps</h3>')
    rows_html = []
    for s in steps:
        i = s["index"]
        src = s.get("source") or ""
        link = esc(src) or "–"
        if i in links:
            doc, line = links[i]
            shown = src if doc in src else f"{doc}:{line}"
            link = f'<a href="#{source_anchor(doc, line)}">{esc(shown)}</a>'
        elif src:
            link += ' <span class="muted">(document not found)</span>'
        parts = "; ".join(
            esc(f"{p.get('quantity', 1)} × {p.get('name', '')} {p.get('part_number') or ''}".strip())
            + (f' <span class="muted">({esc(p["role"])})</span>' if p.get("role") else "")
            for p in s.get("parts") or [] if isinstance(p, dict)) or "–"
        preds = ", ".join(f'<a href="#step-{p}">{p}</a>' for p in s.get("predecessors") or []) or "–"
        bad = i in flagged
        k = station_of.get(i)
        dur = esc(fmt(s.get("duration"))) + ("*" if s.get("estimated") else "")
        rows_html.append(tr([
            f"{'✗ ' if bad else ''}{i}", esc(s.get("op_code") or ""), esc(s.get("operation") or ""),
            esc(s.get("op_type") or ""), dur, preds, esc(", ".join(s.get("tools") or [])) or "–", parts,
            f'<a href="#ws-{k}">{k}</a>' if k else "–", link,
        ], numeric=(0, 4), attrs=f'id="step-{i}"' + (' class="flagged"' if bad else ""), header_first=True))
    page.add(table(f"Steps of {product} (times in seconds)", ["Step", "Op", "Operation", "Type", "Time (s)", "After",
                                                             "Tools", "Parts", "Station", "Source"],
                   rows_html, ident="steps-table", numeric=(0, 4), scroll=len(steps) > 30))
    page.add('<h3 id="graph-h">Precedence graph</h3>')
    page.add('<figure aria-labelledby="graph-cap"><div class="scroll">' + precedence_svg(steps, station_of, flagged)
             + '</div><figcaption id="graph-cap">Layered layout (longest-path layers, barycentre ordering; '
               "docs/report.md): each arrow runs from a step to one that must follow it. Box fill: the station "
               "(legend under Line balance); ✗ and a red dashed outline: the step needs a missing resource. "
               "Click a step to see its row.</figcaption></figure>")

    # ------------------------------------------------------------ line balance
    page.section("balance", "Line balance")
    if not stations:
        page.add("<p>No stations: the plan was not balanced" + (" because it is blocked." if blocked else ".") + "</p>")
    else:
        ct, lb = plan.get("cycle_time"), plan.get("lower_bound")
        optimal = plan.get("optimal")
        if optimal:
            proof = '<span class="good">✓ proven optimal</span> (CT equals the proven lower bound)'
        elif isinstance(ct, (int, float)) and isinstance(lb, (int, float)):
            proof = f'not proven optimal: CT {esc(fmt(ct, "s"))}, lower bound {esc(fmt(lb, "s"))} (gap {esc(fmt(ct - lb, "s"))})'
        else:
            proof = "not proven optimal"
        tc = _metric(plan, "tool_changes", "TCT")
        cards = [
            ("Cycle time (CT)", fmt(ct, "s")), ("Lower bound", fmt(lb, "s")),
            ("Line balance rate (LBR)", _percent(_metric(plan, "lbr", "LBR"))),
            ("Smoothness index", fmt(_metric(plan, "smoothness", "smoothness_index"))),
            ("Tool changes", fmt(tc)), ("Stations", str(len(stations))),
            ("Flow time", fmt(plan.get("flow_time"), "s")), ("Total time", fmt(plan.get("total_time"), "s")),
        ]
        if plan.get("cycle_time_limit") is not None:
            cards.append(("Cycle-time limit", fmt(plan.get("cycle_time_limit"), "s")))
        page.add(f"<p>{proof}.</p>")
        page.add('<ul class="metrics" aria-label="Line-balancing metrics">'
                 + "".join(f"<li>{esc(k)}<b>{esc(v)}</b></li>" for k, v in cards) + "</ul>")
        extra = {k: v for k, v in (plan.get("metrics") or {}).items()
                 if k not in ("lbr", "LBR", "smoothness", "smoothness_index", "tool_changes", "TCT", "CT", "stations")}
        if extra:
            page.add('<p class="muted">Other metrics: ' + esc(", ".join(f"{k} {fmt(v)}" for k, v in extra.items())) + "</p>")
        page.add('<h3 id="loads-h">Station loads</h3>')
        page.add('<figure aria-labelledby="loads-cap"><div class="wide">'
                 + balance_svg(stations, ct, lb, plan.get("cycle_time_limit"))
                 + '</div><figcaption id="loads-cap">Bars: station loads. Dashed line: the cycle time; dotted: the '
                   "proven lower bound. The table below has the same numbers.</figcaption></figure>")
        page.add('<ul class="legend" aria-label="Station colours">' + "".join(
            f'<li><span class="key {station_class(st.get("index", n + 1))}"></span>station {st.get("index", n + 1)}</li>'
            for n, st in enumerate(stations[:14])) + ("<li>… the colours repeat</li>" if len(stations) > 7 else "") + "</ul>")
        srows = []
        for n, st in enumerate(stations):
            k = st.get("index", n + 1)
            load = st.get("load")
            idle = ct - load if isinstance(ct, (int, float)) and isinstance(load, (int, float)) else None
            order = [i for i in st.get("steps", [])]
            loads = sum(len(x) for x in tool_loads([by_index.get(i, {}).get("tools") or [] for i in order]))
            srows.append(tr([str(k), esc(st.get("workstation") or ""), esc(st.get("robot") or ""),
                             ", ".join(f'<a href="#step-{i}">{i}</a>' for i in order), esc(fmt(load)), esc(fmt(idle)),
                             esc(", ".join(st.get("tools") or [])) or "–", str(loads)],
                            numeric=(0, 4, 5, 7), attrs=f'id="ws-{k}"', header_first=True))
        page.add(table("Stations: steps in execution order, load and idle time (s)",
                       ["Station", "Workstation", "Robot", "Steps (in order)", "Load (s)", "Idle (s)", "Tools",
                        "Tool loads"], srows, ident="station-table", numeric=(0, 4, 5, 7), scroll=len(stations) > 30))
        page.add('<h3 id="gantt-h">Gantt chart</h3>')
        page.add('<figure aria-labelledby="gantt-cap"><div class="scroll">' + gantt_svg(stations, by_index, ct)
                 + '</div><figcaption id="gantt-cap">Each row is a station running its steps in order within one cycle; '
                   "the numbers are step numbers (hover for names). ▼ marks a tool load (the first tool of a station "
                   "counts, as in the tool-change metric).</figcaption></figure>")

    # ------------------------------------------------------------ subtasks
    page.section("subtasks", "Subtasks")
    if not subtasks:
        page.add("<p>No subtasks" + (": a blocked plan has no task list." if blocked else ".") + "</p>")
    else:
        actions: dict[str, int] = {}
        for t in subtasks:
            actions[str(t.get("action"))] = actions.get(str(t.get("action")), 0) + 1
        page.add("<p>" + esc(", ".join(f"{v} {k}" for k, v in actions.items())) + " subtasks, in execution order.</p>")
        numbers = sorted({t.get("station") for t in subtasks if isinstance(t.get("station"), int)})
        options = '<option value="all">All stations</option>' + "".join(
            f'<option value="{k}">Station {k}</option>' for k in numbers)
        page.add(f'<div class="filter"><label for="station-filter">Show station </label>'
                 f'<select id="station-filter">{options}</select> '
                 f'<span id="subtask-count" aria-live="polite">{len(subtasks)} of {len(subtasks)} subtasks shown</span></div>')
        trs = []
        for t in subtasks:
            ident = str(t.get("id") or "")
            step = t.get("step")
            bad = isinstance(step, int) and step in flagged
            item = t.get("item")
            what = esc(item) if item is not None else "–"
            if t.get("kind"):
                what += f' <span class="muted">{esc(t["kind"])}</span>'
            if t.get("quantity") not in (None, 1):
                what += f" × {esc(fmt(t['quantity']))}"
            st = t.get("station")
            trs.append(tr([esc(ident), esc(st), esc(t.get("action")), what, _where(t.get("from")), _where(t.get("to")),
                           f'<a href="#step-{step}">{step}</a>' if isinstance(step, int) else "–",
                           esc(", ".join(t.get("labels") or [])) or "–", esc(t.get("text") or "")],
                          attrs=f'id="subtask-{esc(ident)}" data-station="{esc(st)}"' + (' class="flagged"' if bad else ""),
                          header_first=True, numeric=(1,)))
        page.add(table("Subtasks in execution order", ["ID", "Station", "Action", "Item", "From", "To", "Step", "Labels",
                                                       "Text"], trs, ident="subtask-table", numeric=(1,), scroll=True))

    # ------------------------------------------------------------ scene
    page.section("scene", "Scene")
    if scene is None:
        page.add(f"<p>No scene drawn: {esc(scene_note or 'the plan names no scene file that could be read')}.</p>")
        if missing:
            page.add('<p class="bad">' + "; ".join(f"✗ missing {esc(m.get('kind', 'item'))}: {esc(m.get('item'))}"
                                                 for m in missing) + "</p>")
    else:
        page.add(f"<p>{esc(scene.get('title') or scene.get('name') or '')}: {len(scene.get('rooms', []))} rooms, "
                 f"{len(scene.get('shelves', []))} shelves, {len(scene.get('workstations', []))} workstations"
                 + (f" ({len(stations)} used by this plan)" if stations else "") + ".</p>")
        page.add('<figure aria-labelledby="scene-cap"><div class="scroll">'
                 + scene_svg(scene, subtasks, len(stations), missing, lacking)
                 + '</div><figcaption id="scene-cap">Top view, metres (scale bar bottom left). Rooms (pale), shelves '
                   "(brown) with their slots (dots; hover for what they hold), workstations (grey tables with fixture, "
                   "parts tray and tool rack; the circle is the robot). Curves: a pick and place from a slot to a "
                   "station, solid for parts, dashed for tools, coloured by station; black arrows: work-piece transfers."
                   + (" Missing resources are listed in red under the view; a station whose steps need one is "
                      "outlined in red and marked ✗." if missing else "")
                   + (f" {esc(scene_note)}" if scene_note else "") + "</figcaption></figure>")

    # ------------------------------------------------------------ program
    if program is not None:
        page.section("program", "Robot programs")
        _program_section(page, program)
    # ------------------------------------------------------------ replay
    if replay is not None:
        page.section("replay", "Replay")
        _replay_section(page, replay)

    # ------------------------------------------------------------ notes
    notes = [("Conflicts", plan.get("conflicts")), ("Assumptions", plan.get("assumptions"))]
    if any(v for _, v in notes) or plan.get("trace"):
        page.section("notes", "Notes")
        for label, items in notes:
            if items:
                page.add(f"<h3>{label}</h3><ul>" + "".join(f"<li>{esc(_note(x))}</li>" for x in items) + "</ul>")
        if isinstance(plan.get("trace"), dict):
            page.add("<h3>Planner trace</h3><p>" + esc(", ".join(f"{k.replace('_', ' ')}: {fmt(v)}"
                                                                 for k, v in plan["trace"].items()
                                                                 if not isinstance(v, (list, dict)))) + "</p>")

    # ------------------------------------------------------------ sources
    if sources:
        page.section("sources", "Sources")
        for doc, info in sources.items():
            lines = info.get("lines") or {}
            page.add(f"<h3>{esc(doc)}</h3>")
            if info.get("url"):
                page.add(f'<p class="muted">{esc(info.get("path", ""))} (<a href="{esc(info["url"])}">open the file</a>)</p>')
            cited = info.get("cited", set())
            page.add('<pre class="src">' + "".join(
                f'<span id="{source_anchor(doc, n)}">{n:>4}  {esc(text)}</span>' if n in cited
                else f"<span>{n:>4}  {esc(text)}</span>"
                for n, text in sorted(lines.items())) + "</pre>")

    body = page.close()
    nav = '<nav aria-label="Sections"><ul>' + "".join(f'<li><a href="#{i}">{esc(t)}</a></li>' for i, t in page.toc) + "</ul></nav>"
    meta = json.dumps({"product": product, "status": plan.get("status"), "steps": len(steps), "stations": len(stations),
                       "subtasks": len(subtasks)})
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            '<meta name="viewport" content="width=device-width, initial-scale=1">'
            f'<meta name="generator" content="assemplanner {esc(version)}">'
            '<link rel="icon" href="data:,">'
            f"<title>{esc(title)}</title><style>{CSS}</style></head><body>"
            '<a href="#main" class="skip">Skip to the report</a>'
            f"<header><h1>{esc(title)}</h1>{nav}</header>"
            f'<main id="main">{body}</main>'
            f'<footer><p class="muted">Written by assemplanner {esc(version)} from {esc(plan_name)}. '
            "A static page: nothing on it is fetched from anywhere.</p></footer>"
            f'<script type="application/json" id="report-data">{html.escape(meta, quote=False)}</script>'
            f"<script>{SCRIPT}</script></body></html>\n")


def _note(x: Any) -> str:
    if isinstance(x, dict):
        text = x.get("text") or x.get("message") or x.get("reason") or x.get("resolution")
        head = x.get("kind") or x.get("type") or ""
        if text:
            return f"{head}: {text}" if head else str(text)
        return ", ".join(f"{k}: {v}" for k, v in x.items())
    return str(x)


def _verdict(v: Optional[bool], status: str = "") -> str:
    if v is True:
        return '<span class="good">✓ pass</span>'
    if v is False:
        return '<span class="bad">✗ fail</span>'
    return f'<span class="muted">{esc(status) if status else "not reported"}</span>'


def _program_section(page: Page, program: dict[str, Any]) -> None:
    stations = program.get("stations") or []
    total = sum(len(st["instructions"]) for st in stations)
    labels = program.get("labels") or {}
    text = f"{total} instructions on {len(stations)} stations"
    if program.get("removed") is not None:
        text += f"; the redundancy removal saved {fmt(program['removed'])} steps"
        if program.get("before") is not None:
            text += f" ({fmt(program['before'])} → {fmt(program.get('after'))})"
        if program.get("removed_by"):
            text += ": " + ", ".join(f"{k.replace('_', ' ')} {fmt(v)}" for k, v in program["removed_by"].items())
    page.add(f"<p>{esc(text)}.</p>")
    rows = []
    for st in stations:
        skills: dict[str, int] = {}
        for i in st["instructions"]:
            name = str(i.get("skill") or i.get("op") or "?")
            name = labels.get(name, name)
            skills[name] = skills.get(name, 0) + 1
        rows.append(tr([esc(st["index"]), esc(st.get("robot") or ""), str(len(st["instructions"])),
                        esc(", ".join(f"{k} {v}" for k, v in skills.items()))], numeric=(0, 2), header_first=True))
    page.add(table("Programs per station", ["Station", "Robot", "Instructions", "Skills (count)"], rows,
                   ident="program-table", numeric=(0, 2)))
    budget = ROW_BUDGET
    for st in stations:
        ins = st["instructions"]
        shown = ins[:max(budget, 0)]
        budget -= len(shown)
        if not ins:
            continue
        trs = [tr([esc(i.get("id")), esc(i.get("subtask")), esc(labels.get(str(i.get("skill")), i.get("skill")))
                   + (f' <span class="muted">{esc(i["phase"])}</span>' if i.get("phase") else ""),
                   esc(i.get("op")), esc(_pos(i.get("position"))),
                   esc(i.get("object")), esc(", ".join(f"{k}={v}" for k, v in (i.get("params") or {}).items()))],
                  header_first=True) for i in shown]
        more = f" ({len(ins) - len(shown)} more not shown)" if len(shown) < len(ins) else ""
        page.add(f"<details><summary>Station {esc(st['index'])}: {len(ins)} instructions{more}</summary>"
                 + table(f"Program of station {st['index']}", ["ID", "Subtask", "Skill", "Op", "Target (m)", "Object",
                                                                "Parameters"], trs, scroll=True) + "</details>")


def _replay_section(page: Page, replay: dict[str, Any]) -> None:
    ins = replay.get("instructions") or []
    failed = [i for i in ins if i["passed"] is False]
    page.add(f"<p>Verdict: {_verdict(replay.get('passed'))}. {len(ins)} instructions checked, {len(failed)} failed"
             + (f"; simulated {esc(fmt(replay['sim_time'], 's'))}" if replay.get("sim_time") is not None else "")
             + (f" in {esc(fmt(replay['wall_time'], 's'))}" if replay.get("wall_time") is not None else "")
             + (f"; real-time factor {esc(fmt(replay['real_time_factor']))}" if replay.get("real_time_factor") is not None else "")
             + (f". {esc(replay['message'])}" if replay.get("message") else "") + ".</p>")
    if replay.get("notes"):
        page.add("<ul>" + "".join(f"<li>{esc(n)}</li>" for n in replay["notes"]) + "</ul>")
    if replay.get("stations"):
        page.add(table("Replay per station", ["Station", "Verdict", "Simulated time (s)", "Planned load (s)", "Note"], [
            tr([esc(st["index"]), _verdict(st["passed"]), esc(fmt(st.get("simulated"))), esc(fmt(st.get("planned"))),
                esc(st.get("message") or "")], numeric=(0, 2, 3), header_first=True,
               attrs='class="flagged"' if st["passed"] is False else "")
            for st in replay["stations"]], ident="replay-stations", numeric=(0, 2, 3)))
    if ins:
        shown = sorted(ins, key=lambda i: i["passed"] is not False)[:ROW_BUDGET]  # failures first
        rows = []
        for i in shown:
            checks = "; ".join(
                f"{'✓' if c['passed'] else '✗' if c['passed'] is False else '·'} {c['name']}"
                + (f" {fmt(c['value'])}{(' ' + c['unit']) if c.get('unit') else ''}" if c.get("value") is not None else "")
                + (f" (tolerance {fmt(c['tolerance'])})" if c.get("tolerance") is not None else "")
                + (f": {c['message']}" if c.get("message") else "") for c in i["checks"])
            rows.append(tr([esc(i.get("id")), esc(i.get("station")), esc(i.get("subtask")), esc(i.get("skill")),
                            _verdict(i["passed"], i.get("status") or ""), esc(checks) or "–", esc(i.get("message") or "")],
                           header_first=True, attrs='class="flagged"' if i["passed"] is False else ""))
        more = f" ({len(ins) - len(shown)} passing instructions not shown)" if len(shown) < len(ins) else ""
        page.add(table("Verdict per instruction (failures first)" + more, ["Instruction", "Station", "Subtask", "Skill",
                                                                          "Verdict", "Checks", "Note"],
                       rows, ident="replay-table", scroll=True))
    budget = [IMAGE_BUDGET]
    base = Path(replay.get("base") or ".")
    media = []
    if replay.get("gif"):
        media.append({"path": replay["gif"], "caption": "Animation of the replay"})
    media += replay.get("frames") or []
    if media:
        page.add("<h3>Frames</h3><div class=\"frames\">")
        skipped = []
        for m in media:
            path = Path(m["path"])
            if not path.is_absolute():  # beside the replay report, else where the replay ran
                path = base / path if (base / path).is_file() or not path.is_file() else path
            uri, why = _image(path, budget)
            if uri:
                page.add(f'<figure><img class="frame" src="{uri}" alt="{esc(m["caption"])}">'
                         f"<figcaption>{esc(m['caption'])}</figcaption></figure>")
            else:
                skipped.append(f"{m['path']}: {why}")
        page.add("</div>")
        if skipped:
            page.add("<p class=\"muted\">Not on the page: " + esc("; ".join(skipped[:20]))
                     + (f" and {len(skipped) - 20} more" if len(skipped) > 20 else "") + ".</p>")
