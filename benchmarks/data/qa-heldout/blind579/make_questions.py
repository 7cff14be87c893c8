"""Write questions.jsonl of the blind579 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*pats: str) -> str:
    """A pattern that matches when every alternative group occurs somewhere (any order)."""
    return "(?s)" + "".join(f"(?=.*(?:{p}))" for p in pats)


def prods(*ids: str) -> str:
    return both(*(rf"\b{i}\b" for i in ids))


KAN3_TOOLS = ["anvil fixture", "arbor press", "spring tweezers", "orbital riveter", "torque screwdriver", "detent gauge"]
FSG5_TOOLS = ["bending fixture", "hand bender", "spring tweezers", "arbor press", "circlip pliers", "bushing pusher",
              "spring scale"]
SAV8_TOOLS = ["press nest", "arbor press", "insert tweezers", "orbital riveter", "torque screwdriver", "groove gauge"]
SGA2_TOOLS = ["channel fixture", "hand press", "spring tweezers", "follower snap tool", "spring hook", "circlip pliers",
              "crimping pliers", "spring scale"]

Q = [
    # first_last (6)
    ("first_last", "what's the first op on KAN3?", {"all": ["Clamp base plate"]}),
    ("first_last", "KAN3 - what's the very last step and which tool does it need", {"all": ["Click test", "detent gauge"]}),
    ("first_last", "How does the FSG5 guide start, and what closes it out?", {"all": ["Load guide rod", "Stroke check"]}),
    ("first_last", "sav8 starts with what", {"all": ["Seat anvil block"]}),
    ("first_last", "Final step on SAV8?", {"all": ["Gauge clinch groove"]}),
    ("first_last", "last thing we do on the SGA2 spring guide", {"all": ["Pull force test"]}),
    # product_tools (5)
    ("product_tools", "which tools do I need for KAN3", {"all": KAN3_TOOLS}),
    ("product_tools", "tool list for FSG5 pls", {"all": FSG5_TOOLS}),
    ("product_tools", "What tooling does SAV8 call for?", {"all": SAV8_TOOLS}),
    ("product_tools", "give me every tool used on sga2", {"all": SGA2_TOOLS}),
    ("product_tools", "Tools for the swivel clinch anvil?", {"all": KAN3_TOOLS}),
    # product_parts (4)
    ("product_parts", "what parts go into KAN3", {"ids": ["p15000", "p15001", "p15002", "p15003", "p15004", "p15005", "p15006"]}),
    ("product_parts", "Parts list for the FSG5", {"ids": ["p15010", "p15011", "p15012", "p15013", "p15015"]}),
    ("product_parts", "SAV8 all the part numbers please", {"ids": ["p15006", "p15007", "p15008", "p15009", "p15016", "p15017"]}),
    ("product_parts", "which parts does the long-reach guide SGA2 take", {"ids": ["p15011", "p15013", "p15014", "p15018", "p15019"]}),
    # before_after (7)
    ("before_after", "what has to be done before Flare rivet head on KAN3",
     {"all": ["Mount anvil disc", "Place detent ball"], "none": ["Fasten rubber foot", "Click test"]}),
    ("before_after", "KAN3: which step comes right after placing the detent ball?",
     {"all": ["Flare rivet head"], "none": ["Mount anvil disc", "Press pivot rivet", "Insert detent spring"]}),
    ("before_after", "on SAV8 can I lay the wear plate before the clinch insert is riveted", {"yes": False}),
    ("before_after", "Everything that must be finished before Rivet clinch insert on sav8?",
     {"all": ["Fit clinch insert", "Seat anvil block"], "none": ["Press locating pins", "Lay wear plate", "Screw wear plate"]}),
    ("before_after", "SGA2 what follows Fit staple follower",
     {"all": ["Hook spring to follower"], "none": ["Insert guide rod", "Slide pusher spring"]}),
    ("before_after", "does Slide pusher spring on SGA2 have to wait for the follower to go in?", {"yes": False}),
    ("before_after", "FSG5, what's the step just before Clip end stop?",
     {"all": ["Fit pusher shoe"], "none": ["Mount guide bushings", "Stroke check"]}),
    # times (7)
    ("times", "how long is step 6 on KAN3", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "KAN3 total assembly time, all steps together?", {"pattern": r"\b315\b|5\.25 ?min|5 ?min\w* (and )?15"}),
    ("times", "How much time does the click test take on the clinch anvil", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "time for bending the hook on the FSG5 rod?", {"pattern": r"\b25\b"}),
    ("times", "what's the total cycle time for FSG5", {"pattern": r"\b177\b"}),
    ("times", "SGA2 - how long does the pull test take and what do all the steps add up to",
     {"pattern": both(r"\b120\b|\b2(\.0)? ?min", r"\b420\b|\b7(\.0)? ?min")}),
    ("times", "Duration of step 2 on SGA2?", {"pattern": r"\b45\b|0\.75 ?min"}),
    # counts (6)
    ("counts", "how many steps in KAN3", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers are on KAN3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many tools does the FSG5 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of part numbers used on SAV8", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "SGA2 how many operations", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of distinct tools on sga2?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "which products use the arbor press", {"pattern": prods("KAN3", "FSG5", "SAV8"), "none": ["SGA2"]}),
    ("products_using", "where else are the spring tweezers used besides KAN3?", {"pattern": prods("FSG5", "SGA2"), "none": ["SAV8"]}),
    ("products_using", "What products use part p15006", {"pattern": prods("KAN3", "SAV8"), "none": ["FSG5", "SGA2"]}),
    ("products_using", "which assemblies need the circlip pliers", {"pattern": prods("FSG5", "SGA2"), "none": ["KAN3", "SAV8"]}),
    ("products_using", "pusher spring p15011 - which products is it in?", {"pattern": prods("FSG5", "SGA2"), "none": ["KAN3", "SAV8"]}),
    ("products_using", "is the orbital riveter used on anything other than KAN3", {"yes": True, "pattern": r"\bSAV8\b"}),
    # loose_step (6)
    ("loose_step", "which step is the one where the little ball sits on the spring in KAN3", {"all": ["Place detent ball"]}),
    ("loose_step", "what tool do we use on KAN3 when the rivet head gets flared out", {"all": ["orbital riveter"]}),
    ("loose_step", "fsg5 - when the back of the rod gets bent into a hook, what tool is that", {"all": ["hand bender"]}),
    ("loose_step", "the nylon bits that go on each end of the FSG5 rod, what step is that and how many", {"all": ["Mount guide bushings"], "pattern": r"\b2\b|\btwo\b"}),
    ("loose_step", "on the heavy duty anvil, the step where we check the groove depth - what's it called and what tool",
     {"all": ["Gauge clinch groove"], "pattern": r"groove gauge|go/no-go gauge"}),
    ("loose_step", "On SGA2 the follower gets snapped into the track - what has to happen before that?",
     {"all": ["Clamp guide channel"], "none": ["Insert guide rod", "Slide pusher spring"]}),
    # part_ref (5)
    ("part_ref", "what is p15003 for", {"all": ["detent spring"]}),
    ("part_ref", "how many of p15008 go in SAV8?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p15014 - what part is that and which step uses it", {"all": ["staple follower"]}),
    ("part_ref", "How many p15013 does SGA2 need", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "whats p15019", {"pattern": r"(?s)long guide rod|guide rod.*\bSGA2\b|\bSGA2\b.*guide rod"}),
    # refuse (8): nothing in the documents answers these
    ("refuse", "how long does SAV8 take to build", {"refuse": True}),
    ("refuse", "time for screwing down the wear plate on the heavy duty anvil?", {"refuse": True}),
    ("refuse", "What torque do the M3 screws on KAN3 get", {"refuse": True}),
    ("refuse", "who supplies the pusher springs", {"refuse": True}),
    ("refuse", "which station does FSG5 run on", {"refuse": True}),
    ("refuse", "what return force is the SGA2 pull test supposed to read", {"refuse": True}),
    ("refuse", "how hard is the anvil block on SAV8, what HRC", {"refuse": True}),
    ("refuse", "first op on the KAN9 anvil?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
