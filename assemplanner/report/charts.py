"""The report's charts as inline SVG: precedence graph, station loads, Gantt chart, scene top view.

Every chart is drawn at its natural size (a long line makes a wide chart in a scrolling box,
never smaller text), labels are SVG text, and a label is drawn only where it fits (the
estimate in `svg.text_box`); what a chart leaves out is in the tables beside it. Station
colours come with the station number written on or beside each mark, so nothing depends on
colour alone.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

from assemplanner.report.graph import layered_layout
from assemplanner.report.svg import Svg, esc, fmt, nice_ticks, num, text_box, text_width

PALETTE = 7  # station colour classes .c1 ... .c7 (the page's CSS), repeated past seven stations


def station_class(k: Optional[int]) -> str:
    return f"c{(int(k) - 1) % PALETTE + 1}" if isinstance(k, int) and k > 0 else "c0"


def tool_loads(step_tools: Sequence[Sequence[str]]) -> list[list[str]]:
    """Per step, the tools loaded when it starts: a tool other than the one held is a load.

    The rule of assemplanner/balance/metrics.py (TCT): the first tool of a station counts, a
    step without tools keeps the current tool.
    """
    current = None
    out = []
    for tools in step_tools:
        loaded = []
        for tool in tools:
            if tool != current:
                loaded.append(tool)
                current = tool
        out.append(loaded)
    return out


# ---------------------------------------------------------------------------- precedence graph

NODE_W, NODE_H, LAYER_W, SLOT_H, PAD = 46, 24, 92, 34, 14


def precedence_svg(steps: Sequence[dict[str, Any]], station_of: dict[int, int], flagged: set[int]) -> str:
    nodes = [s["index"] for s in steps]
    edges = [(p, s["index"]) for s in steps for p in (s.get("predecessors") or [])]
    layout = layered_layout(nodes, edges)
    height_units = max(layout.pos.values(), default=0.0)
    width = 2 * PAD + max(layout.layers - 1, 0) * LAYER_W + NODE_W
    height = 2 * PAD + height_units * SLOT_H + NODE_H

    def xy(layer: int, pos: float) -> tuple[float, float]:
        return (PAD + NODE_W / 2 + layer * LAYER_W, PAD + NODE_H / 2 + pos * SLOT_H)

    svg = Svg(width, height, "Precedence graph", f"{len(nodes)} steps in {layout.layers} layers, {len(edges)} "
              "precedence relations, drawn left to right: a step stands right of every step it follows. "
              "Each box is a step (its number), linked to its row in the steps table.", cls="chart graph", ident="svg-precedence")
    svg.add('<defs><marker id="arrow" viewBox="0 0 8 8" refX="8" refY="4" markerWidth="7" markerHeight="7" '
            'orient="auto-start-reverse"><path d="M0 0 L8 4 L0 8 z" class="arrowhead"/></marker></defs>')
    for a, b, bends in layout.edges:
        pts = [xy(layout.layer[a], layout.pos[a])] + [xy(L, p) for L, p in bends] + [xy(layout.layer[b], layout.pos[b])]
        pts[0] = (pts[0][0] + NODE_W / 2, pts[0][1])
        pts[-1] = (pts[-1][0] - NODE_W / 2 - 1, pts[-1][1])
        d = f"M{num(pts[0][0])} {num(pts[0][1])}"
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            mid = (x1 - x0) / 2
            d += f" C{num(x0 + mid)} {num(y0)} {num(x1 - mid)} {num(y1)} {num(x1)} {num(y1)}"
        svg.add(f'<path d="{d}" class="edge" marker-end="url(#arrow)"><title>step {a} before step {b}</title></path>')
    by_index = {s["index"]: s for s in steps}
    for n in nodes:
        x, y = xy(layout.layer[n], layout.pos[n])
        s = by_index[n]
        k = station_of.get(n)
        bad = n in flagged
        title = f"Step {n}: {s.get('operation', '')}, {fmt(s.get('duration'), 's')}" + (f", station {k}" if k else "")
        if bad:
            title += ", needs a missing resource"
        cls = f"node {station_class(k)}" + (" flagged" if bad else "")
        label = f"{n}✗" if bad else str(n)
        size = 12 if text_width(label, 12) <= NODE_W - 6 else 10
        svg.add(f'<a href="#step-{n}">')
        svg.rect(x - NODE_W / 2, y - NODE_H / 2, NODE_W, NODE_H, cls=cls, title=title, extra='rx="4"')
        svg.text(x, y + 4, label, size=size, anchor="middle")
        svg.add("</a>")
    return svg.render()


# ---------------------------------------------------------------------------- station loads

def balance_svg(stations: Sequence[dict[str, Any]], cycle_time: Optional[float], lower_bound: Optional[float],
                limit: Optional[float]) -> str:
    n = len(stations)
    loads = [float(st.get("load") or 0) for st in stations]
    slot = max(28.0, min(80.0, 760.0 / max(n, 1)))
    left, right, top, plot_h, bottom = 56, 170, 16, 220, 44
    width = left + slot * n + right
    height = top + plot_h + bottom
    ymax = max([*loads, cycle_time or 0, lower_bound or 0, limit or 0, 1]) * 1.12
    ticks = nice_ticks(ymax, 5)
    ymax = max(ymax, ticks[-1])

    def Y(v: float) -> float:
        return top + plot_h - v / ymax * plot_h

    svg = Svg(width, height, "Station loads against the cycle time",
              f"{n} stations; bars are station loads in seconds; the dashed line is the cycle time "
              f"({fmt(cycle_time, 's')}), the dotted line the proven lower bound ({fmt(lower_bound, 's')}).",
              ident="svg-balance")
    for t in ticks:
        svg.line(left, Y(t), left + slot * n, Y(t), cls="grid")
        svg.text(left - 6, Y(t) + 4, fmt(t), size=11, anchor="end")
    svg.line(left, top, left, top + plot_h, cls="axis")
    svg.line(left, top + plot_h, left + slot * n, top + plot_h, cls="axis")
    bar = slot * 0.62
    refs_at = (cycle_time, lower_bound, limit)
    for i, (st, load) in enumerate(zip(stations, loads)):
        k = st.get("index", i + 1)
        x = left + slot * i + (slot - bar) / 2
        svg.rect(x, Y(load), bar, top + plot_h - Y(load), cls=f"bar {station_class(k)}",
                 title=f"Station {k}: load {fmt(load, 's')}")
        cx = x + bar / 2
        svg.text(cx, top + plot_h + 15, str(k), size=11, anchor="middle")
        value = fmt(load)
        if text_width(value, 10) <= slot - 2:
            # Above the bar, unless a reference line runs there; then just inside its top.
            crossed = any(0 <= Y(load) - Y(v) <= 16 for v in refs_at if v is not None)
            inside = crossed and top + plot_h - Y(load) >= 18
            svg.text(cx, Y(load) + 13 if inside else Y(load) - 4, value, size=10, anchor="middle")
    svg.text(left + slot * n / 2, top + plot_h + 36, "station", size=11, anchor="middle", cls="muted")
    svg.text(8, top - 4 if top > 12 else 12, "s", size=11, cls="muted")
    # Reference lines, labelled at the right; labels pushed apart when the values are close.
    refs = []
    if cycle_time is not None and lower_bound is not None and abs(cycle_time - lower_bound) < 1e-9:
        refs.append(("ct", cycle_time, f"CT = lower bound {fmt(cycle_time, 's')}"))
    else:
        if cycle_time is not None:
            refs.append(("ct", cycle_time, f"cycle time {fmt(cycle_time, 's')}"))
        if lower_bound is not None:
            refs.append(("lb", lower_bound, f"lower bound {fmt(lower_bound, 's')}"))
    if limit is not None:
        refs.append(("limit", limit, f"limit {fmt(limit, 's')}"))
    x_end = left + slot * n
    for kind, value, _ in refs:
        svg.line(left, Y(value), x_end + 6, Y(value), cls=f"ref {kind}")
    placed: list[float] = []
    for kind, value, label in sorted(refs, key=lambda r: -r[1]):
        y = Y(value) + 4
        for p in placed:
            if abs(y - p) < 14:
                y = p + 14
        placed.append(y)
        svg.text(x_end + 10, y, label, size=11)
    return svg.render()


# ---------------------------------------------------------------------------- Gantt chart

def gantt_svg(stations: Sequence[dict[str, Any]], steps: dict[int, dict[str, Any]], cycle_time: Optional[float]) -> str:
    left, plot_w, right, head, row, foot = 60, 760, 190, 22, 32, 40
    n = len(stations)
    loads = [sum(float(steps.get(i, {}).get("duration") or 0) for i in st.get("steps", [])) for st in stations]
    tmax = max([*loads, cycle_time or 0, 1])
    ticks = nice_ticks(tmax, 8)
    tmax = max(tmax, ticks[-1])
    scale = plot_w / tmax
    width, height = left + plot_w + right, head + row * n + foot
    svg = Svg(width, height, "Gantt chart of the stations",
              "One row per station: its steps in execution order, as bars as long as their times; a triangle "
              "above a bar marks a tool load at the start of that step; the dashed line is the cycle time.",
              ident="svg-gantt")
    for t in ticks:
        x = left + t * scale
        svg.line(x, head, x, head + row * n, cls="grid")
        svg.text(x, head + row * n + 15, fmt(t), size=11, anchor="middle")
    svg.text(left + plot_w / 2, head + row * n + 33, "seconds from the start of the cycle", size=11, anchor="middle",
             cls="muted")
    for r, st in enumerate(stations):
        k = st.get("index", r + 1)
        y0 = head + r * row
        svg.text(left - 8, y0 + 21, f"WS {k}", size=12, anchor="end")
        order = [i for i in st.get("steps", []) if i in steps]
        loaded = tool_loads([steps[i].get("tools") or [] for i in order])
        t = 0.0
        for i, tools in zip(order, loaded):
            s = steps[i]
            d = float(s.get("duration") or 0)
            x, w = left + t * scale, d * scale
            title = f"Station {k}, step {i}: {s.get('operation', '')}, {fmt(t)}–{fmt(t + d)} s"
            if s.get("tools"):
                title += f"; tools: {', '.join(s['tools'])}"
            svg.rect(x, y0 + 8, w, 20, cls=f"task {station_class(k)}", title=title)
            label = str(i)
            if text_width(label, 11) <= w - 4:
                svg.text(x + w / 2, y0 + 22, label, size=11, anchor="middle")
            if tools:
                svg.path([(x, y0 + 8), (x - 4, y0 + 1), (x + 4, y0 + 1), (x, y0 + 8)], cls="toolchange",
                         title=f"tool load before step {i}: {', '.join(tools)}")
            t += d
        count = sum(len(x) for x in loaded)
        svg.text(left + plot_w + 10, y0 + 22, f"{fmt(loads[r])} s · {count} tool load{'s' if count != 1 else ''}", size=11)
    if cycle_time:
        x = left + cycle_time * scale
        svg.line(x, head - 4, x, head + row * n, cls="ref ct")
        label = f"CT {fmt(cycle_time, 's')}"
        anchor = "end" if x + text_width(label, 11) / 2 > left + plot_w else "middle"
        svg.text(x, head - 8, label, size=11, anchor=anchor)
    return svg.render()


# ---------------------------------------------------------------------------- scene top view

def _xy(v: Any) -> Optional[tuple[float, float]]:
    if isinstance(v, (list, tuple)) and len(v) >= 2 and all(isinstance(c, (int, float)) for c in v[:2]):
        return (float(v[0]), float(v[1]))
    return None


def scene_svg(scene: dict[str, Any], subtasks: Sequence[dict[str, Any]], stations_used: int,
              missing: Sequence[dict[str, Any]], flagged_stations: Optional[dict[int, list[str]]] = None) -> str:
    """Top view (x right, y up) of the scene's boxes, the plan's pick-and-place paths on it.

    `flagged_stations`: station -> the missing items its steps need (outlined in red, ✗).
    """
    flagged_stations = flagged_stations or {}
    boxes = [*scene.get("rooms", []), *scene.get("shelves", []), *scene.get("workstations", [])]
    xs: list[float] = []
    ys: list[float] = []
    for b in boxes:
        p, s = _xy(b.get("position")), _xy(b.get("size"))
        if p and s:
            xs += [p[0] - s[0] / 2, p[0] + s[0] / 2]
            ys += [p[1] - s[1] / 2, p[1] + s[1] / 2]
    for w in scene.get("workstations", []):
        rp = _xy((w.get("robot") or {}).get("position"))
        if rp:
            xs.append(rp[0])
            ys.append(rp[1] - 0.15)
    if not xs:
        xs, ys = [0.0, 1.0], [0.0, 1.0]
    x0, x1, y0, y1 = min(xs) - 0.3, max(xs) + 0.3, min(ys) - 0.3, max(ys) + 0.3
    scale = max(40.0, min(80.0, 1000.0 / (x1 - x0)))
    pad = 10
    label_strip = 22  # workstation labels under the tables
    miss_h = 20 * len(missing) + (12 if missing else 0)
    width = (x1 - x0) * scale + 2 * pad
    plot_h = (y1 - y0) * scale
    height = plot_h + 2 * pad + label_strip + miss_h

    def X(x: float) -> float:
        return pad + (x - x0) * scale

    def Y(y: float) -> float:
        return pad + (y1 - y) * scale

    def box(b: dict[str, Any], cls: str, title: str) -> Optional[tuple[float, float, float, float]]:
        p, s = _xy(b.get("position")), _xy(b.get("size"))
        if not (p and s):
            return None
        left, top, w, h = X(p[0] - s[0] / 2), Y(p[1] + s[1] / 2), s[0] * scale, s[1] * scale
        svg.rect(left, top, w, h, cls=cls, title=title)
        return left, top, w, h

    svg = Svg(width, height, f"Top view of the scene {scene.get('name', '')}",
              "Rooms, shelves and workstations at their scene positions (x to the right, y up, metres); "
              "coloured curves are the plan's pick-and-place paths from a shelf slot to a workstation's tray "
              "(parts, solid) or tool rack (tools, dashed), arrows along the line the work piece transfers.",
              cls="chart scene", ident="svg-scene")
    svg.add('<defs><marker id="tip" viewBox="0 0 8 8" refX="7" refY="4" markerWidth="6" markerHeight="6" '
            'orient="auto"><path d="M0 0 L8 4 L0 8 z" class="arrowhead"/></marker></defs>')
    # 1 m scale bar.
    svg.line(pad, height - miss_h - 6, pad + scale, height - miss_h - 6, cls="axis")
    svg.text(pad + scale + 6, height - miss_h - 2, "1 m", size=10)

    short = {str(m.get("item", "")).casefold() for m in missing}
    rooms = {r.get("id"): r for r in scene.get("rooms", [])}
    for r in scene.get("rooms", []):
        got = box(r, "room", r.get("name", r.get("id", "")))
        if got:
            left, top, w, h = got
            label = str(r.get("name", ""))
            size = 12 if text_width(label, 12) <= w - 8 else 10
            if text_width(label, size) <= w - 8:
                svg.text(left + 5, top + h - 7, label, size=size)
    stock_at: dict[str, list[str]] = {}
    for st in scene.get("stock", []):
        stock_at.setdefault(st.get("slot", ""), []).append(
            f"{st.get('kind', '')} {st.get('item', '')}" + (f" ({st['name']})" if st.get("name") else "")
            + (f" × {st['quantity']}" if st.get("quantity") is not None else ""))
    for s in scene.get("shelves", []):
        room = rooms.get(s.get("room"), {})
        got = box(s, "shelf", f"{s.get('name', '')} in {room.get('name', s.get('room', ''))}")
        if got:
            left, top, w, h = got
            label = str(s.get("name", ""))
            if text_width(label, 10) <= w:
                svg.text(left + w / 2, top + h + 11, label, size=10, anchor="middle")
    spots: dict[tuple[float, float], list[str]] = {}
    for slot in scene.get("slots", []):
        p = _xy(slot.get("position"))
        if p:
            spots.setdefault((round(p[0], 3), round(p[1], 3)), []).append(
                f"{slot.get('id')} (level {slot.get('level')}): " + ("; ".join(stock_at.get(slot.get("id"), [])) or "empty"))
    for (x, y), lines in spots.items():
        bad = any(m in line.casefold() for line in lines for m in short if m)
        svg.circle(X(x), Y(y), 3.5 if not bad else 5, cls="slot" + (" flagged" if bad else ""), title="\n".join(lines))
    for w in scene.get("workstations", []):
        k = w.get("index")
        used = isinstance(k, int) and k <= stations_used
        got = box(w, "ws" + ("" if used else " unused"), f"{w.get('name', '')}" + ("" if used else " (unused by this plan)"))
        for part, cls in (("fixture", "fixture"), ("tray", "tray"), ("tool_rack", "rack")):
            if isinstance(w.get(part), dict):
                box(w[part], cls, w[part].get("name", part))
        rp = _xy((w.get("robot") or {}).get("position"))
        if rp:
            svg.circle(X(rp[0]), Y(rp[1]), 0.12 * scale, cls="robot",
                       title=f"{w['robot'].get('name', 'robot')}: {w['robot'].get('model', '')}")
        if got:
            left, top, bw, bh = got
            lacking = flagged_stations.get(k) if isinstance(k, int) else None
            label = f"WS {k}" + (" ✗" if lacking else "")
            if lacking:
                svg.rect(left - 3, top - 3, bw + 6, bh + 6, cls="ws-flag",
                         title=f"{w.get('name', '')} lacks {', '.join(lacking)}")
            if text_width(label, 11) <= bw:
                svg.text(left + bw / 2, top + bh + 16, label, size=11, anchor="middle", cls="bad" if lacking else "")
    # Paths: one curve per (slot, station, target), however many units travel it.
    seen: dict[tuple, dict[str, Any]] = {}
    for t in subtasks:
        if t.get("action") != "pick":
            continue
        a, b = _xy((t.get("from") or {}).get("position")), _xy((t.get("to") or {}).get("position"))
        if not (a and b):
            continue
        key = (a, b, t.get("station"), t.get("kind"))
        entry = seen.setdefault(key, {"items": [], "ids": []})
        entry["items"].append(str(t.get("item")))
        entry["ids"].append(str(t.get("id")))
    for (a, b, k, kind), entry in seen.items():
        ax, ay, bx, by = X(a[0]), Y(a[1]), X(b[0]), Y(b[1])
        # Bow the curve sideways so paths to neighbouring stations stay apart.
        cx, cy = (ax + bx) / 2 + (by - ay) * 0.12, (ay + by) / 2 - (bx - ax) * 0.12
        dash = " tool" if kind == "tool" else ""
        title = (f"station {k}: {kind} {', '.join(dict.fromkeys(entry['items']))} "
                 f"({', '.join(entry['ids'])})")
        svg.add(f'<path d="M{num(ax)} {num(ay)} Q{num(cx)} {num(cy)} {num(bx)} {num(by)}" '
                f'class="route {station_class(k if isinstance(k, int) else None)}{dash}" marker-end="url(#tip)">'
                f'<title>{esc(title)}</title></path>')
    for t in subtasks:
        if t.get("action") != "transfer":
            continue
        a, b = _xy((t.get("from") or {}).get("position")), _xy((t.get("to") or {}).get("position"))
        if a and b:
            svg.add(f'<path d="M{num(X(a[0]) + 6)} {num(Y(a[1]))} L{num(X(b[0]) - 6)} {num(Y(b[1]))}" class="transfer" '
                    f'marker-end="url(#tip)"><title>{esc(t.get("text") or t.get("id"))}</title></path>')
    # Missing resources: a red list under the view (they have no place in the scene).
    y = plot_h + 2 * pad + label_strip + 6
    for m in missing:
        label = f"✗ missing {m.get('kind', 'item')}: {m.get('item', '?')}"
        steps = m.get("steps") or []
        if steps:
            label += f" (step{'s' if len(steps) > 1 else ''} {', '.join(str(s) for s in steps)})"
        svg.rect(pad, y, text_width(label, 12) + 10, 18, cls="missing-box")
        svg.text(pad + 5, y + 13, label, size=12, cls="bad")
        y += 20
    return svg.render()


def overlaps(boxes: Sequence[tuple[float, float, float, float]]) -> list[tuple[int, int]]:
    """Pairs of boxes that overlap (used by the tests; boxes from `svg.text_box`)."""
    out = []
    order = sorted(range(len(boxes)), key=lambda i: boxes[i][0])
    for a_i, a in enumerate(order):
        la, ta, ra, ba = boxes[a]
        for b in order[a_i + 1:]:
            lb, tb, rb, bb = boxes[b]
            if lb >= ra:
                break
            if tb < ba and ta < bb:
                out.append((a, b))
    return out


__all__ = ["precedence_svg", "balance_svg", "gantt_svg", "scene_svg", "tool_loads", "station_class", "overlaps",
           "text_box"]
