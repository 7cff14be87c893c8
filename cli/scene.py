"""`assemplanner scene ...`: show, validate, locate, import, generate, load (see docs/scene.md)."""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any, List, Optional

import typer

from assemplanner.cli.common import EndpointOpt, JsonOpt, KbOpt, console, open_kb, print_json

scene_app = typer.Typer(help="Scene graphs: the rooms, shelves, workstations and stock a plan runs in.", no_args_is_help=True)

SceneOpt = typer.Option(
    None, "--scene",
    help="Scene file (Turtle). Default: $ASSEMPLANNER_SCENE, else the one file in DIR/scenes/ of --kb, else the packaged valve cell.",
    show_default=False,
)


def register(app: typer.Typer) -> None:
    app.add_typer(scene_app, name="scene")


_CONTROL = None


def escape(text: Any) -> str:
    """Scene text for the terminal: rich markup escaped, control characters shown, never sent."""
    import re

    from rich.markup import escape as markup_escape

    global _CONTROL
    if _CONTROL is None:
        _CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
    return markup_escape(_CONTROL.sub(lambda m: f"\\x{ord(m.group(0)):02x}" if ord(m.group(0)) < 256
                                      else f"\\u{ord(m.group(0)):04x}", str(text)))


def _fmt(v: Any) -> str:
    return "[" + ", ".join(f"{x:g}" for x in v) + "]"


def _qty(q: Optional[int]) -> str:
    return "?" if q is None else str(q)


# ---------------------------------------------------------------------------- show


@scene_app.command("show")
def show(scene: Optional[Path] = SceneOpt, kb: Optional[Path] = KbOpt, as_json: bool = JsonOpt) -> None:
    """Rooms, shelves, slots and what they hold; the workstations with fixture, tray, tool rack and robot."""
    from assemplanner.scene import load_scene

    sc = load_scene(scene, kb)
    if as_json:
        print_json(sc.to_dict())
        return
    from rich.table import Table
    from rich.tree import Tree

    tree = Tree(f"[bold]scene {escape(sc.name)}[/] — {escape(sc.title)} [dim]({escape(sc.source)})[/]")
    held: dict[str, list] = {}
    for st in sc.stock:
        held.setdefault(st.slot, []).append(st)
    for room in sc.rooms:
        r = tree.add(f"[bold]{escape(room.name)}[/] [dim]{escape(room.id)} at {_fmt(room.position)}, size {_fmt(room.size)}[/]")
        for shelf in (s for s in sc.shelves if s.room == room.id):
            sh = r.add(f"[bold]{escape(shelf.name)}[/] [dim]{escape(shelf.id)} at {_fmt(shelf.position)}[/]")
            for slot in (s for s in sc.slots if s.shelf == shelf.id):
                items = held.get(slot.id, [])
                what = "; ".join(
                    f"{st.kind} [green]{escape(st.item)}[/]" + (f" ({escape(st.name)})" if st.name and st.name != st.item else "")
                    + f" × {_qty(st.quantity)}" for st in items) or "[dim]empty[/]"
                sh.add(f"{escape(slot.id)} [dim]level {slot.level} at {_fmt(slot.position)}[/]: {what}")
    out = console()
    out.print(tree)
    table = Table(title=f"{len(sc.workstations)} workstations", title_justify="left")
    for col in ("#", "workstation", "position", "fixture", "tray", "tool rack", "robot"):
        table.add_column(col, overflow="fold")
    for w in sc.workstations:
        def box(b):
            return _fmt(b.top) if b is not None else "-"
        robot = f"{escape(w.robot.name)} ({escape(w.robot.model)}) at {_fmt(w.robot.position)}, yaw {w.robot.yaw:g}°" if w.robot else "-"
        table.add_row(str(w.index), escape(w.name), _fmt(w.position), box(w.fixture), box(w.tray), box(w.tool_rack), robot)
    out.print(table)
    tools = sum(1 for s in sc.stock if s.kind == "tool")
    out.print(f"{len(sc.rooms)} rooms, {len(sc.shelves)} shelves, {len(sc.slots)} slots; stock of {tools} tools and "
              f"{len(sc.stock) - tools} parts. Positions in metres (fixture, tray, rack: the top face items rest on).")


# ---------------------------------------------------------------------------- validate


