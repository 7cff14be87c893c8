"""Write questions.jsonl of the blind456 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


BKV4_TOOLS = ["bench vise", "arbor press", "magnetic pickup", "O-ring pick", "spring tweezers", "torque wrench",
              "leak test bench"]
PPC7_TOOLS = ["holding fixture", "O-ring pick", "poppet guide pin", "spring tweezers", "arbor press",
              "leak test bench"]
QPS8_TOOLS = ["switch nest", "diaphragm seating tool", "spring compressor", "torque wrench", "contact alignment gauge",
              "pressure calibrator", "electric screwdriver", "continuity tester"]
BLS5_TOOLS = ["housing fixture", "soldering station", "spring compressor", "electric screwdriver",
              "pressure calibrator", "torque wrench", "helium leak detector"]

Q = [
    # first_last
    ("first_last", "bkv4 whats the very first thing u do", {"all": ["Clamp valve body"]}),
    ("first_last", "ppc7 last op before it goes out?", {"all": ["Back-flow test"]}),
    ("first_last", "qps8 which step do i start with", {"all": ["Load switch base"]}),
    ("first_last", "qps8 final step pls", {"all": ["Continuity check"]}),
    ("first_last", "bls5 what goes first on the bench", {"all": ["Fix bellows housing"]}),
    ("first_last", "bls5 wat do we finish with", {"all": ["Seal test"]}),
    # product_tools
    ("product_tools", "bkv4 list all tools i need", {"all": BKV4_TOOLS}),
    ("product_tools", "ppc7 which tooling shud be at the station", {"all": PPC7_TOOLS}),
    ("product_tools", "qps8 every tool used start to end", {"all": QPS8_TOOLS}),
    ("product_tools", "bls5 what tools do i grab for the whole build", {"all": BLS5_TOOLS}),
    ("product_tools", "qps8 do we use the soldering station on it at all", {"yes": False}),
    # product_parts
    ("product_parts", "bkv4 all parts pls with numbers",
     {"ids": ["p12940", "p12942", "p12943", "p12944", "p12945", "p12946"]}),
    ("product_parts", "ppc7 what parts go in it", {"ids": ["p12947", "p12940", "p12948", "p12949", "p12950"]}),
    ("product_parts", "qps8 bill of parts, whole thing",
     {"ids": ["p12951", "p12952", "p12953", "p12956", "p12954", "p12955", "p12941"]}),
    ("product_parts", "bls5 which components do i need to kit",
     {"ids": ["p12957", "p12958", "p12953", "p12959", "p12941"]}),
    # before_after
    ("before_after", "bkv4 screw in end plug - what has to be done right before it",
     {"all": ["Fit plug O-ring", "Insert ball spring"], "none": ["Leak test"]}),
    ("before_after", "bkv4 everything that must be done before the ball spring goes in?",
     {"all": ["Drop check ball", "Press seat ring", "Clamp valve body"],
      "none": ["Fit plug O-ring", "Screw in end plug", "Leak test"]}),
    ("before_after", "qps8 after op 40 whats next",
     {"all": ["Adjust cut-in pressure"],
      "none": ["Place diaphragm", "Set range spring", "Load switch base"]}),
    ("before_after", "qps8 what all needs finishing before mount contact block",
     {"all": ["Set range spring", "Place diaphragm", "Load switch base"],
      "none": ["Install unloader valve", "Adjust cut-in pressure", "Fit cover", "Continuity check"]}),
    ("before_after", "bls5 done mounting the microswitch, what do i do after",
     {"all": ["Set switch point"], "none": ["Solder bellows capsule", "Fix bellows housing"]}),
    ("before_after", "bls5 does the bellows capsule soldering have to happen before mount microswitch", {"yes": False}),
    ("before_after", "ppc7 insert poppet done, next?",
     {"all": ["Place poppet spring"], "none": ["Seat valve housing", "Fit housing O-rings"]}),
    # times
    ("times", "bkv4 how long is step 6", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "bkv4 total assembly time?", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "bkv4 time for droping the check ball", {"pattern": r"\b15\b"}),
    ("times", "qps8 op 60 how many sec", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "qps8 putting the cover on takes how long", {"pattern": r"\b30\b"}),
    ("times", "bls5 whole thing how long start to finish", {"pattern": r"\b630\b|\b10\.5 ?min"}),
    ("times", "bls5 time to solder the bellows", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "bkv4 how many steps total", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "ppc7 number of operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "qps8 how many different tools", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "bls5 how many diffrent part numbers", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "qps8 how many m4 screws do i need", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "bls5 count of steps", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products need the torque wrench",
     {"pattern": both("bkv4", "qps8", "bls5"), "none": ["PPC7"]}),
    ("products_using", "arbor press - what products use it", {"pattern": both("bkv4", "ppc7"), "none": ["QPS8", "BLS5"]}),
    ("products_using", "p12941 shows up in which products",
     {"pattern": both("qps8", "bls5"), "none": ["BKV4", "PPC7"]}),
    ("products_using", "which valves or switches have a range spring in them",
     {"pattern": both("qps8", "bls5"), "none": ["BKV4", "PPC7"]}),
    ("products_using", "what products take o-rings", {"pattern": both("bkv4", "ppc7"), "none": ["QPS8", "BLS5"]}),
    ("products_using", "pressure calibrator needed on which products",
     {"pattern": both("qps8", "bls5"), "none": ["BKV4", "PPC7"]}),
    # loose_step
    ("loose_step", "bkv4 the step where the little ball gets dropped on the seat, what number is that",
     {"pattern": r"\b3\b|drop check ball"}),
    ("loose_step", "ppc7 what tool for pushing the ring in that holds the spring", {"all": ["arbor press"]}),
    ("loose_step", "qps8 the rubber membrane that goes over the chamber, whats its part no", {"ids": ["p12952"]}),
    ("loose_step", "bls5 tightening the lock nut bit how long", {"pattern": r"\b30\b"}),
    ("loose_step", "bkv4 rolling the oring into the plug groove - which tool", {"all": ["O-ring pick"]}),
    ("loose_step", "bls5 the step with the helium, what is it called", {"all": ["Seal test"]}),
    # part_ref
    ("part_ref", "what is p12956 for", {"all": ["unloader valve"]}),
    ("part_ref", "how many p12940 on ppc7", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p12958 which step is it used in", {"all": ["Solder bellows capsule"]}),
    ("part_ref", "bls5 how many of p12941", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "whats p12946", {"all": ["end plug"]}),
    # refuse: the documents do not say
    ("refuse", "bkv4 what torque setting on the wrench for the end plug", {"refuse": True}),
    ("refuse", "ppc7 how long does the back-flow test take", {"refuse": True}),
    ("refuse", "bkv4 leak test what pressure in bar", {"refuse": True}),
    ("refuse", "qps8 cut in pressure value? what psi", {"refuse": True}),
    ("refuse", "who supplies the bellows capsule for bls5", {"refuse": True}),
    ("refuse", "qps8 how many units per shift r we supposed to make", {"refuse": True}),
    ("refuse", "bls5 what solder alloy for the capsule", {"refuse": True}),
    ("refuse", "ppc7 what color is the poppet spring", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")


if __name__ == "__main__":
    main()
