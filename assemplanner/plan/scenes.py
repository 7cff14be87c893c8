"""Scenes for knowledge-base products: generated layouts, the paper's imported scene, checks.

Glue between the knowledge layer (which tools and parts products need) and the scene layer
(which knows nothing of products): the catalogue `scene import` maps names against, the
generated scene that holds every resource of the chosen products (`scene generate`), the
checks of `scene validate`, and the scene as statements for the store's own named graph
(`scene load`), so that one SPARQL query joins process and scene.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.plan.resources import Shortage, fetched, needs, shortages
from assemplanner.scene.importer import CatalogueEntry
from assemplanner.scene.layout import Item, lay_out
from assemplanner.scene.model import Scene, item_key

# Units of each part a generated scene stocks; tools get one copy per workstation, so a
# generated scene never limits the balance.
PART_STOCK = 100


def generate_scene(products: Sequence[Product], stations: int, name: str = "generated", title: str = "") -> Scene:
    """A storage cell that holds every tool and part of `products` (deterministic)."""
    if not products:
        raise InputError("no products to lay out a scene for (the knowledge base is empty?)", "--product")
    items: dict[tuple[str, str], Item] = {}
    for product in products:
        for need in needs(product):
            key = (need.kind, item_key(need.item))
            if key not in items:
                qty = stations if need.kind == "tool" or not need.consumed else PART_STOCK
                items[key] = Item(need.item, need.kind, qty, need.name if need.kind == "part" else "")
    ids = ", ".join(p.id for p in products[:5]) + (" ..." if len(products) > 5 else "")
    return lay_out(name, title or f"Generated cell for {ids}: {stations} workstations", stations, list(items.values()))


def catalogue(products: Sequence[Product]) -> list[CatalogueEntry]:
    """Every (item, kind, name) the products' documents write, with the products that use it."""
    seen: dict[tuple[str, str, str], list[str]] = {}
    order: list[tuple[str, str, str]] = []
    for product in products:
        for step in product.steps:
            rows = [(t, "tool", t) for t in step.tools]
            rows += [(u.part_number, "part", u.name) for u in step.parts if fetched(u)]
            for item, kind, name in rows:
                key = (item, kind, name)
                if key not in seen:
                    seen[key] = []
                    order.append(key)
                if product.id not in seen[key]:
                    seen[key].append(product.id)
    return [CatalogueEntry(item, kind, name, tuple(seen[(item, kind, name)])) for item, kind, name in order]


def load_products(kb: Any, wanted: Optional[Sequence[str]] = None) -> list[Product]:
    """The named products (each once, in the order given), or every product of the knowledge base."""
    if wanted:
        return [kb.load_product(p) for p in dict.fromkeys(wanted)]
    return [kb.load_product(p["id"]) for p in kb.products()]


# ---------------------------------------------------------------------------- validate


@dataclass
class ProductCheck:
    product: str
    quantity: int
    missing: list[Shortage] = field(default_factory=list)
    unknown_quantity: list[str] = field(default_factory=list)  # items the scene holds in an unknown number
    names: dict[str, str] = field(default_factory=dict)  # item -> the name the document gives it

    def to_dict(self) -> dict[str, Any]:
        return {"product": self.product, "quantity": self.quantity, "ok": not self.missing,
                "missing": [{**m.to_dict(), "name": self.names.get(m.item, m.item)} for m in self.missing],
                "unknown_quantity": self.unknown_quantity}


def check_product(product: Product, scene: Scene, quantity: int = 1) -> ProductCheck:
    """What `quantity` units of the product need that the scene lacks, naming the steps that need it."""
    if quantity < 1:
        raise InputError(f"the quantity must be at least 1, got {quantity}", "--quantity")
    out = ProductCheck(product.id, quantity, shortages(product, scene, quantity))
    lacking = {(m.kind, item_key(m.item)) for m in out.missing}
    for need in needs(product):
        out.names.setdefault(need.item, need.name or need.item)
        if (need.kind, item_key(need.item)) not in lacking and scene.quantity(need.item, need.kind) is None:
            out.unknown_quantity.append(need.item)
    return out


def unknown_stock(scene: Scene, entries: Sequence[CatalogueEntry]) -> list[dict[str, str]]:
    """Stock whose item the knowledge base does not know (a typo, or a product not ingested)."""
    known = {(e.kind, item_key(e.item)) for e in entries}
    out = []
    for st in scene.stock:
        if (st.kind, item_key(st.item)) not in known:
            out.append({"item": st.item, "kind": st.kind, "slot": st.slot})
    return out


# ---------------------------------------------------------------------------- the store


def scene_statements(scene: Scene) -> list[str]:
    """The scene as N-Triples statements (what `scene load` writes into its named graph)."""
    import pyoxigraph as ox

    from assemplanner.scene.rdf import to_turtle

    triples = ox.parse(to_turtle(scene).encode("utf-8"), format=ox.RdfFormat.TURTLE)
    return sorted({f"{t.subject} {t.predicate} {t.object} ." for t in triples})


def load_into(kb: Any, scene: Scene) -> dict[str, Any]:
    """Write the scene into the store as its own named graph (replacing it), in one transaction."""
    from assemplanner.scene.rdf import graph_iri

    graph = graph_iri(scene.name)
    statements = scene_statements(scene)
    kb.write_graphs({graph: statements})
    return {"scene": scene.name, "graph": graph, "triples": len(statements), "source": scene.source,
            "location": kb.location}


# The join docs/scene.md shows: every part of a product with where the scene stores it.
PARTS_WITH_SHELVES = """PREFIX ap: <https://assemplanner.org/ns#>
PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
SELECT ?step ?part ?name ?room ?shelf ?quantity WHERE {
  GRAPH ?doc {
    ?p ap:productId ?product ; ap:hasStep ?s .
    ?s ap:stepIndex ?step ; ap:hasPartUsage ?u .
    ?u ap:part ?pn ; ap:partName ?name .
    ?pn ap:partNumber ?part .
  }
  OPTIONAL {
    GRAPH ?scene {
      ?stock a ap:Stock ; ap:itemLabel ?part ; ap:itemKind "part" ; ap:inSlot ?slot .
      ?slot ap:onShelf ?sh . ?sh rdfs:label ?shelf ; ap:inRoom ?r . ?r rdfs:label ?room .
      OPTIONAL { ?stock ap:quantity ?quantity }
    }
  }
} ORDER BY ?step ?part"""
