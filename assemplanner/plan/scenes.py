"""Scenes for knowledge-base products: generated layouts and the paper's imported scene.

Glue between the knowledge layer (which tools and parts products need) and the scene layer
(which knows nothing of products). Owned by the scene engineer; see `scene generate` and
`scene import`.
"""

from __future__ import annotations

from typing import Sequence

from assemplanner.knowledge.model import Product
from assemplanner.plan.resources import needs
from assemplanner.scene.layout import Item, lay_out
from assemplanner.scene.model import Scene, item_key

# Units of each part a generated scene stocks; tools get one copy per workstation, so a
# generated scene never limits the balance.
PART_STOCK = 100


def generate_scene(products: Sequence[Product], stations: int, name: str = "generated", title: str = "") -> Scene:
    """A storage cell that holds every tool and part of `products` (deterministic)."""
    items: dict[str, Item] = {}
    for product in products:
        for need in needs(product):
            key = (need.kind, item_key(need.item))
            if key not in items:
                qty = stations if need.kind == "tool" or not need.consumed else PART_STOCK
                items[key] = Item(need.item, need.kind, qty, need.name if need.kind == "part" else "")
    ids = ", ".join(p.id for p in products[:5]) + (" ..." if len(products) > 5 else "")
    return lay_out(name, title or f"Generated cell for {ids}: {stations} workstations", stations, list(items.values()))
