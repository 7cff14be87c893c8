"""Write questions.jsonl of the blind465 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored; part lists as exact ID sets; products as whole words).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*alts):
    """A pattern that needs every alternative group somewhere in the answer."""
    return "(?s)" + "".join(f"(?=.*({a}))" for a in alts)


TTG48_TOOLS = ["grip fixture", "arbor press", "spring hook", "soldering iron", "torque driver", "grip press",
               "throttle tester"]
HBL26_TOOLS = ["lever nest", "seal cone", "arbor press", "torque driver", "bleed kit", "pressure tester"]
RBL19_TOOLS = ["bench vice", "torque driver", "arbor press", "ESD tweezers", "crimping pliers", "multimeter"]
HTG62_TOOLS = ["cam fixture", "arbor press", "spring hook", "grip press", "throttle tester"]

Q = [
    # first_last
    ("first_last", "what's the first thing we do on TTG48?", {"all": ["Clamp throttle housing"]}),
    ("first_last", "hbl26 - which op closes out the routing", {"all": ["Pressure test"]}),
    ("first_last", "How does the RBL19 build start?", {"all": ["Mount lever bracket"]}),
    ("first_last", "last step on the half-twist grip HTG62?", {"all": ["Travel test"]}),
    ("first_last", "which op opens HBL26 and which one finishes it", {"all": ["Load lever body", "Pressure test"]}),
    ("first_last", "final operation for rbl19", {"all": ["Cutoff test"]}),
    # product_tools
    ("product_tools", "tools for hbl26?", {"all": HBL26_TOOLS}),
    ("product_tools", "What do I need in terms of tooling to build a TTG48", {"all": TTG48_TOOLS}),
    ("product_tools", "list every tool used on the regen lever rbl19", {"all": RBL19_TOOLS}),
    ("product_tools", "Which tools does the HTG62 half-twist take?", {"all": HTG62_TOOLS, "none": ["soldering iron", "bleed kit"]}),
    ("product_tools", "give me the tool list for ttg48 and for htg62",
     {"all": sorted(set(TTG48_TOOLS) | set(HTG62_TOOLS))}),
    # product_parts
    ("product_parts", "What parts go into TTG48?",
     {"ids": ["p13100", "p13101", "p13102", "p13103", "p13104", "p13105", "p13106", "p13119"]}),
    ("product_parts", "full parts list for the hydraulic lever hbl26 please",
     {"ids": ["p13105", "p13107", "p13108", "p13109", "p13110", "p13111", "p13112", "p13113"]}),
    ("product_parts", "rbl19 - which part numbers do I need to kit",
     {"ids": ["p13105", "p13106", "p13112", "p13113", "p13114", "p13115", "p13116"]}),
    ("product_parts", "Parts for HTG62?",
     {"ids": ["p13102", "p13103", "p13104", "p13117", "p13118", "p13119"]}),
    # before_after
    ("before_after", "what has to be finished before we close the housing on TTG48",
     {"all": ["Hook return spring", "Solder sensor board"], "none": ["Slide on grip sleeve", "Signal test"]}),
    ("before_after", "does soldering the sensor board on ttg48 have to wait for the magnet ring?", {"yes": False}),
    ("before_after", "HBL26: once op 10 is done, which ops can start straight away?",
     {"all": ["Insert piston seals", "Mount lever blade", "Fit handlebar clamp"],
      "none": ["Press piston", "Fill and bleed", "Fit reservoir cap"]}),
    ("before_after", "everything that must be done before the pressure test on hbl26, all the way back",
     {"all": ["Load lever body", "Insert piston seals", "Press piston", "Mount lever blade", "Fit handlebar clamp",
              "Fill and bleed", "Fit reservoir cap"]}),
    ("before_after", "Before crimping the sensor cable on RBL19, what needs doing?",
     {"all": ["Mount cutoff switch"], "none": ["Fit lever blade", "Insert sensor magnet", "Fit clamp screws"]}),
    ("before_after", "rbl19 after the lever blade is in, which step follows directly",
     {"all": ["Insert sensor magnet"], "none": ["Mount cutoff switch", "Crimp sensor cable"]}),
    ("before_after", "on HTG62 what do we do after setting the return spring?",
     {"all": ["Slide on grip sleeve"], "none": ["Seat throttle cam", "Fit magnet ring"]}),
    # times
    ("times", "how long is step 4 on TTG48", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total time for the ttg48 grip?", {"pattern": r"\b395\b"}),
    ("times", "How long does the fill and bleed take on HBL26", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "hbl26 op 30 time?", {"pattern": r"\b35\b"}),
    ("times", "add up all the step times for HBL26 for me", {"pattern": r"\b475\b"}),
    ("times", "how long to press the end cap on htg62 and how long does the travel test take",
     {"pattern": both(r"\b20\b", r"\b90\b|1\.5 min")}),
    ("times", "HTG62 start to finish, how many seconds?", {"pattern": r"\b285\b"}),
    # counts
    ("counts", "how many steps in TTG48", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations on hbl26?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers go into RBL19?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many tools does the htg62 need", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many piston seals go in an HBL26?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many steps has HTG62 got and how many of them use the grip press",
     {"pattern": both(r"\b6\b|\bsix\b", r"\b2\b|\btwo\b|\bboth\b")}),
    # products_using
    ("products_using", "which products use the torque driver?",
     {"pattern": both(r"\bTTG48\b", r"\bHBL26\b", r"\bRBL19\b"), "none": ["HTG62"]}),
    ("products_using", "Where is the magnet ring p13102 used?",
     {"pattern": both(r"\bTTG48\b", r"\bHTG62\b"), "none": ["HBL26", "RBL19"]}),
    ("products_using", "what builds need a lever blade",
     {"pattern": both(r"\bHBL26\b", r"\bRBL19\b"), "none": ["TTG48", "HTG62"]}),
    ("products_using", "who uses the M4 clamp screws?",
     {"pattern": both(r"\bTTG48\b", r"\bHBL26\b", r"\bRBL19\b"), "none": ["HTG62"]}),
    ("products_using", "Which products go through the arbor press",
     {"pattern": both(r"\bTTG48\b", r"\bHBL26\b", r"\bRBL19\b", r"\bHTG62\b")}),
    ("products_using", "is the sensor cable harness used on anything besides TTG48?",
     {"pattern": r"\bRBL19\b", "none": ["HBL26", "HTG62"]}),
    # loose_step
    ("loose_step", "TTG48, the bit where the hall board gets soldered on - which step is that?",
     {"all": ["Solder sensor board"]}),
    ("loose_step", "on hbl26 the step where the oil goes in, what tool do they use", {"all": ["bleed kit"]}),
    ("loose_step", "rbl19 which step puts the little magnet into the blade", {"all": ["Insert sensor magnet"]}),
    ("loose_step", "HTG62 where the rubber goes over the cam, what number step is that?", {"pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "HBL26 - rolling the seals onto the piston, which op is it and how long",
     {"all": ["Insert piston seals"], "pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "on the RBL19 when the reed switch gets clipped into the bracket, what tool is that",
     {"all": ["ESD tweezers"]}),
    # part_ref
    ("part_ref", "what is p13118?", {"all": ["throttle cam"]}),
    ("part_ref", "how many of p13109 go in", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13116 - what is it and which product is it on", {"all": ["sensor magnet"], "pattern": r"\bRBL19\b"}),
    ("part_ref", "Which step uses part p13111 and on what product?", {"all": ["Fill and bleed"], "pattern": r"\bHBL26\b"}),
    ("part_ref", "what's p13100 and where does it go in", {"all": ["throttle housing"], "pattern": r"\bTTG48\b"}),
    # refuse
    ("refuse", "how long does the RBL19 take to build in total?", {"refuse": True}),
    ("refuse", "what torque do the clamp screws on TTG48 get tightened to", {"refuse": True}),
    ("refuse", "who supplies the hall sensor board?", {"refuse": True}),
    ("refuse", "How long is the cutoff test on rbl19", {"refuse": True}),
    ("refuse", "whats the unit cost of an HBL26 lever", {"refuse": True}),
    ("refuse", "which viscosity of mineral oil goes into the HBL26?", {"refuse": True}),
    ("refuse", "how many TTG48 grips do we build per shift", {"refuse": True}),
    ("refuse", "what temperature should the soldering iron be set to for TTG48?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
