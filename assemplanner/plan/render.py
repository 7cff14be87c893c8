"""A plan as a printable work instruction (Markdown): `plan --markdown`."""

from __future__ import annotations

from typing import Any


def markdown(plan: dict[str, Any]) -> str:
    lines = [f"# Work instruction: {plan['product_kind']} {plan['product']}", ""]
    lines.append(f"Instruction: {plan['instruction']}  ")
    lines.append(f"Status: **{plan['status']}**; {plan['quantity']} unit(s); cycle time {plan['cycle_time']} s"
                 + (" (proven optimal)" if plan.get("optimal") else "") + f"; {len(plan['stations'])} stations.")
    lines.append("")
    for m in plan.get("missing") or []:
        lines.append(f"- **Missing** {m['kind']} {m['item']} (steps {', '.join(map(str, m['steps']))}): {m['reason']}")
    for c in plan.get("conflicts") or []:
        lines.append(f"- Conflict: {c}")
    for a in plan.get("assumptions") or []:
        lines.append(f"- Assumption: {a}")
    for st in plan["stations"]:
        lines += ["", f"## Station {st['index']}" + (f" — {st['workstation']}" if st.get("workstation") else ""), "",
                  f"Steps {', '.join(map(str, st['steps']))}; load {st['load']} s; tools: {', '.join(st['tools']) or 'none'}.", "",
                  "| # | action | item | from | to | text |", "|---|---|---|---|---|---|"]
        for s in plan["subtasks"]:
            if s["station"] != st["index"]:
                continue
            src = s.get("from") or {}
            origin = f"{src.get('shelf')}, {src.get('room')}" if "shelf" in src else ""
            to = s.get("to") or {}
            text = str(s["text"]).replace("|", "\\|")
            lines.append(f"| {s['id']} | {s['action']} | {s.get('item') or ''} | {origin} | {to.get('target', '')} | {text} |")
    return "\n".join(lines) + "\n"