@scene_app.command("validate")
def validate(
    product: Optional[List[str]] = typer.Option(None, "--product", "-p", help="Check this product only (repeatable). Default: the scene itself and every product of the KB.", show_default=False),
    quantity: int = typer.Option(1, "--quantity", "-n", min=1, help="Units of the product the scene must stock parts for."),
    scene: Optional[Path] = SceneOpt,
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """What the product needs that the scene lacks (exit 1 when anything is missing)."""
    from assemplanner.plan.scenes import catalogue, check_product, load_products, unknown_stock
    from assemplanner.scene import load_scene
    from assemplanner.scene.checks import consistency

    sc = load_scene(scene, kb)
    with open_kb(kb, endpoint) as store:
        products = load_products(store, product)
    findings = [] if product else consistency(sc)
    checks = [check_product(p, sc, quantity) for p in products]
    strangers = [] if product else unknown_stock(sc, catalogue(products))
    errors = [f for f in findings if f.level == "error"]
    ok = not errors and all(not c.missing for c in checks)
    if as_json:
        print_json({"scene": sc.name, "source": sc.source, "ok": ok, "findings": [f.to_dict() for f in findings],
                    "products": [c.to_dict() for c in checks], "unknown_stock": strangers})
    else:
        from rich.table import Table

        out = console()
        for f in findings:
            style = "bold red" if f.level == "error" else "yellow"
            out.print(f"[{style}]{f.level}:[/] {escape(f.message)}")
        for s in strangers:
            out.print(f"[yellow]warning:[/] {s['kind']} {escape(s['item'])} in {escape(s['slot'])} is used by no product of the knowledge base")
        short = [c for c in checks if c.missing]
        if short:
            table = Table(title=f"What scene {sc.name} lacks", title_justify="left")
            for col in ("product", "kind", "item", "name", "needed by steps", "needed", "in the scene"):
                table.add_column(col, overflow="fold")
            for c in short:
                for m in c.missing:
                    name = c.names.get(m.item, "")
                    table.add_row(c.product, m.kind, escape(m.item), escape(name if name != m.item else ""),
                                  ", ".join(map(str, m.steps)), f"{m.needed:g}", str(m.available))
            out.print(table)
        fine = [c.product for c in checks if not c.missing]
        unknown = sorted({i for c in checks for i in c.unknown_quantity})
        if fine:
            listed = ", ".join(fine[:12]) + (f" and {len(fine) - 12} more" if len(fine) > 12 else "")
            out.print(f"[green]ok:[/] scene {escape(sc.name)} holds every tool and part of {escape(listed)}"
                      + (f" (× {quantity})" if quantity > 1 else ""))
        if unknown:
            out.print(f"[dim]quantity unknown in the scene (assumed enough): {escape(', '.join(unknown[:10]))}"
                      + (" ..." if len(unknown) > 10 else "") + "[/]")
        if not ok:
            n = sum(len(c.missing) for c in checks)
            text = f"{n} missing item(s) in {len(short)} product(s)"
            if not product:
                text += f", {len(errors)} error(s) in the scene"
            out.print(f"[bold red]{text}[/]")
    if not ok:
        raise typer.Exit(1)


# ---------------------------------------------------------------------------- locate


@scene_app.command("locate")
def locate(
    item: str = typer.Argument(..., help="A part number (p201) or a tool name (pressing tool); case and spacing do not matter.", show_default=False),
    scene: Optional[Path] = SceneOpt,
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Where the scene stores ITEM: room, shelf, slot, position and quantity."""
    from assemplanner.errors import CheckFailed, InputError
    from assemplanner.scene import load_scene
    from assemplanner.scene.model import item_key

    sc = load_scene(scene, kb)
    found = sc.locate(item)
    by_name = False
    if not found:
        # A part's name ("valve seat") names its part number when exactly one item carries it.
        named = list(dict.fromkeys(st.item for st in sc.stock if st.name and item_key(st.name) == item_key(item)))
        if len(named) > 1:
            raise InputError(f"{item!r} is the name of {len(named)} parts in scene {sc.name}: {', '.join(named)}; "
                             "locate one by its part number", "ITEM")
        if named:
            found, by_name = sc.locate(named[0]), True
    if not found:
        from assemplanner.plan.scenes import catalogue, load_products

        with open_kb(kb, endpoint) as store:
            entries = catalogue(load_products(store))
        known = [e for e in entries if item_key(e.item) == item_key(item)]
        if known:
            e = known[0]
            users = sorted({p for k in known for p in k.products})
            raise CheckFailed(f"the scene {sc.name} holds no {e.kind} {e.item} (the knowledge base has it: used by "
                              f"{', '.join(users[:8])}{' ...' if len(users) > 8 else ''})", sc.source)
        pool = {item_key(x): x for x in [*sc.items(), *(e.item for e in entries), *(e.name for e in entries)]}
        near = [pool[k] for k in difflib.get_close_matches(item_key(item), list(pool), n=5, cutoff=0.5)]
        hint = f"; near matches: {', '.join(near)}" if near else ""
        raise InputError(f"no part number or tool named {item!r} in the scene {sc.name} or the knowledge base{hint}", "ITEM")
    first = found[0]
    data = first.to_dict()
    stock_name = next((st.name for st in sc.stock if st.item == first.item and st.name), "")
    data.update({"name": stock_name, "scene": sc.name, "matched_by": "name" if by_name else "item",
                 "total_quantity": sc.quantity(first.item, first.kind),
                 "locations": [loc.to_dict() for loc in found]})
    if as_json:
        print_json(data)
        return

    out = console()
    label = f"{first.kind} [green]{escape(first.item)}[/]" + (f" ({escape(stock_name)})" if stock_name else "")
    for loc in found:
        out.print(f"{label}: {escape(loc.room)} / {escape(loc.shelf)} / {escape(loc.slot)} at {_fmt(loc.position)}, "
                  f"quantity {_qty(loc.quantity)}")


# ---------------------------------------------------------------------------- import


@scene_app.command("import")
def import_(
    file: Path = typer.Argument(..., help="The paper's scene layout (node-link JSON: rooms, shelves, items, located_in edges).", show_default=False),
    output: Optional[Path] = typer.Option(None, "--output", "-o", help="Write the imported scene here (Turtle).", show_default=False),
    stations: int = typer.Option(5, "--stations", "-m", min=0, help="Workstations to add (the paper's file has none)."),
    name: Optional[str] = typer.Option(None, "--name", help="Scene name (default: the file's stem).", show_default=False),
    product: Optional[List[str]] = typer.Option(None, "--product", "-p", help="Map against these products only (repeatable). Default: every product of the KB.", show_default=False),
    synonyms: Optional[List[Path]] = typer.Option(None, "--synonyms", help="More synonyms (JSON, the layout of the packaged synonyms.json; repeatable).", show_default=False),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Import a scene layout, mapping its item names to the KB's tools and parts; prints the mapping report."""
    import os

    from assemplanner.plan.scenes import catalogue, load_products
    from assemplanner.scene.importer import KB_SYNONYMS, import_file, load_synonyms
    from assemplanner.scene.rdf import write

    extra = []
    kb_dir = kb or (Path(os.environ["ASSEMPLANNER_KB"]) if os.environ.get("ASSEMPLANNER_KB") else None)
    if kb_dir is not None and (Path(kb_dir) / KB_SYNONYMS).is_file():
        extra.append(Path(kb_dir) / KB_SYNONYMS)
    table = load_synonyms([*extra, *(synonyms or [])])
    with open_kb(kb, endpoint) as store:
        entries = catalogue(load_products(store, product))
    sc, report = import_file(file, entries, name=name or _scene_name(file), stations=stations, synonyms=table)
    if output is not None:
        write(sc, output)
        sc.source = str(output)
    data = report.to_dict()
    data["output"] = str(output) if output is not None else None
    data["stock"] = len(sc.stock)
    if as_json:
        print_json(data)
        return
    from rich.table import Table

    out = console()

    def where(e):
        return "; ".join(f"{loc['room']} / {loc['shelf']}" for loc in e["locations"]) or "-"

    t = Table(title=f"Mapped: {len(report.mapped)}", title_justify="left")
    for col in ("node", "name", "kind", "KB item", "by", "where"):
        t.add_column(col, overflow="fold")
    for e in report.mapped:
        t.add_row(escape(e["node"]), escape(e["name"]), e["kind"], f"[green]{escape(e['item'])}[/]", e["by"], escape(where(e)))
    out.print(t)
    if report.ambiguous:
        t = Table(title=f"Ambiguous (not stocked): {len(report.ambiguous)}", title_justify="left")
        for col in ("node", "name", "kind", "candidates", "where"):
            t.add_column(col, overflow="fold")
        for e in report.ambiguous:
            cands = ", ".join(c["item"] + (f" ({'/'.join(c['products'][:3])})" if c["products"] else "") for c in e["candidates"])
            t.add_row(escape(e["node"]), escape(e["name"]), e["kind"], escape(cands), escape(where(e)))
        out.print(t)
    if report.unmapped:
        t = Table(title=f"Unmapped (not stocked): {len(report.unmapped)}", title_justify="left")
        for col in ("node", "name", "kind", "near names in the KB (not used)", "where"):
            t.add_column(col, overflow="fold")
        for e in report.unmapped:
            t.add_row(escape(e["node"]), escape(e["name"]), e["kind"], escape(", ".join(e["near"])) or "-", escape(where(e)))
        out.print(t)
    for r in report.renamed:
        out.print(f"[dim]room {escape(r['node'])}: {escape(r['name'])!s} is repeated; named {escape(r['as'])}[/]")
    for n in report.notes:
        out.print(f"[dim]note: {escape(n)}[/]")
    dest = f"; written to {escape(str(output))}" if output is not None else " (not written: pass -o FILE.ttl)"
    out.print(f"scene {escape(sc.name)}: {len(sc.rooms)} rooms, {len(sc.shelves)} shelves, {len(sc.stock)} items stocked, "
              f"{stations} workstations, quantities unknown{dest}")


def _scene_name(path: Path) -> str:
    import re

    return re.sub(r"[^A-Za-z0-9_.-]+", "_", Path(path).stem).strip("_") or "imported"


# ---------------------------------------------------------------------------- generate


@scene_app.command("generate")
def generate(
    stations: int = typer.Option(..., "--stations", "-m", min=1, help="Workstations in the line.", show_default=False),
    output: Optional[Path] = typer.Option(None, "--output", "-o", help="Write the scene here (Turtle; default: stdout).", show_default=False),
    product: Optional[List[str]] = typer.Option(None, "--product", "-p", help="Lay out for these products (repeatable). Default: every product of the KB.", show_default=False),
    name: str = typer.Option("generated", "--name", help="Scene name."),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Lay out a scene that holds every tool and part of the KB's products (deterministic)."""
    import sys

    from assemplanner.plan.scenes import PART_STOCK, generate_scene, load_products
    from assemplanner.scene.rdf import to_turtle, write

    with open_kb(kb, endpoint) as store:
        products = load_products(store, product)
    sc = generate_scene(products, stations, name=name)
    if output is not None:
        write(sc, output)
    elif not as_json:
        sys.stdout.write(to_turtle(sc))
        return
    tools = sum(1 for s in sc.stock if s.kind == "tool")
    summary = {"scene": sc.name, "output": str(output) if output is not None else None, "stations": stations,
               "products": [p.id for p in products], "rooms": len(sc.rooms), "shelves": len(sc.shelves),
               "tools": tools, "parts": len(sc.stock) - tools, "part_stock": PART_STOCK, "tool_copies": stations}
    if as_json:
        if output is None:
            summary["scene_data"] = sc.to_dict()
        print_json(summary)
        return
    console().print(f"scene {sc.name}: {len(products)} products, {tools} tools and {len(sc.stock) - tools} parts in "
                    f"{len(sc.rooms)} rooms on {len(sc.shelves)} shelves, {stations} workstations; written to {output}")


# ---------------------------------------------------------------------------- load


@scene_app.command("load")
def load(
    file: Optional[Path] = typer.Argument(None, help="Scene file (Turtle). Default: the scene the options name (see --scene).", show_default=False),
    scene: Optional[Path] = SceneOpt,
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Write the scene into the knowledge-base store as its own named graph (one transaction; replaces it)."""
    from assemplanner.plan.scenes import load_into
    from assemplanner.scene import load_scene

    sc = load_scene(file or scene, kb)
    # Opening for reading first builds a new folder's store from its documents (a store first
    # opened for writing would start empty and never be seeded).
    with open_kb(kb, endpoint):
        pass
    with open_kb(kb, endpoint, write=True) as store:
        info = load_into(store, sc)
    if as_json:
        print_json(info)
        return
    console().print(f"scene {sc.name} ({info['triples']} triples) loaded into {info['location']} as graph <{info['graph']}>")
