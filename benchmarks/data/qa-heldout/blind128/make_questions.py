"""Write questions.jsonl of the blind128 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has_all(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CPF4_TOOLS = ["flap fixture", "pin press", "spring hook", "seal roller", "torque driver", "force gauge"]
CTB7_TOOLS = ["bracket fixture", "insert press", "torque driver", "torque wrench", "cover press",
              "label printer", "hipot tester"]
DCI3_TOOLS = ["inlet nest", "pin press", "seal pusher", "ESD tweezers", "torque driver", "label printer",
              "continuity tester"]
CPF4_PARTS = ["p1350", "p1351", "p1352", "p1353", "p1354", "p1355", "p1356"]
CTB7_PARTS = ["p1360", "p1361", "p1362", "p1363", "p1364", "p1365", "p1366", "p1367", "p1368", "p1356"]
DCI3_PARTS = ["p1370", "p1371", "p1372", "p1373", "p1374", "p1375", "p1376", "p1356"]

Q = [
    # first_last
    ("first_last", "whats the first op on cpf4", {"all": ["Fix flap housing"]}),
    ("first_last", "last thing we do on the contactor bracket before it leaves the cell?", {"all": ["Insulation test"]}),
    ("first_last", "DCI3 kicks off with which step", {"all": ["Fix inlet housing"]}),
    ("first_last", "how does the charge port flap routing end, what's the final op", {"all": ["Function test"]}),
    ("first_last", "ctb7 - step one is what?", {"all": ["Load bracket plate"]}),
    ("first_last", "what do we wrap up the DC charging inlet with", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "list every tool i need for cpf4", {"all": CPF4_TOOLS, "none": ["insert press", "seal pusher"]}),
    ("product_tools", "what tools have to be at the station to build CTB7? full list pls",
     {"all": CTB7_TOOLS, "none": ["pin press", "seal roller"]}),
    ("product_tools", "tooling for the dc charging inlet, all of it", {"all": DCI3_TOOLS, "none": ["seal roller", "torque wrench"]}),
    ("product_tools", "which equipment does the charge port flap process call for across all steps",
     {"all": CPF4_TOOLS, "none": ["label printer"]}),
    ("product_tools", "need the tool list for the contactor bracket job so I can order fixtures",
     {"all": CTB7_TOOLS, "none": ["force gauge", "inlet nest"]}),
    # product_parts
    ("product_parts", "all parts for CPF4 w/ part numbers", {"ids": CPF4_PARTS}),
    ("product_parts", "bom for ctb7?", {"ids": CTB7_PARTS}),
    ("product_parts", "what parts go into the DC charging inlet, give me the p numbers", {"ids": DCI3_PARTS}),
    ("product_parts", "what do I have to kit for one contactor bracket - every part no.", {"ids": CTB7_PARTS}),
    # before_after
    ("before_after", "on ctb7 what has to be done right before the busbar goes on",
     {"all": ["Mount main contactor", "Mount precharge relay"], "none": ["Insulation test", "Snap insulation cover"]}),
    ("before_after", "does pressing the seal gasket on cpf4 have to wait for the hinge pin", {"yes": False}),
    ("before_after", "everything that must be finished before the function test on the flap",
     {"all": ["Fix flap housing", "Insert hinge pin", "Fit torsion spring", "Press seal gasket", "Mount push-push latch"]}),
    ("before_after", "ctb7 what needs doing before op 40, all of it",
     {"all": ["Load bracket plate", "Press threaded inserts"], "none": ["Mount main contactor", "Fit busbar"]}),
    ("before_after", "dci3 - what's the next step once the rear seal is fitted",
     {"all": ["Mount temperature sensor"], "none": ["Insert signal pins", "Insert power pins"]}),
    ("before_after", "on DCI3 does the type label go on before the back cover gets screwed", {"yes": False}),
    ("before_after", "after snapping the insulation cover on the contactor bracket what's left to do",
     {"all": ["Apply warning label", "Insulation test"], "none": ["Fit busbar", "Mount main contactor"]}),
    # times
    ("times", "how long is the seal gasket press on cpf4", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "cpf4 step 6 time?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "total assembly time for one charge port flap", {"pattern": r"\b365\b|6 ?min\w* (and )?5 ?s"}),
    ("times", "ctb7 op 30 - how many secs", {"pattern": r"\b55\b"}),
    ("times", "what's the contactor bracket come to if you add up all the ops", {"pattern": r"\b325\b"}),
    ("times", "how long does the insulation test on CTB7 take", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "time for putting the hinge pin in on the flap", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps in cpf4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "# of ops on the contactor bracket?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does dci3 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "qty of M4 screws on the DCI3 back cover", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many threaded inserts get pressed into one ctb7", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "number of distinct part numbers in the charge port flap", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": has_all("cpf4", "ctb7", "dci3")}),
    ("products_using", "pin press - what products is it used on",
     {"pattern": has_all("cpf4", "dci3"), "none": ["ctb7"]}),
    ("products_using", "who needs the label printer, which products",
     {"pattern": has_all("ctb7", "dci3"), "none": ["cpf4"]}),
    ("products_using", "which products take the M4 screws p1356", {"pattern": has_all("cpf4", "ctb7", "dci3")}),
    ("products_using", "seal roller, which products is that on",
     {"pattern": has_all("cpf4"), "none": ["ctb7", "dci3"]}),
    ("products_using", "products that need ESD tweezers", {"pattern": has_all("dci3"), "none": ["cpf4", "ctb7"]}),
    # loose_step
    ("loose_step", "cpf4, the bit where the spring gets hooked over the hinge - which op is that",
     {"all": ["Fit torsion spring"]}),
    ("loose_step", "on ctb7 which tool for the step where the copper bar goes across the terminals",
     {"all": ["torque wrench"], "none": ["torque driver"]}),
    ("loose_step", "dci3 the step where the temp sensor is clipped in, what part number is that", {"ids": ["p1374"]}),
    ("loose_step", "how long does it take to put the cover that snaps over the busbar on ctb7", {"pattern": r"\b25\b"}),
    ("loose_step", "cpf4 what tool when the rubber seal goes into the groove", {"all": ["seal roller"]}),
    ("loose_step", "which step on the dc inlet is the one where the pins get checked against the harness",
     {"all": ["Continuity test"]}),
    # part_ref
    ("part_ref", "what is p1354 for", {"all": ["seal gasket"]}),
    ("part_ref", "how many of p1361 do i need per ctb7", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "which step uses p1373", {"all": ["Fit rear seal"]}),
    ("part_ref", "p1365 - what op is it fitted in and with what tool", {"all": ["Fit busbar", "torque wrench"]}),
    ("part_ref", "whats p1371", {"all": ["power pin"]}),
    # refuse
    ("refuse", "how long does DCI3 take in total", {"refuse": True}),
    ("refuse", "what torque do the latch screws on cpf4 get tightened to", {"refuse": True}),
    ("refuse", "who supplies the copper busbar for the contactor bracket", {"refuse": True}),
    ("refuse", "what voltage is the hipot test run at on ctb7?", {"refuse": True}),
    ("refuse", "how long is the continuity test on the dc inlet", {"refuse": True}),
    ("refuse", "what colour is the seal gasket on the flap", {"refuse": True}),
    ("refuse", "how many charge port flaps do we build per shift", {"refuse": True}),
    ("refuse", "what's the part number of the harness connector used in the dci3 continuity test", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
