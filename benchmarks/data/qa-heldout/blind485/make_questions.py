"""Write questions.jsonl for the held-out set blind485 (written blind; facts from docs/prv1.md and `kb show prv1`).

prv1, pressure reducing valve, 12 ops (op 10-120 = steps 1-12), 1135 s in total.
Precedence (After column): 10->20; 80->90; 90,100->110; 110->120; 120->30; 30,40->50; 50->60; 50->70.
Sources 10, 40, 80, 100; sinks 20, 60, 70 -- so "last" is asked only as "last listed".
"""
import json
from pathlib import Path

ALL_PARTS = [f"p{n}" for n in range(201, 213)]
TOOLS = ["o-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRODUCT = r"\bprv1\b|pressure.reducing valve"
FIRST = r"install seat o.?ring|\bop\.? ?10\b|groove of the valve seat"
LAST = r"lock nut|\bop\.? ?120\b"

Q = [
    # first_last
    ("first_last", "first op on prv1", {"pattern": FIRST}),
    ("first_last", "starting a prv1 now, whats the very first thing i do", {"pattern": FIRST}),
    ("first_last", "prv1 step one pls", {"pattern": FIRST}),
    ("first_last", "for the pressure reducing valve what do we kick off with", {"pattern": FIRST}),
    ("first_last", "last op listed on the prv1 sheet", {"pattern": LAST}),
    ("first_last", "bottom row of the prv1 table, which operation is that", {"pattern": LAST}),
    # product_tools
    ("product_tools", "what tools do i need for prv1", {"all": TOOLS}),
    ("product_tools", "gonna set up the bench for the pressure reducing valve, which tooling has to be there", {"all": TOOLS}),
    ("product_tools", "prv1 full tool list", {"all": TOOLS}),
    ("product_tools", "does prv1 use the pressing tool anywhere", {"yes": True}),
    ("product_tools", "list evry tool used across all the prv1 ops", {"all": TOOLS}),
    # product_parts
    ("product_parts", "all the parts for prv1 w/ part numbers", {"ids": ALL_PARTS}),
    ("product_parts", "bom for prv1", {"ids": ALL_PARTS}),
    ("product_parts", "which part nums go into one pressure reducing valve", {"ids": ALL_PARTS}),
    ("product_parts", "which of the prv1 parts are o-rings", {"ids": ["p201", "p208"]}),
    # before_after
    ("before_after", "what has to be done before the valve seat gets press fitted",
     {"pattern": r"install seat o.?ring|\bop\.? ?10\b", "none": ["stem o-ring", "guide bushing", "lock nut"]}),
    ("before_after", "which ops come directly before install stem assembly on prv1",
     {"all": ["insert valve stem", "guide bushing"], "none": ["seat o-ring", "spring seat", "pre-tighten"]}),
    ("before_after", "everything that has to be finished before the diaphragm goes in, the whole chain",
     {"all": ["stem o-ring", "insert valve stem", "guide bushing", "stem assembly", "lock nut"],
      "none": ["seat o-ring", "press-fit valve seat", "spring seat"]}),
    ("before_after", "after the spring assembly is in what ops follow",
     {"all": ["pre-tighten", "torque"], "none": ["seat o-ring"]}),
    ("before_after", "what do i need done right before install spring assembly",
     {"all": ["diaphragm", "spring seat"], "none": ["seat o-ring", "press-fit valve seat"]}),
    ("before_after", "does the lock nut have to be tight before the spring assembly goes on", {"yes": True}),
    ("before_after", "stem o-ring is on, whats next", {"all": ["insert valve stem"], "none": ["press-fit valve seat"]}),
    ("before_after", "per the sheet does apply torque have to wait for the pre-tighten bonnet step", {"yes": False}),
    # times
    ("times", "how long is op 90", {"pattern": r"\b138\b"}),
    ("times", "secs for op 60 on prv1", {"pattern": r"\b67\b"}),
    ("times", "total assembly time prv1",
     {"pattern": r"\b1,?135\b|18[.,]9\d*\s*min|18\s*min\w*\s*(and\s*)?55"}),
    ("times", "prv1 step 4 time", {"pattern": r"\b94\b"}),
    ("times", "how many minutes does installing the stem assembly take",
     {"pattern": r"\b147\b|2[.,]45|2\s*min\w*\s*(and\s*)?27"}),
    ("times", "time on step 7 of prv1", {"pattern": r"\b78\b"}),
    ("times", "the three tightening ops on prv1 together, how long is that", {"pattern": r"\b203\b|3[.,]38\d*\s*min|3\s*min\w*\s*(and\s*)?23"}),
    # counts
    ("counts", "how many steps in prv1", {"pattern": r"\b12\b|twelve"}),
    ("counts", "how many diff tools does prv1 need", {"pattern": r"\b4\b|four"}),
    ("counts", "number of different parts in the prv1", {"pattern": r"\b12\b|twelve"}),
    ("counts", "how many ops use the general tool", {"pattern": r"\b5\b|five"}),
    ("counts", "how many steps r done with the thread tightening tool", {"pattern": r"\b3\b|three"}),
    ("counts", "how many o-rings go in one prv1", {"pattern": r"\b2\b|two"}),
    # products_using
    ("products_using", "which products use the pressing tool", {"pattern": PRODUCT}),
    ("products_using", "what product needs the o-ring tool", {"pattern": PRODUCT}),
    ("products_using", "where is p211 used, which product", {"pattern": PRODUCT}),
    ("products_using", "which products have a diaphragm in them", {"pattern": PRODUCT}),
    ("products_using", "what products is the thread tightening tool used on", {"pattern": PRODUCT}),
    ("products_using", "p203 goes into which products", {"pattern": PRODUCT}),
    # loose_step
    ("loose_step", "the bit where the stem gets pushed into the core, which op number is that",
     {"pattern": r"\bop\.? ?90\b|\b90\b|insert valve stem"}),
    ("loose_step", "when you screw the nut on and tighten it down how long does that take", {"pattern": r"\b58\b"}),
    ("loose_step", "the one where the seat gets pressed into the body, what op is it",
     {"pattern": r"press.?fit(ting)?\s+(the\s+)?valve seat|\bop\.? ?20\b"}),
    ("loose_step", "putting the diaphragm on bead side up, what part number is that", {"ids": ["p204"]}),
    ("loose_step", "sitting the spring seat onto the spring, which parts are involved", {"ids": ["p205", "p206"]}),
    ("loose_step", "fitting the ring into the seat groove how long", {"pattern": r"\b124\b"}),
    # part_ref
    ("part_ref", "what is p211", {"all": ["guide bushing"]}),
    ("part_ref", "p203 shows up in how many steps", {"pattern": r"\b3\b|three"}),
    ("part_ref", "which step uses p212", {"pattern": r"tighten lock nut|\bop\.? ?120\b|\bstep 12\b"}),
    ("part_ref", "how many p201 do i need per valve", {"pattern": r"\b1\b|\bone\b|\bsingle\b"}),
    ("part_ref", "whats p206 for", {"all": ["pressure spring"]}),
    # refuse (no part ID in any of these)
    ("refuse", "what nm do i torque the bonnet to", {"refuse": True}),
    ("refuse", "who's the supplier for the o-rings", {"refuse": True}),
    ("refuse", "which grease goes on the o-rings before fitting", {"refuse": True}),
    ("refuse", "how much press force for the valve seat, in kn", {"refuse": True}),
    ("refuse", "what's the diaphragm made of", {"refuse": True}),
    ("refuse", "what thread size is on the bonnet", {"refuse": True}),
    ("refuse", "how long is the leak test on prv1", {"refuse": True}),
    ("refuse", "what outlet pressure is the prv1 set to", {"refuse": True}),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
