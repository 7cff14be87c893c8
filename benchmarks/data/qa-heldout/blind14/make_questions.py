"""Write questions.jsonl of the blind14 held-out set (run from anywhere).

    .venv/bin/python benchmarks/data/qa-heldout/blind14/make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base
stores them; part lists as exact id sets; counts as tolerant patterns; before/after with `none`
for the steps that must not be named).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def secs(n: int) -> dict:
    return {"pattern": r"\b%d(\.0+)?\s*(s|sec|secs|second|seconds)\b" % n}


def count(n: int, nouns: str) -> dict:
    return {"pattern": r"\b%d\b.{0,30}(%s)" % (n, nouns)}


STEPS = "steps|operations|ops|work steps|tasks"
PARTS = "parts|part numbers|components|items|distinct"
TOOLS = "tools|tooling|fixtures"

RDR4 = {10: "Mount B-knuckle", 20: "Insert B-tension spring", 30: "Assemble parallelogram", 40: "Fit return spring",
        50: "Join parallelogram to knuckle", 60: "Install cage", 70: "Fit jockey pulleys", 80: "Set limit screws",
        90: "Function check"}
WHB9 = {1: "Load hub shell", 2: "Press bearings", 3: "Insert axle", 4: "Fit pawls", 5: "Install freehub body",
        6: "Fit end caps", 7: "Set bearing preload", 8: "Spin test"}
DBK2 = {10: "Clamp caliper body", 20: "Fit piston seals", 30: "Insert pistons", 40: "Install bleed nipple",
        50: "Fit banjo fitting", 60: "Insert brake pads", 70: "Secure pad pin", 80: "Fill and bleed",
        90: "Mount adapter", 100: "Leak and pressure test"}
CPD5 = {1: "Prepare spindle", 2: "Press inner bearing", 3: "Fit needle bearing", 4: "Install pedal body",
        5: "Tighten lock nut", 6: "Fit retention springs", 7: "Close body cap", 8: "Tension check"}

PRODUCTS = ["RDR4", "WHB9", "DBK2", "CPD5"]


def pick(table: dict, keys) -> list:
    return [table[k] for k in keys]


def only(*ids: str) -> dict:
    return {"all": list(ids), "none": [p for p in PRODUCTS if p not in ids]}


def p(lo: int, hi: int) -> list:
    return ["p%d" % i for i in range(lo, hi + 1)]


Q = [
    # first_last 7
    ("first_last", "whats the first op on rdr4", {"all": [RDR4[10]]}),
    ("first_last", "final step for the rdr4 derailleur?", {"all": [RDR4[90]]}),
    ("first_last", "what do we finsh whb9 with", {"all": [WHB9[8]]}),
    ("first_last", "which operation starts off the dbk2 brake", {"all": [DBK2[10]]}),
    ("first_last", "last op before a dbk2 leaves the bench", {"all": [DBK2[100]]}),
    ("first_last", "cpd5 - what gets done frist", {"all": [CPD5[1]]}),
    ("first_last", "what is the very last thing done on the cpd5 pedal", {"all": [CPD5[8]]}),
    # product_tools 6
    ("product_tools", "list all tools needed for rdr4",
     {"all": ["derailleur fixture", "circlip pliers", "link pin press", "spring hook", "torque wrench", "hex key",
              "shift test stand"]}),
    ("product_tools", "what tooling does the whb9 hub need",
     {"all": ["hub fixture", "bearing press", "soft mallet", "tweezers", "grease gun", "pin spanner",
              "hub spin tester"]}),
    ("product_tools", "which tools do i have to have at the station to build dbk2",
     {"all": ["caliper fixture", "seal pick", "piston press", "box wrench", "torque wrench", "needle-nose pliers",
              "bleed kit", "torx driver", "brake test rig"]}),
    ("product_tools", "tools for cpd5 pls",
     {"all": ["spindle vise", "bearing press", "assembly sleeve", "socket wrench", "spring compressor", "cap tool",
              "test cleat"]}),
    ("product_tools", "whb9 step 5 what tool", {"all": ["grease gun"]}),
    ("product_tools", "what do i need tool wise for op 90 on dbk2", {"all": ["torx driver"]}),
    # product_parts 5
    ("product_parts", "parts list for rdr4", {"ids": p(3201, 3213)}),
    ("product_parts", "which components go into a whb9", {"ids": p(3220, 3228)}),
    ("product_parts", "all part numbers on the dbk2 caliper", {"ids": p(3240, 3250) + ["p3252", "p3253"]}),
    ("product_parts", "what parts does the cpd5 pedal consist of", {"ids": ["p3224"] + p(3260, 3270)}),
    ("product_parts", "wich parts are fitted at op 70 of dbk2", {"ids": ["p3249", "p3250"]}),
    # before_after 9
    ("before_after", "rdr4 op 50 - what comes directly before it",
     {"all": pick(RDR4, [20, 40]), "none": pick(RDR4, [10, 30])}),
    ("before_after", "which ops follow right after op 50 on rdr4",
     {"all": pick(RDR4, [60, 80]), "none": pick(RDR4, [70, 90])}),
    ("before_after", "everything that has to be finished before op 70 can start on rdr4, all the way back",
     {"all": pick(RDR4, [10, 20, 30, 40, 50, 60]), "none": pick(RDR4, [80, 90])}),
    ("before_after", "on whb9 which steps are immediatly before step 5",
     {"all": pick(WHB9, [3, 4]), "none": pick(WHB9, [1, 2])}),
    ("before_after", "all steps that must be done before the fit end caps step on whb9, not just the direct ones",
     {"all": pick(WHB9, [1, 2, 3, 4, 5]), "none": pick(WHB9, [7, 8])}),
    ("before_after", "what are the direct succesors of op 10 in dbk2",
     {"all": pick(DBK2, [20, 40, 50, 90]), "none": pick(DBK2, [30, 80, 100])}),
    ("before_after", "which steps feed directly into fill and bleed on dbk2",
     {"all": pick(DBK2, [40, 50, 70]), "none": pick(DBK2, [10, 30, 60])}),
    ("before_after", "dbk2: every step that comes after op 60, directly or later on",
     {"all": pick(DBK2, [70, 80, 100]), "none": pick(DBK2, [30, 40, 90])}),
    ("before_after", "cpd5 what is the next step after step 4",
     {"all": [CPD5[5]], "none": pick(CPD5, [6, 7, 8])}),
    # times 9
    ("times", "how long is op 30 on rdr4", secs(90)),
    ("times", "total assembly time for rdr4", secs(520)),
    ("times", "time for step 4 on whb9?", secs(120)),
    ("times", "how long does press bearings take on the whb9 hub", secs(90)),
    ("times", "whb9 sum of all step times", secs(510)),
    ("times", "fill and bleed on dbk2 how long does it tkae", secs(240)),
    ("times", "dbk2 op 30 duration", secs(45)),
    ("times", "whats the total work content of a dbk2, all steps added up", secs(635)),
    ("times", "how much time does the cage install take on rdr4", secs(50)),
    # counts 7
    ("counts", "how many steps does rdr4 have", count(9, STEPS)),
    ("counts", "how many diferent part numbers are in dbk2", count(13, PARTS)),
    ("counts", "number of tools used on whb9", count(7, TOOLS)),
    ("counts", "how many operations in the cpd5 work instruction", count(8, STEPS)),
    ("counts", "cpd5 how many distinct parts", count(12, PARTS)),
    ("counts", "how many pawls go into one whb9",
     {"pattern": r"(\b3\b.{0,25}pawl|pawl.{0,25}\b3\b)"}),
    ("counts", "qty of link pins on rdr4",
     {"pattern": r"(\b4\b.{0,25}link pin|link pin.{0,25}\b4\b)"}),
    # products_using 8
    ("products_using", "which products use the torque wrench", only("RDR4", "DBK2")),
    ("products_using", "where do we use the bearing press", only("WHB9", "CPD5")),
    ("products_using", "which products need a soft mallet", only("WHB9")),
    ("products_using", "what product is the bleed kit used for", only("DBK2")),
    ("products_using", "which assemblies get cartridge bearings fitted", only("WHB9", "CPD5")),
    ("products_using", "any product that calls for tweezers", only("WHB9")),
    ("products_using", "which product consumes p3242", only("DBK2")),
    ("products_using", "circlip pliers - what products are they needed on", only("RDR4")),
    # loose_step 7
    ("loose_step", "where does the pulley cage get fitted on rdr4", {"all": [RDR4[60]]}),
    ("loose_step", "which step handles the limit screws rdr4", {"all": [RDR4[80]]}),
    ("loose_step", "at what point does the freehub body go on whb9", {"all": [WHB9[5]]}),
    ("loose_step", "which op on dbk2 deals with the pad retaining pin", {"all": [DBK2[70]]}),
    ("loose_step", "when do the copper washers go on in dbk2", {"all": [DBK2[50]]}),
    ("loose_step", "where does the cpd5 spindle nut get done up", {"all": [CPD5[5]]}),
    ("loose_step", "in wich step is the dbk2 brake bled", {"all": [DBK2[80]]}),
    # part_ref 6
    ("part_ref", "whats p3209", {"all": ["pulley cage"]}),
    ("part_ref", "p3224 what is it and which products is it in", {"all": ["cartridge bearing", "WHB9", "CPD5"],
                                                                  "none": ["RDR4", "DBK2"]}),
    ("part_ref", "how many p3246 per brake", {"all": ["copper washer"], "pattern": r"\b2\b"}),
    ("part_ref", "which step puts in p3228", {"all": [WHB9[7]]}),
    ("part_ref", "p3265 what part is that again", {"all": ["retention spring"]}),
    ("part_ref", "in which op does p3203 get installed", {"all": [RDR4[20]]}),
    # refuse 10
    ("refuse", "whats the tightening torque for the banjo bolt on dbk2", {"refuse": True}),
    ("refuse", "what colour is the pulley cage on rdr4", {"refuse": True}),
    ("refuse", "who suplies the cartridge bearings for the hub", {"refuse": True}),
    ("refuse", "how much does a whb9 cost in parts", {"refuse": True}),
    ("refuse", "first step of the bottom bracket bbt6", {"refuse": True}),
    ("refuse", "what happens at op 110 on dbk2", {"refuse": True}),
    ("refuse", "how long does the needle bearing step take on cpd5", {"refuse": True}),
    ("refuse", "which grease do they put in the whb9 freehub", {"refuse": True}),
    ("refuse", "how many operaters work on the rdr4 line", {"refuse": True}),
    ("refuse", "whb9 step 12 what is it", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")


if __name__ == "__main__":
    main()
