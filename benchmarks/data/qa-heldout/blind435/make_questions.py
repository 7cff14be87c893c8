"""Write questions.jsonl of the blind435 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes: list[str], no: list[str] = ()) -> dict:
    """Whole-word product IDs that must all appear (any order, any line) and ones that must not."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    out = {"pattern": pat}
    if no:
        out["none"] = list(no)
    return out


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the first op on SMH4?", all=["Mount handle shell"])
q("first_last", "Last thing we do on smh4 before it leaves the line?", all=["Leak and function test"])
q("first_last", "WCD5 - what does it start with and what does it end with", all=["Load dock base", "Charge test"])
q("first_last", "first job on the kids toothbrush handle", all=["Mount handle shell"])
q("first_last", "kth7 final step?", all=["Function test"])
q("first_last", "What do we open with on the DCD6?", all=["Load dock housing"])

# product_tools (5)
q("product_tools", "tools I need at the station for smh4",
  all=["handle fixture", "arbor press", "battery jig", "soldering iron", "ESD tweezers", "torque driver", "leak tester"])
q("product_tools", "Which tools does the WCD5 dock need, all of them?",
  all=["dock nest", "ESD tweezers", "coil press", "torque driver", "soldering iron", "socket press", "snap fixture",
       "charge tester"])
q("product_tools", "list the tooling for KTH7 pls",
  all=["handle fixture", "arbor press", "battery jig", "soldering iron", "vacuum pen", "torque driver",
       "function tester"])
q("product_tools", "what tools go into building a DCD6",
  all=["dock nest", "coil press", "torque driver", "soldering iron", "vacuum pen", "snap fixture", "charge tester"])
q("product_tools", "On SMH4 which tool gets used in two different steps?", all=["arbor press"],
  none=["torque driver", "leak tester"])

# product_parts (4)
q("product_parts", "Parts list for smh4?", ids=[f"p126{n:02d}" for n in range(0, 8)])
q("product_parts", "what parts do I need to kit for a wcd5", ids=[f"p126{n:02d}" for n in range(7, 14)])
q("product_parts", "KTH7 - which parts go in it", ids=["p12614", "p12615", "p12602", "p12616", "p12606", "p12607"])
q("product_parts", "give me every part number on the dual charging dock",
  ids=["p12617", "p12609", "p12611", "p12607", "p12618", "p12619"])

# before_after (7)
q("before_after", "what has to be finished before the pressure sensor goes on, SMH4",
  all=["Mount handle shell", "Press drive motor"], none=["Insert battery", "Solder control board"])
q("before_after", "smh4: once the control board is soldered, what's the very next step?", all=["Seat shaft seal"])
q("before_after", "Before the USB-C socket goes in on WCD5 what needs doing first?",
  all=["Load dock base", "Mount driver board"], none=["Place ferrite shield", "Press charging coil", "Solder coil leads"])
q("before_after", "on wcd5 which steps all depend on the ferrite shield being placed",
  all=["Press charging coil", "Solder coil leads", "Snap top cover", "Charge test"],
  none=["Mount driver board", "Insert USB-C socket"])
q("before_after", "DCD6 light pipe - which steps must be done before it?",
  all=["Load dock housing", "Mount driver board"], none=["Press charging coils", "Wire coils to board"])
q("before_after", "Do the coils have to be wired to the board before the base plate snaps on the DCD6?", yes=True)
q("before_after", "kth7, what comes after putting the battery in", all=["Solder battery leads"])

# times (7)
q("times", "how long is step 4 on smh4", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total assembly time for SMH4?", pattern=r"\b430\b")
q("times", "op 50 on the wcd5, how many seconds", pattern=r"\b60(\.0)? ?s|\b1 ?min")
q("times", "what's the total time to build one WCD5", pattern=r"\b290\b")
q("times", "how long does it take to press the coil in on wcd5?", pattern=r"\b40(\.0)? ?s")
q("times", "KTH7 total time?", pattern=r"\b305\b")
q("times", "time for closing up the end cap on the kids handle", pattern=r"\b90\b|\b1\.5 ?min")

# counts (6)
q("counts", "How many steps does SMH4 have", pattern=r"\b8\b|\beight\b")
q("counts", "number of steps on dcd6?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many different tools on the WCD5 routing", pattern=r"\b8\b|\beight\b")
q("counts", "smh4 - how many different tools do I need", pattern=r"\b7\b|\bseven\b")
q("counts", "How many screws go into one KTH7", pattern=r"\b3\b|\bthree\b")
q("counts", "how many charging coils in a dcd6?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "which products use the vacuum pen", **products(["KTH7", "DCD6"], ["SMH4", "WCD5"]))
q("products_using", "which products is the arbor press used on?", **products(["SMH4", "KTH7"], ["WCD5", "DCD6"]))
q("products_using", "what products need the charge tester", **products(["WCD5", "DCD6"], ["SMH4", "KTH7"]))
q("products_using", "Which products take the p12602 battery?", **products(["SMH4", "KTH7"], ["WCD5", "DCD6"]))
q("products_using", "is p12607 used on more than one product and which ones",
  **products(["SMH4", "WCD5", "KTH7", "DCD6"]))
q("products_using", "the end cap - which of our products have one?", **products(["SMH4", "KTH7"], ["WCD5", "DCD6"]))

# loose_step (6)
q("loose_step", "on smh4 which step squashes the seal down onto the shaft", all=["Seat shaft seal"])
q("loose_step", "SMH4 the step where the handle goes under water - what's it called and how long is it",
  all=["Leak and function test"], pattern=r"\b120\b|\b2 ?min")
q("loose_step", "the bit where the shield gets laid into the coil pocket on WCD5, which op is that?",
  all=["Place ferrite shield"])
q("loose_step", "wcd5: which op puts the usb port in", all=["Insert USB-C socket"])
q("loose_step", "where do the coil wires get soldered on the dcd6, which step", all=["Wire coils to board"])
q("loose_step", "DCD6, the job where the light pipe goes into the front window - what tool is that?",
  all=["vacuum pen"])

# part_ref (5)
q("part_ref", "what is p12616 for?", all=["timer chip"])
q("part_ref", "how many of p12607 go in the kth7", pattern=r"\b3\b|\bthree\b")
q("part_ref", "What's p12610", all=["ferrite shield"])
q("part_ref", "which step uses p12618", all=["Fit light pipe"])
q("part_ref", "p12609 on the dcd6 - what is it and how many", all=["charging coil"], pattern=r"\b2\b|\btwo\b")

# refuse (8): nothing in the documents answers these
for text in [
    "total assembly time for DCD6?",
    "how long does the charge test take on the dual dock",
    "What torque do the end cap screws on SMH4 get tightened to?",
    "who supplies the li-ion battery",
    "what temp is the soldering iron set to for kth7",
    "how many WCD5 docks do we build per shift",
    "what colour is the kids handle shell",
    "which glue goes on the smh4 shaft seal?",
]:
    q("refuse", text, refuse=True)


def check() -> None:
    for row in Q:
        e = row["expect"]
        if "pattern" in e:
            re.compile(e["pattern"])
        if e.get("refuse"):
            assert not re.search(r"\bp\d+\b", row["question"], re.I), row
        for s in e.get("none", []):
            assert not any(s.lower() in a.lower() for a in e.get("all", [])), row


if __name__ == "__main__":
    check()
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
