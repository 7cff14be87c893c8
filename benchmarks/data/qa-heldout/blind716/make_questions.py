"""Write questions.jsonl of the blind716 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A whole-word pattern: every product in yes named, none in no."""
    return "(?s)^" + "".join(f"(?=.*\\b{p}\\b)" for p in yes) + "".join(f"(?!.*\\b{p}\\b)" for p in no)


DTL4_TOOLS = ["lever fixture", "bushing press", "grease brush", "spring hook", "hex key 3 mm", "torque wrench"]
SCB8_TOOLS = ["collar nest", "barrel nut driver", "washer jig", "grease brush", "hex key 4 mm", "torque wrench",
              "label applicator", "magnifier lamp"]
DUL6_TOOLS = ["lever fixture", "bushing press", "hex key 2.5 mm", "torx driver T10", "torque wrench", "stroke gauge"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on the dtl4", {"all": ["Fix lever body"]}),
    ("first_last", "last op on dtl4 thumb lever?", {"all": ["Check lever return"]}),
    ("first_last", "scb8 starts with wat", {"all": ["Load clamp collar"]}),
    ("first_last", "final step for the seat clamp bolt", {"all": ["Final inspection"]}),
    ("first_last", "under bar lever dul6, where do i start", {"all": ["Set lever base"]}),
    ("first_last", "what do we finish the dul6 with", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "tools needed for dtl4", {"all": DTL4_TOOLS}),
    ("product_tools", "what tools do i need at the bench to build scb8", {"all": SCB8_TOOLS}),
    ("product_tools", "list every tool for the under-bar lever", {"all": DUL6_TOOLS}),
    ("product_tools", "does dul6 need a torque wrench at all", {"yes": True}),
    ("product_tools", "do i need the grease brush for dul6", {"yes": False}),
    # product_parts
    ("product_parts", "parts list dtl4 pls",
     {"ids": ["p17280", "p17281", "p17282", "p17284", "p17285", "p17286", "p17287", "p17292"]}),
    ("product_parts", "which parts go into a scb8",
     {"ids": ["p17288", "p17289", "p17290", "p17291", "p17292", "p17294"]}),
    ("product_parts", "all the part numbers for the dul6 lever",
     {"ids": ["p17295", "p17281", "p17296", "p17299", "p17298", "p17283", "p17293", "p17297", "p17287"]}),
    ("product_parts", "seat clamp bolt scb8, parts apart from the collar itself",
     {"ids": ["p17289", "p17290", "p17291", "p17292", "p17294"]}),
    # before_after
    ("before_after", "everything that has to be done before mounting the thumb paddle on dtl4",
     {"all": ["Fix lever body", "Press pivot bushings", "Grease pivot", "Hook return spring"],
      "none": ["Fit bar clamp", "Check lever return"]}),
    ("before_after", "can i hook the return spring on before greasing the pivot, dtl4", {"yes": True}),
    ("before_after", "scb8 what comes right after threading the bolt in",
     {"all": ["Torque bolt"], "none": ["Fit washers", "Insert barrel nut", "Load clamp collar"]}),
    ("before_after", "on scb8 which ops must be finished before op 50",
     {"all": ["Insert barrel nut", "Grease bolt thread"],
      "none": ["Torque bolt", "Apply torque label", "Final inspection"]}),
    ("before_after", "which steps depend on greasing the bolt thread on the seat clamp bolt, all the way to the end",
     {"all": ["Thread in bolt", "Torque bolt", "Apply torque label", "Final inspection"],
      "none": ["Insert barrel nut", "Fit washers", "Load clamp collar"]}),
    ("before_after", "dul6 next step after fit paddle",
     {"all": ["Install cable anchor"], "none": ["Set lever base", "Press pivot bushings", "Stroke test"]}),
    ("before_after", "dul6 - before the matchmaker clamp goes on what all must be done",
     {"all": ["Set lever base", "Press pivot bushings", "Fit paddle", "Install cable anchor"],
      "none": ["Stroke test"]}),
    # times
    ("times", "how long does step 5 take on dtl4", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "total time dtl4", {"pattern": r"\b310\b|\b5\s*min\w*\s*(and\s*)?10\b"}),
    ("times", "time for the bar clamp bit on the thumb lever", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "scb8 total cycle time?", {"pattern": r"\b205\b"}),
    ("times", "how many secs is the torquing on the seat clamp bolt", {"pattern": r"\b25\b"}),
    ("times", "op 80 scb8 time", {"pattern": r"\b40\b"}),
    ("times", "how long to grease teh pivot on dtl4", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "how many steps dtl4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of ops on scb8", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many steps in the under bar lever", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does scb8 need", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers in dtl4", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of tools for dul6", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"pattern": prods(["dtl4", "scb8", "dul6"])}),
    ("products_using", "where is the bushing press used", {"pattern": prods(["dtl4", "dul6"], ["scb8"])}),
    ("products_using", "which products need p17281", {"pattern": prods(["dtl4", "dul6"], ["scb8"])}),
    ("products_using", "what gets built with the grease brush", {"pattern": prods(["dtl4", "scb8"], ["dul6"])}),
    ("products_using", "p17292 shows up in which products", {"pattern": prods(["dtl4", "scb8"], ["dul6"])}),
    ("products_using", "lever fixture - what products is it used on", {"pattern": prods(["dtl4", "dul6"], ["scb8"])}),
    # loose_step
    ("loose_step", "on dtl4 which tool for the bit where the spring gets hooked on", {"all": ["spring hook"]}),
    ("loose_step", "what parts go in when the bushings get pressed into the thumb lever", {"ids": ["p17281"]}),
    ("loose_step", "scb8 the bit where the nut goes into the collar, what tool", {"all": ["barrel nut driver"]}),
    ("loose_step", "seat clamp bolt, sticking the label on - what part is that", {"ids": ["p17294"]}),
    ("loose_step", "dul6 wat tool when the anchor gets screwed into the paddle arm", {"all": ["torx driver"]}),
    ("loose_step", "under bar lever, which parts when the matchmaker gets bolted on",
     {"ids": ["p17297", "p17287"]}),
    # part_ref
    ("part_ref", "what is p17299", {"all": ["pivot pin"]}),
    ("part_ref", "how many p17291 per scb8", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p17287 how many go on a dtl4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what is p17290 for", {"all": ["barrel nut"]}),
    ("part_ref", "which step on dul6 uses p17293", {"all": ["Install cable anchor"]}),
    # refuse
    ("refuse", "how long does the dul6 take in total", {"refuse": True}),
    ("refuse", "what torque for the bar clamp screws on dtl4", {"refuse": True}),
    ("refuse", "who supplies the pivot bushings", {"refuse": True}),
    ("refuse", "what does a thumb lever cost us", {"refuse": True}),
    ("refuse", "which station does op 60 of scb8 run on", {"refuse": True}),
    ("refuse", "what colour is the dtl4 paddle", {"refuse": True}),
    ("refuse", "how long is the stroke test on dul6", {"refuse": True}),
    ("refuse", "whats the cable tension spec for the under-bar lever", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
