"""Write questions.jsonl of the blind634 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "ECT6 - what op do we start on", {"all": ["Mount tensioner body"]}),
    ("first_last", "last op on the ect6 tensioner before it leaves stn 3?", {"all": ["Check arm return"]}),
    ("first_last", "DHM2 hanger mount: 1st operation?", {"all": ["Load dropout plate"]}),
    ("first_last", "sct3 final step, what is it", {"all": ["Inspect sprocket run-out"]}),
    ("first_last", "hbk9 bracket - which op kicks the job off", {"all": ["Deburr bracket"]}),
    ("first_last", "What closes out the HBK9 routing", {"all": ["Check bracket alignment"]}),
    # product_tools
    ("product_tools", "tool list for ECT6 pls, all stns",
     {"all": ["holding fixture", "arbor press", "spring hook", "hex key set", "torque wrench", "spring gauge"]}),
    ("product_tools", "which tools does the DHM2 routing call for",
     {"all": ["dropout fixture", "arbor press", "threadlocker dispenser", "soft-face mallet", "torque wrench",
              "alignment gauge"]}),
    ("product_tools", "sct3 - need every tool on the instruction, setting up a new bench",
     {"all": ["holding fixture", "hex key set", "sprocket holder", "torque wrench", "dial indicator"]}),
    ("product_tools", "Tooling reqd for HBK9?",
     {"all": ["deburring tool", "arbor press", "threadlocker dispenser", "torque wrench", "hex key set",
              "alignment gauge"]}),
    ("product_tools", "what do i have to kit out the ect6 cell with, tool-wise",
     {"all": ["holding fixture", "arbor press", "spring hook", "hex key set", "torque wrench", "spring gauge"],
      "none": ["dial indicator", "alignment gauge"]}),
    # product_parts
    ("product_parts", "full pn list for ECT6",
     {"ids": ["p15920", "p15921", "p15922", "p15923", "p15924", "p15925", "p15926"]}),
    ("product_parts", "dhm2 bom - every part no. that goes in",
     {"ids": ["p15926", "p15927", "p15928", "p15929", "p15930", "p15931", "p15932"]}),
    ("product_parts", "Parts for SCT3 (pn's)?",
     {"ids": ["p15933", "p15934", "p15935", "p15924", "p15936"]}),
    ("product_parts", "what components get built into hbk9, with part numbers",
     {"ids": ["p15937", "p15921", "p15929", "p15938", "p15939"]}),
    # before_after
    ("before_after", "ECT6: what has to be done before the pulley arm gets mounted",
     {"all": ["Insert torsion spring", "Fit jockey pulley"], "none": ["Torque clamp bolts", "Check arm return"]}),
    ("before_after", "ect6 press pivot bushing done - which op is directly next",
     {"all": ["Insert torsion spring"], "none": ["Mount tensioner body", "Fit jockey pulley"]}),
    ("before_after", "DHM2 op 60 clamp bolts, everything that must be finished first (whole chain)",
     {"all": ["Load dropout plate", "Press hanger insert", "Apply threadlocker", "Fit axle guide",
              "Mount derailleur hanger"], "none": ["Check hanger alignment"]}),
    ("before_after", "dhm2 axle guide is in, what op follows it",
     {"all": ["Mount derailleur hanger"], "none": ["Press hanger insert", "Load dropout plate"]}),
    ("before_after", "HBK9 alignment check - which ops feed straight into it",
     {"all": ["Fit breakaway bolt", "Attach rotation stop"]}),
    ("before_after", "hbk9: once the bushing is pressed in what can go next",
     {"all": ["Apply threadlocker", "Attach rotation stop"], "none": ["Deburr bracket"]}),
    ("before_after", "SCT3 after fitting the idler sprocket what's the next op",
     {"all": ["Secure sprocket"], "none": ["Insert adjuster screw", "Clamp slider body"]}),
    # times (seconds as stored)
    ("times", "ECT6 step 3 std time?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "total work content ect6, all ops added up", {"pattern": r"\b340\b"}),
    ("times", "how long is op 50 on DHM2", {"pattern": r"\b45\b"}),
    ("times", "dhm2 total assy time", {"pattern": r"\b250\b"}),
    ("times", "hbk9 - time allowed for checking the bracket is straight", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "sum of op times HBK9?", {"pattern": r"\b305\b"}),
    ("times", "ect6 how long does the arm spring-back check take",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    # counts
    ("counts", "no. of ops on ECT6", {"pattern": r"\b7\b"}),
    ("counts", "how many steps in the sct3 instruction", {"pattern": r"\b6\b"}),
    ("counts", "DHM2 - how many different tools", {"pattern": r"\b6\b"}),
    ("counts", "hbk9 how many parts go in", {"pattern": r"\b5\b"}),
    ("counts", "count of distinct tools for SCT3?", {"pattern": r"\b5\b"}),
    ("counts", "ect6 total piece count per unit, both clamp bolts counted", {"pattern": r"\b8\b"}),
    # products_using
    ("products_using", "who uses the torque wrench - which products",
     {"pattern": every("ECT6", "DHM2", "SCT3", "HBK9")}),
    ("products_using", "arbor press, which assemblies need it",
     {"pattern": every("ECT6", "DHM2", "HBK9"), "none": ["SCT3"]}),
    ("products_using", "Hex key set is used on what products?",
     {"pattern": every("ECT6", "SCT3", "HBK9"), "none": ["DHM2"]}),
    ("products_using", "p15926 goes into which products",
     {"pattern": every("ECT6", "DHM2"), "none": ["SCT3", "HBK9"]}),
    ("products_using", "pivot bushing p15921 - which products is it in",
     {"pattern": every("ECT6", "HBK9"), "none": ["DHM2", "SCT3"]}),
    ("products_using", "which products need the threadlocker dispenser at the stn",
     {"pattern": every("DHM2", "HBK9"), "none": ["ECT6", "SCT3"]}),
    # loose_step
    ("loose_step", "ect6 - the bit where the spring gets hooked into its pocket, what tool", {"all": ["spring hook"]}),
    ("loose_step", "DHM2 step where the hanger gets bolted on - parts?", {"ids": ["p15931", "p15932"]}),
    ("loose_step", "sct3 which step no. is the one where the cover clips on", {"pattern": r"\b5\b"}),
    ("loose_step", "hbk9 op where the edges get cleaned up, tool used?", {"all": ["deburring tool"]}),
    ("loose_step", "dhm2 - tool for knocking the axle guide into the slot", {"all": ["soft-face mallet"]}),
    ("loose_step", "SCT3 checking the sprocket wobble, what gauge is used", {"all": ["dial indicator"]}),
    # part_ref
    ("part_ref", "what is p15938", {"all": ["breakaway bolt"]}),
    ("part_ref", "qty of p15926 per ECT6?", {"pattern": r"\b2\b"}),
    ("part_ref", "sct3 - p15924 goes in at which op", {"all": ["Secure sprocket"]}),
    ("part_ref", "p15930 - what part is that and which product", {"all": ["axle guide"], "pattern": r"\bDHM2\b"}),
    ("part_ref", "which step uses pn p15922", {"all": ["Insert torsion spring"]}),
    # refuse (the documents do not say; no part ID in the question)
    ("refuse", "SCT3 cycle time?", {"refuse": True}),
    ("refuse", "DHM2 hanger bolt torque spec, Nm", {"refuse": True}),
    ("refuse", "who supplies the jockey pulley for ect6", {"refuse": True}),
    ("refuse", "how many operators are staffed on the ECT6 line", {"refuse": True}),
    ("refuse", "hbk9 threadlocker - blue or red grade?", {"refuse": True}),
    ("refuse", "unit cost of the torsion spring", {"refuse": True}),
    ("refuse", "time for the sprocket securing op on sct3", {"refuse": True}),
    ("refuse", "ect6 what grease goes on the pivot bushing and how much", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
