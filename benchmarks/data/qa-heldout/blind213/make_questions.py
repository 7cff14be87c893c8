"""Write questions.jsonl of the blind213 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(word):
    return rf"\b{word}\b"


ALL4 = ["BGB4", "DPA9", "MGH2", "TFL7"]


def products(*ids):
    return {"all": list(ids), "none": [p for p in ALL4 if p not in ids]}


Q = [
    # first_last
    ("first_last", "what's the first op on BGB4", {"all": ["Clamp block body"]}),
    ("first_last", "DPA9 - which operation closes it out?", {"all": ["Suction test"]}),
    ("first_last", "where do we start on the miter gauge head", {"all": ["Clamp guide bar"]}),
    ("first_last", "last thing done on TFL7?", {"all": ["Function check"]}),
    ("first_last", "bandsaw guide block, final op", {"all": ["Check run-out"]}),
    ("first_last", "opening step for the fence lock", {"all": ["Seat lock body"]}),
    # product_tools
    ("product_tools", "tools needed for BGB4",
     {"all": ["guide block fixture", "arbor press", "hex key", "soft-jaw pliers", "feeler gauge",
              "torque wrench", "dial indicator"]}),
    ("product_tools", "list every tool the dust port adapter routing calls for",
     {"all": ["housing nest", "arbor press", "glue gun", "cuff expander", "hex key", "clamp pliers", "anemometer"]}),
    ("product_tools", "what tools does MGH2 take",
     {"all": ["bench vise", "hex key", "torque driver", "engineer's square"]}),
    ("product_tools", "what do I need on the bench to build the t-track fence lock",
     {"all": ["assembly fixture", "bolt guide", "arbor press", "pin punch", "torque driver", "test track"]}),
    ("product_tools", "TFL7 tooling",
     {"all": ["assembly fixture", "bolt guide", "arbor press", "pin punch", "torque driver", "test track"]}),
    # product_parts
    ("product_parts", "parts list for BGB4", {"ids": ["p9382", "p9383", "p9384", "p9385", "p9386", "p9380"]}),
    ("product_parts", "what parts go into the dust port adapter",
     {"ids": ["p9387", "p9388", "p9389", "p9390", "p9391", "p9380", "p9392"]}),
    ("product_parts", "MGH2 parts?", {"ids": ["p9399", "p9398", "p9381"]}),
    ("product_parts", "give me the TFL7 bill of parts", {"ids": ["p9393", "p9394", "p9395", "p9396", "p9397", "p9381"]}),
    # before_after
    ("before_after", "BGB4 what can go right after op 1",
     {"all": ["Press guide bearings", "Insert ceramic pads"], "none": ["Check run-out"]}),
    ("before_after", "everything that has to be done before step 6 on BGB4, all the way back to the start",
     {"all": ["Clamp block body", "Press guide bearings", "Fit eccentric shaft", "Insert ceramic pads", "Set pad gap"],
      "none": ["Check run-out"]}),
    ("before_after", "on DPA9 can the hose cuff go on before the magnet ring is pressed?", {"yes": True}),
    ("before_after", "TFL7: what has to be finished before the cam lever goes on",
     {"all": ["Insert T-bolt", "Press cam bushing"], "none": ["Screw on thumb knob", "Function check"]}),
    ("before_after", "MGH2 after step 3 whats next", {"all": ["Calibrate square stop"], "none": ["Clamp guide bar"]}),
    ("before_after", "bandsaw block - does setting the pad gap have to wait for the guide bearings to be pressed?",
     {"yes": False}),
    ("before_after", "what's all still to do on the dust port adapter once the blast gate is on",
     {"all": ["Fit hose clamp", "Suction test"],
      "none": ["Load adapter housing", "Press magnet ring", "Glue foam gasket", "Fit hose cuff"]}),
    # times
    ("times", "how long is op 5 on BGB4", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "BGB4 total time", {"pattern": w(405)}),
    ("times", "time for the suction test on DPA9", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "DPA9 whole cycle in seconds", {"pattern": w(242)}),
    ("times", "how long does gluing the foam in take on the dust port adapter", {"pattern": w(50)}),
    ("times", "MGH2, setting the square stop - how long", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "miter gauge head all in, how much time?", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    # counts
    ("counts", "how many steps on BGB4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many ops in the DPA9 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "MGH2 step count", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "number of tools used on TFL7", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers does the dust port adapter use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools for the miter gauge head", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "which products use the arbor press", products("BGB4", "DPA9", "TFL7")),
    ("products_using", "hex key - what jobs need it", products("BGB4", "DPA9", "MGH2")),
    ("products_using", "torque driver, which products", products("MGH2", "TFL7")),
    ("products_using", "where does p9380 get used", products("BGB4", "DPA9")),
    ("products_using", "which assemblies take the knurled thumb knob", products("MGH2", "TFL7")),
    ("products_using", "what do we use the engineer's square on", products("MGH2")),
    # loose_step
    ("loose_step", "BGB4 the bit where the side pads get slid in", {"all": ["Insert ceramic pads"]}),
    ("loose_step", "dust port adapter - which op puts the magnet in", {"all": ["Press magnet ring"]}),
    ("loose_step", "TFL7 where the roll pin gets knocked through", {"all": ["Mount cam lever"]}),
    ("loose_step", "MGH2 the step where the knobs get screwed in, what tool", {"all": ["torque driver"]}),
    ("loose_step", "DPA9 which op tightens the clamp over the hose", {"all": ["Fit hose clamp"]}),
    ("loose_step", "which step is it where the gap gets set with the feelers on the bandsaw block",
     {"all": ["Set pad gap"]}),
    # part_ref
    ("part_ref", "whats p9384 for", {"all": ["eccentric shaft"]}),
    ("part_ref", "how many of p9385 on BGB4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9381 qty in MGH2", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9391 - which product and which op?", {"all": ["blast gate", "DPA9"]}),
    ("part_ref", "what is p9397", {"all": ["roll pin"]}),
    # refuse
    ("refuse", "how long does the TFL7 take to put together", {"refuse": True}),
    ("refuse", "what torque do the bracket screws get on BGB4", {"refuse": True}),
    ("refuse", "glue gun temperature for the foam gasket?", {"refuse": True}),
    ("refuse", "who supplies the ceramic guide pads", {"refuse": True}),
    ("refuse", "what air speed does the suction test have to reach", {"refuse": True}),
    ("refuse", "how many miter gauge heads do we build per shift", {"refuse": True}),
    ("refuse", "what does the magnet ring cost", {"refuse": True}),
    ("refuse", "router collet nut - what comes after knurling", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
