"""What a product's process needs from the scene, and what a scene lacks for it.

The step from a knowledge-base product to physical resources belongs here, in the layer that
knows both the process (assemplanner.knowledge) and the scene (assemplanner.scene).

Which part usages are fetched: a usage with a part number whose role is not `product` (the
product itself is the work piece) and that is not "the previous step assembly". Parts whose
role is `tooling` (a bottoming tooling, an inspection plate) are fixtures: like tools they go
to every station that uses them and are not consumed. Every other part is consumed: one
fetch per unit of product, at the station of its first use.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.knowledge.model import PartUsage, Product
from assemplanner.scene.model import Scene, item_key


@dataclass
class Need:
    """One tool or part the process needs."""

    item: str  # part number or tool name, as the KB writes it
    kind: str  # part | tool
    consumed: bool  # True: fetched once per unit (assembly parts); False: once per station (tools, tooling)
    quantity: float  # units per unit of product (consumed parts); 1 for tools and tooling
    steps: list[int] = field(default_factory=list)  # steps that use it
    name: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"item": self.item, "kind": self.kind, "consumed": self.consumed, "quantity": _num(self.quantity),
                "steps": list(self.steps), "name": self.name}


def fetched(usage: PartUsage) -> bool:
    return bool(usage.part_number) and usage.role != "product" and not usage.previous_assembly


def step_tools(product: Product, index: int) -> list[str]:
    """Tools and tooling parts a step needs at its station (items fetched per station)."""
    step = next(s for s in product.steps if s.index == index)
    return list(dict.fromkeys(step.tools + [u.part_number for u in step.parts if fetched(u) and u.role == "tooling"]))


def needs(product: Product) -> list[Need]:
    """Every tool and fetched part of the product, tools first, in order of first use in the document."""
    tools: dict[str, Need] = {}
    parts: dict[str, Need] = {}
    for step in product.steps:
        for tool in step.tools:
            need = tools.setdefault(item_key(tool), Need(tool, "tool", False, 1, name=tool))
            if step.index not in need.steps:
                need.steps.append(step.index)
        for usage in step.parts:
            if not fetched(usage):
                continue
            tooling = usage.role == "tooling"
            key = item_key(usage.part_number)
            qty = usage.quantity if usage.quantity else 1
            need = parts.get(key)
            if need is None:
                need = parts[key] = Need(usage.part_number, "part", not tooling, qty if not tooling else 1, name=usage.name)
            elif tooling and need.consumed:
                need.consumed = False  # a part that is tooling anywhere is a fixture everywhere
            if step.index not in need.steps:
                need.steps.append(step.index)
                # A part named in several steps is one physical part reused (the work piece
                # carries it on): the quantity is the largest a single step asks for.
                need.quantity = max(need.quantity, qty) if need.consumed else 1
    return list(tools.values()) + list(parts.values())


@dataclass
class Shortage:
    """A need the scene cannot meet: absent, or in fewer units than one plan needs."""

    item: str
    kind: str
    steps: list[int]
    needed: float
    available: Optional[int]  # 0 = the scene does not hold it
    reason: str

    def to_dict(self) -> dict[str, Any]:
        return {"item": self.item, "kind": self.kind, "steps": list(self.steps), "needed": _num(self.needed),
                "available": self.available, "reason": self.reason}


def shortages(product: Product, scene: Scene, quantity: int = 1) -> list[Shortage]:
    """What the scene lacks to build `quantity` units of the product.

    Tools are checked for presence only here (how many copies a plan needs depends on the
    balance; the planner limits the balance to the copies there are). Consumed parts need
    quantity x units; a slot whose count is unknown (None) satisfies any need and is reported
    as an assumption by the planner, not here.
    """
    out = []
    for need in needs(product):
        available = scene.quantity(need.item, need.kind)
        if available == 0:
            out.append(Shortage(need.item, need.kind, need.steps, need.quantity * (quantity if need.consumed else 1), 0,
                                f"the scene {scene.name} holds no {need.kind} {need.item}"))
            continue
        if need.consumed and available is not None and available < need.quantity * quantity:
            out.append(Shortage(need.item, need.kind, need.steps, need.quantity * quantity, available,
                                f"the scene holds {available} of part {need.item}; {_num(need.quantity * quantity)} "
                                f"are needed for {quantity} unit(s)"))
    return out


def _num(v: float) -> float | int:
    return int(v) if float(v).is_integer() else v
