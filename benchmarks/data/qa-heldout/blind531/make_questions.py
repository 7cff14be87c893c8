"""Write questions.jsonl of the blind531 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


PSW9_TOOLS = ["spindle vise", "arbor press", "grease gun", "seal driver", "torque wrench", "spin test jig"]
ZSP5_TOOLS = ["body fixture", "arbor press", "alignment mandrel", "seal driver", "pin spanner", "dial gauge"]
KCP8_TOOLS = ["plate nest", "insert press", "pad roller", "assembly tweezers", "torque wrench", "angle gauge",
              "label printer"]
CLX7_TOOLS = ["plate nest", "rubber mallet", "assembly tweezers", "torque wrench", "inspection lamp"]

Q = [
    # first_last
    ("first_last", "What's the opening op on PSW9?", {"all": ["Clamp axle blank"]}),
    ("first_last", "zsp5 - what do we end on?", {"all": ["Check axial play"]}),
    ("first_last", "Last thing done to a KCP8 before it leaves the cell?", {"all": ["Bag and label"]}),
    ("first_last", "Where does the CLX7 build start?", {"all": ["Load cleat plate"]}),
    ("first_last", "Final operation on the hollow spindle axle?", {"all": ["Spin test"]}),
    ("first_last", "first job on the cleat adapter plate", {"all": ["Load adapter plate"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage for PSW9?", {"all": PSW9_TOOLS}),
    ("product_tools", "Tool list for the ZSP5 bushing spindle, please.", {"all": ZSP5_TOOLS}),
    ("product_tools", "What tooling has to be at the KCP8 station?", {"all": KCP8_TOOLS}),
    ("product_tools", "what tools does the walkable cleat plate take", {"all": CLX7_TOOLS}),
    ("product_tools", "Does ZSP5 need the torque wrench anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Parts list for PSW9?",
     {"ids": ["p14200", "p14201", "p14206", "p14202", "p14203", "p14204"]}),
    ("product_parts", "Which part numbers go into one ZSP5?",
     {"ids": ["p14207", "p14208", "p14209", "p14203", "p14210", "p14211"]}),
    ("product_parts", "Give me the full BOM for the cleat adapter plate.",
     {"ids": ["p14212", "p14213", "p14214", "p14215", "p14216", "p14205", "p14217"]}),
    ("product_parts", "pull me the parts for a CLX7", {"ids": ["p14218", "p14219", "p14215", "p14205"]}),
    # before_after
    ("before_after", "On PSW9, what has to be finished right before the lock nut gets torqued?",
     {"all": ["Press cartridge bearing", "Install lip seal"], "none": ["Spin test"]}),
    ("before_after", "KCP8: what comes straight after the threaded inserts are pressed?",
     {"all": ["Fit float washers"], "none": ["Apply rubber pad"]}),
    ("before_after", "Does the rubber pad on KCP8 have to wait for the threaded inserts?", {"yes": False}),
    ("before_after", "CLX7 inspection - list everything that has to be done before it, all the way back.",
     {"all": ["Load cleat plate", "Fit toe bumper", "Place float washers", "Drive cleat bolts"]}),
    ("before_after", "What must be done on CLX7 before anyone drives the cleat bolts?",
     {"all": ["Place float washers"], "none": ["Fit toe bumper", "Inspect plate"]}),
    ("before_after", "What's the next op after pressing the outer bushing on ZSP5?",
     {"all": ["Insert spindle"], "none": ["Clamp pedal body"]}),
    ("before_after", "On PSW9, which steps can't start until the needle bearing is pressed?",
     {"all": ["Install lip seal", "Torque lock nut", "Spin test"],
      "none": ["Grease bearing seat", "Press cartridge bearing"]}),
    # times
    ("times", "How long is step 4 on PSW9?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Total cycle for one PSW9?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "how much time does the end cap take on the ZSP5", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "ZSP5 overall build time, start to finish?", {"pattern": r"\b305\b|\b5 ?min(utes)?,? (and )?5 ?s"}),
    ("times", "KCP8, sticking the pad on - how many seconds is that?", {"pattern": r"\b25\b"}),
    ("times", "Add up the KCP8 routing for me: what's the total?", {"pattern": r"\b203\b"}),
    ("times", "How long does the spin test on the spindle axle run?", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "How many steps in the PSW9 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "ZSP5 has how many operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of different tools on KCP8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts does the CLX7 call for?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many float washers go into one KCP8", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "Walkable cleat plate: how many steps?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"pattern": both("psw9", "zsp5"), "none": ["kcp8", "clx7"]}),
    ("products_using", "Where do we use the torque wrench?",
     {"pattern": both("psw9", "kcp8", "clx7"), "none": ["zsp5"]}),
    ("products_using", "Which builds need part p14203?",
     {"pattern": both("psw9", "zsp5"), "none": ["kcp8", "clx7"]}),
    ("products_using", "What products take the M5 cleat bolts?",
     {"pattern": both("kcp8", "clx7"), "none": ["psw9", "zsp5"]}),
    ("products_using", "seal driver - which products is it on?",
     {"pattern": both("psw9", "zsp5"), "none": ["kcp8", "clx7"]}),
    ("products_using", "Which products is the plate nest used for?",
     {"pattern": both("kcp8", "clx7"), "none": ["psw9", "zsp5"]}),
    # loose_step
    ("loose_step", "On PSW9, which step is the one where the grease goes on?",
     {"all": ["Grease bearing seat"]}),
    ("loose_step", "In the ZSP5, which op is where the shaft gets slid through the bushing?",
     {"all": ["Insert spindle"]}),
    ("loose_step", "The KCP8 step where the walking pad gets stuck on - what tool is that?",
     {"all": ["pad roller"]}),
    ("loose_step", "On CLX7, the bit where the rubber nose piece goes on: which tool?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "Which step on the PSW9 is where we feel whether it turns freely?", {"all": ["Spin test"]}),
    ("loose_step", "ZSP5, measuring the end play with the dial gauge - how long does that take?",
     {"pattern": r"\b45\b"}),
    # part_ref
    ("part_ref", "What is p14219 for?", {"all": ["toe bumper"]}),
    ("part_ref", "How many of p14213 go in a KCP8?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step uses p14211?", {"all": ["Fasten end cap"]}),
    ("part_ref", "what's p14202", {"all": ["cartridge bearing"]}),
    ("part_ref", "How many p14205 does one CLX7 need?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse
    ("refuse", "What's the torque spec for the cleat bolts on KCP8?", {"refuse": True}),
    ("refuse", "How long does a CLX7 take to build?", {"refuse": True}),
    ("refuse", "Who supplies the needle bearings for PSW9?", {"refuse": True}),
    ("refuse", "What's the hourly output of the ZSP5 cell?", {"refuse": True}),
    ("refuse", "Which grease grade goes on the PSW9 bearing seat?", {"refuse": True}),
    ("refuse", "How many operators staff the KCP8 line?", {"refuse": True}),
    ("refuse", "How long does fitting the toe bumper take on the CLX7?", {"refuse": True}),
    ("refuse", "What colour is the rubber pad on the KCP8?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
