"""Write questions.jsonl of the blind405 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word."""
    return "(?s)^" + "".join(rf"(?=.*\b{re.escape(i)}\b)" for i in ids)


SPF4_TOOLS = ["holding fixture", "torque wrench", "socket driver", "spout wrench", "spring pliers",
              "basket press", "flow test rig"]
BPF6_TOOLS = ["holding fixture", "deburring tool", "torque wrench", "socket driver", "spring pliers",
              "basket press", "laser marker", "bag sealer"]
PPF2_TOOLS = ["body nest", "torque wrench", "socket driver", "valve press", "spout wrench", "basket press",
              "flow test rig"]
GHG3_TOOLS = ["group fixture", "brass brush", "grease brush", "gasket press", "centring jig", "torque wrench",
              "leak tester"]

Q = [
    # first_last
    ("first_last", "whats the 1st op on spf4", {"all": ["Clamp portafilter body"]}),
    ("first_last", "bpf6 - final step?", {"all": ["Bag portafilter"]}),
    ("first_last", "ghg3 starts with what", {"all": ["Clamp group insert"]}),
    ("first_last", "last op on the ghg3 gasket set?", {"all": ["Leak test"]}),
    ("first_last", "ppf2 what do we kick off with", {"all": ["Clamp pressurised body"]}),
    ("first_last", "spf4 ends on which op", {"all": ["Flow test"]}),
    # product_tools
    ("product_tools", "tools for spf4 pls, all of them", {"all": SPF4_TOOLS}),
    ("product_tools", "bpf6 tool list?", {"all": BPF6_TOOLS}),
    ("product_tools", "what tooling does the pressurised portafilter need, full list", {"all": PPF2_TOOLS}),
    ("product_tools", "which tools r on the ghg3 bench", {"all": GHG3_TOOLS}),
    ("product_tools", "group head gasket set - every tool it needs? need to restock the cell",
     {"all": GHG3_TOOLS}),
    # product_parts
    ("product_parts", "spf4 parts list", {"ids": ["p12100", "p12101", "p12102", "p12103", "p12104", "p12105",
                                                   "p12106"]}),
    ("product_parts", "what part numbers go into bpf6",
     {"ids": ["p12107", "p12101", "p12108", "p12103", "p12105", "p12109", "p12110"]}),
    ("product_parts", "ghg3 bom?", {"ids": ["p12111", "p12112", "p12113", "p12114", "p12115"]}),
    ("product_parts", "all the parts for the pressurised portafilter",
     {"ids": ["p12116", "p12101", "p12117", "p12118", "p12104", "p12119"]}),
    # before_after
    ("before_after", "spf4 what has to be finished right before the basket gets pressed in",
     {"all": ["Screw on double spout", "Insert retaining spring"], "none": ["Fit wooden handle", "Flow test"]}),
    ("before_after", "on spf4 what can start straight after the body is clamped",
     {"all": ["Thread handle stud", "Screw on double spout", "Insert retaining spring"],
      "none": ["Press in filter basket", "Fit wooden handle", "Flow test"]}),
    ("before_after", "spf4 everything downstream of the retaining spring?",
     {"all": ["Press in filter basket", "Flow test"],
      "none": ["Fit wooden handle", "Thread handle stud", "Screw on double spout"]}),
    ("before_after", "bpf6 op 70 - whats gotta be done before it, the whole chain",
     {"all": ["Clamp bottomless body", "Deburr basket rim", "Thread handle stud", "Fit walnut handle",
              "Insert retaining spring", "Press in precision basket"], "none": ["Bag portafilter"]}),
    ("before_after", "bpf6 whats directly after deburring",
     {"all": ["Insert retaining spring"], "none": ["Thread handle stud", "Fit walnut handle", "Bag portafilter"]}),
    ("before_after", "ppf2 before the flow test can run, what all needs doing",
     {"all": ["Clamp pressurised body", "Thread handle stud", "Fit plastic handle", "Press crema valve",
              "Screw on double spout", "Press in dual-wall basket"]}),
    ("before_after", "ghg3 what happens just before the shower screen goes on",
     {"all": ["Place dispersion plate"], "none": ["Leak test", "Clean gasket groove"]}),
    # times
    ("times", "spf4 total time?", {"pattern": r"\b370\b"}),
    ("times", "how long is step 3 on spf4", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "bpf6 laser marking takes how long", {"pattern": r"\b50\b"}),
    ("times", "ppf2 crema valve press - time?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "bpf6 whole routing how many secs", {"pattern": r"\b315\b"}),
    ("times", "ppf2 total? n how long's the flow test",
     {"pattern": r"(?s)^(?=.*\b405\b)(?=.*(\b120\b|\b2 ?min))"}),
    ("times", "secs for screwing the spout on, ppf2", {"pattern": r"\b30\b|\b0\.5 ?min"}),
    # counts
    ("counts", "how many steps spf4", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "bpf6 # of ops", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "ghg3 how many tools total", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many diff parts in ppf2", {"pattern": r"\b(6|six)\b"}),
    ("counts", "steps in the group head gasket set?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "bpf6 how many parts go in it", {"pattern": r"\b(7|seven)\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"pattern": has("spf4", "bpf6", "ppf2", "ghg3")}),
    ("products_using", "wheres the basket press used", {"pattern": has("spf4", "bpf6", "ppf2"), "none": ["ghg3"]}),
    ("products_using", "holding fixture - which products?", {"pattern": has("spf4", "bpf6"),
                                                             "none": ["ppf2", "ghg3"]}),
    ("products_using", "p12101 goes in which products", {"pattern": has("spf4", "bpf6", "ppf2"), "none": ["ghg3"]}),
    ("products_using", "what uses the end nut p12103", {"pattern": has("spf4", "bpf6"), "none": ["ppf2", "ghg3"]}),
    ("products_using", "which portafilters get the double spout", {"pattern": has("spf4", "ppf2"),
                                                                   "none": ["bpf6", "ghg3"]}),
    # loose_step
    ("loose_step", "on spf4 the bit where the spring snaps in, what tool", {"all": ["spring pliers"]}),
    ("loose_step", "ghg3 where the gasket gets pushed into the groove - what step # is that",
     {"pattern": r"\b(4|four)\b"}),
    ("loose_step", "bpf6 the engraving op, what tool do they use", {"all": ["laser marker"]}),
    ("loose_step", "ppf2 when the handle clicks on, which part no", {"ids": ["p12117"]}),
    ("loose_step", "bpf6 the step where it goes in the bag how long", {"pattern": r"\b30\b"}),
    ("loose_step", "ghg3 the greasing bit - tool?", {"all": ["grease brush"]}),
    # part_ref
    ("part_ref", "whats p12118 for", {"all": ["crema valve"]}),
    ("part_ref", "how many p12115 per ghg3", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "p12106 - what is it n which step", {"all": ["double filter basket", "Press in filter basket"]}),
    ("part_ref", "p12110 is on which product", {"pattern": r"\bbpf6\b"}),
    ("part_ref", "p12113 where does it go in ghg3", {"all": ["Place dispersion plate"]}),
    # refuse
    ("refuse", "ghg3 how long does the leak test take", {"refuse": True}),
    ("refuse", "total cycle time for ghg3?", {"refuse": True}),
    ("refuse", "torque spec for the handle stud on spf4?", {"refuse": True}),
    ("refuse", "what finish/oil goes on the bpf6 walnut handle", {"refuse": True}),
    ("refuse", "who supplies the crema valves", {"refuse": True}),
    ("refuse", "how many ppf2s per shift", {"refuse": True}),
    ("refuse", "what grease brand for the ghg3 gasket", {"refuse": True}),
    ("refuse", "bpf6 laser mark - what font n char height", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            assert not (e.get("refuse") and re.search(r"\bp\d+\b", q, re.I)), q
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
