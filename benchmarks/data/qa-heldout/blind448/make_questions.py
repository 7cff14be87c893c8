"""Write questions.jsonl of the blind448 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("TRP7", "TCP2", "SKC3", "DSH6")


def using(*ids):
    """Whole-word pattern naming every product in ids; the others go to `none`."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in ids]}


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


Q = [
    # first_last
    q("first_last", "Which operation starts the TRP7 routing?", all=["Place pedal base"]),
    q("first_last", "What is the final operation on the toe-control pedal TCP2?", all=["Lever stroke test"]),
    q("first_last", "Please state the last operation listed in the SKC3 routing sheet.", all=["Cycle skeg blade"]),
    q("first_last", "With which step does assembly of the skeg trunk DSH6 begin?", all=["Place trunk body"]),
    q("first_last", "DSH6: which operation closes out the process?", all=["Leak test"]),
    q("first_last", "What is done first when building a TCP2?", all=["Clamp pedal frame"]),
    # product_tools
    q("product_tools", "List every tool needed to assemble TRP7.",
      all=["pedal fixture", "rubber mallet", "torque driver", "pin pusher", "hex key", "cable threader",
           "crimping tool", "travel gauge"]),
    q("product_tools", "Which tools does the TCP2 work instruction call for?",
      all=["pedal fixture", "arbor press", "rubber mallet", "cable threader", "torque driver", "crimping tool",
           "pull gauge"]),
    q("product_tools", "What tooling is required across all operations of the skeg cassette SKC3?",
      all=["skeg fixture", "arbor press", "spring hook", "sealant gun", "cable threader", "torque driver",
           "pull gauge"]),
    q("product_tools", "Is an arbor press used anywhere in the DSH6 skeg trunk process?", yes=False),
    q("product_tools", "Name all the tools used to build the skeg trunk DSH6.",
      all=["gasket roller", "sealant gun", "cable threader", "torque driver", "leak test stand"]),
    # product_parts
    q("product_parts", "Give me the complete parts list for TRP7, with part numbers.",
      ids=["p12820", "p12821", "p12822", "p12823", "p12824", "p12825", "p12826"]),
    q("product_parts", "Which part numbers go into the toe-control rudder pedal?",
      ids=["p12827", "p12828", "p12829", "p12830", "p12826", "p12824", "p12825"]),
    q("product_parts", "What parts make up the SKC3 skeg cassette?",
      ids=["p12831", "p12832", "p12833", "p12834", "p12835", "p12836", "p12837", "p12824"]),
    q("product_parts", "List the components of DSH6.", ids=["p12838", "p12839", "p12835", "p12836", "p12824"]),
    # before_after
    q("before_after", "What has to be completed before the rudder cable is threaded on TRP7?",
      all=["Insert lock pin", "Hang foot plate"], none=["Crimp cable ferrule", "Set lock tension", "Check slide travel"]),
    q("before_after", "Which operation immediately follows Press pivot bushings on TCP2?",
      all=["Install toe lever"], none=["Route rudder cable", "Clamp pedal frame"]),
    q("before_after", "On SKC3, may Connect control cable be started before the cable conduit has been sealed?",
      yes=False),
    q("before_after", "Which SKC3 operations cannot start until Hook return spring is finished?",
      all=["Connect control cable"], none=["Seal cable conduit", "Press blade pivot", "Mount cassette shell"]),
    q("before_after", "In the TCP2 instruction, what needs to be done before the cable is clamped to the lever?",
      all=["Install toe lever", "Route rudder cable"], none=["Crimp cable end", "Lever stroke test"]),
    q("before_after", "For DSH6, what comes right after the flange gasket is applied?",
      all=["Seal conduit port"], none=["Place trunk body"]),
    q("before_after", "TRP7: does Hang foot plate require the slide rail to be fitted first?", yes=False),
    # times
    q("times", "How long does op 30 on TRP7 take?", pattern=r"\b60\b|\b1(\.0)?\s*min"),
    q("times", "What is the total assembly time for TRP7?", pattern=r"\b320\b"),
    q("times", "How much time is allotted to installing the toe lever on TCP2?", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "What's the standard time for the blade cycling operation on the skeg cassette?",
      pattern=r"\b150\b|\b2\.5\s*min"),
    q("times", "Total cycle time for SKC3, all operations added up?", pattern=r"\b570\b|\b9\.5\s*min"),
    q("times", "How long is step 7 of the TCP2 instruction?", pattern=r"\b120\b|\b2\s*min"),
    q("times", "What is the sum of all step times for TCP2?", pattern=r"\b435\b|\b7\.25\s*min"),
    # counts
    q("counts", "How many operations are on the TRP7 routing sheet?", pattern=r"\b9\b|\bnine\b"),
    q("counts", "How many steps does the skeg trunk process have?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many different tools does TCP2 need?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many distinct part numbers are in the SKC3 bill of materials?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many pivot bushings are pressed into the TCP2 frame?", pattern=r"\b2\b|\btwo\b"),
    q("counts", "How many screws are used in total on DSH6?", pattern=r"\b6\b|\bsix\b"),
    # products_using
    q("products_using", "Which products use a crimping tool?", **using("TRP7", "TCP2")),
    q("products_using", "Where is part p12824 used?", **using("TRP7", "TCP2", "SKC3", "DSH6")),
    q("products_using", "Which assemblies need the arbor press?", **using("TCP2", "SKC3")),
    q("products_using", "In which products does the skeg control cable p12836 appear?", **using("SKC3", "DSH6")),
    q("products_using", "Which products call for a sealant gun?", **using("SKC3", "DSH6")),
    q("products_using", "Which of our products are checked with the pull gauge?", **using("TCP2", "SKC3")),
    # loose_step
    q("loose_step", "What tool is used on TRP7 when the ferrule gets squeezed onto the cable?", all=["crimping tool"]),
    q("loose_step", "TCP2: in the step where the bushings go into the frame eyes, which tool is used?",
      all=["arbor press"]),
    q("loose_step", "How long is the part of the SKC3 routing where the conduit gets sealed into the shell port?",
      pattern=r"\b120\b|\b2\s*min"),
    q("loose_step", "Which parts are fitted in the SKC3 step where the cover goes on?", ids=["p12837", "p12824"]),
    q("loose_step", "On DSH6, what tool is used when the gasket is pressed onto the flange?", all=["gasket roller"]),
    q("loose_step", "For TRP7, which step is the one where the foot plate is hung on the stud?",
      all=["Hang foot plate"]),
    # part_ref
    q("part_ref", "What is p12822?", all=["lock pin"]),
    q("part_ref", "How many of p12824 does TRP7 use?", pattern=r"\b4\b|\bfour\b"),
    q("part_ref", "What is part p12833 used for in SKC3?", pattern=r"pivot pin|press blade pivot"),
    q("part_ref", "Which step of DSH6 installs p12839?", all=["Apply flange gasket"]),
    q("part_ref", "Quantity of p12828 in the TCP2 instruction?", pattern=r"\b2\b|\btwo\b"),
    # refuse
    q("refuse", "What torque value is specified for the TRP7 rail screws?", refuse=True),
    q("refuse", "What is the total assembly time for the skeg trunk DSH6?", refuse=True),
    q("refuse", "Which supplier provides the rudder cable?", refuse=True),
    q("refuse", "What brand of sealant is used to seal the conduit on SKC3?", refuse=True),
    q("refuse", "What is the first operation of the TRP9 pedal?", refuse=True),
    q("refuse", "What minimum slider force must the SKC3 blade cycling check reach?", refuse=True),
    q("refuse", "To what length is the rudder cable cut for TCP2?", refuse=True),
    q("refuse", "What water pressure is applied during the DSH6 leak test?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
