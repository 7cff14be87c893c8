"""Write questions.jsonl of the blind117 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern requiring every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first job when building a FRH4 rod holder?", {"all": ["Clamp flange tube"]}),
    ("first_last", "Last thing done on the VAM7 antenna mount before it's finished?", {"all": ["Final inspection"]}),
    ("first_last", "Which step starts off the DTM5 transducer housing?", {"all": ["Seat housing shell"]}),
    ("first_last", "what do we finish the dtm5 with", {"all": ["Pressure test"]}),
    ("first_last", "first op on vam7?", {"all": ["Place base plate"]}),
    ("first_last", "How does the FRH4 build end - what's the final operation?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "What tools do I need to put together a FRH4?",
     {"all": ["holding fixture", "arbor press", "liner tool", "pin punch", "gasket roller", "torque driver",
              "leak test rig"]}),
    ("product_tools", "Tool list for the VHF antenna mount VAM7, please.",
     {"all": ["base fixture", "arbor press", "ratchet jig", "torque driver", "arm fixture", "grommet pliers",
              "sealant gun", "go/no-go gauge"]}),
    ("product_tools", "Which tools come out of the cabinet for the DTM5 depth transducer housing?",
     {"all": ["potting fixture", "ESD tweezers", "soldering iron", "O-ring pick", "dispensing gun", "sealant gun",
              "torque driver", "leak test rig"]}),
    ("product_tools", "Do I need a soldering iron anywhere on the FRH4 rod holder?", {"yes": False}),
    ("product_tools", "What do you fit the cable grommet with on the VAM7?", {"all": ["grommet pliers"]}),
    # product_parts
    ("product_parts", "What parts go into a FRH4?",
     {"ids": ["p1710", "p1711", "p1712", "p1713", "p1714", "p1715", "p1716"]}),
    ("product_parts", "Give me the full parts list for the VAM7 antenna mount.",
     {"ids": ["p1720", "p1721", "p1722", "p1723", "p1724", "p1725", "p1726", "p1727", "p1716", "p1730"]}),
    ("product_parts", "Which components does the DTM5 transducer housing need?",
     {"ids": ["p1740", "p1741", "p1742", "p1743", "p1744", "p1745", "p1730"]}),
    ("product_parts", "What parts are fitted at op 70 on the VAM7?", {"ids": ["p1727", "p1716"]}),
    # before_after
    ("before_after", "What comes straight after Insert cross pin on the FRH4?",
     {"all": ["Fasten cap ring"], "none": ["Leak test"]}),
    ("before_after", "On the VAM7, what has to be done before the pivot bolt goes in?",
     {"all": ["Press pivot bushings", "Fit ratchet disc"], "none": ["Fit cable grommet", "Mount upper arm"]}),
    ("before_after", "Once the cable grommet is in on the VAM7, what's the next operation?",
     {"all": ["Screw ferrule adapter"], "none": ["Apply sealant"]}),
    ("before_after", "Which steps have to be finished before the cap ring can be fastened on an FRH4?",
     {"all": ["Insert cross pin", "Lay flange gasket"], "none": ["Leak test"]}),
    ("before_after", "DTM5: I've just fitted the O-rings, what do I do next?",
     {"all": ["Pot housing"], "none": ["Solder cable", "Apply sealant"]}),
    ("before_after", "Can the flange gasket on the FRH4 be laid before the rubber liner goes in?", {"yes": True}),
    ("before_after", "Does the ratchet disc on the VAM7 need to be on before the upper arm is mounted?", {"yes": True}),
    # times
    ("times", "How long does step 3 of FRH4 take?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Total assembly time for one FRH4 rod holder?", {"pattern": r"\b325\b|\b5\s*min\w*,?\s*(and\s*)?25\b"}),
    ("times", "what's the overall build time on the VAM7", {"pattern": r"\b295\b|\b4\s*min\w*,?\s*(and\s*)?55\b"}),
    ("times", "How many seconds does pressing the pivot bushings take on the antenna mount?", {"pattern": r"\b40\b"}),
    ("times", "How long should I allow for the leak test on the FRH4?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Time allowed for op 80 on VAM7?", {"pattern": r"\b35\b"}),
    ("times", "On the rod holder, how long is the bit where you put the cap ring on and drive the four screws in?",
     {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many steps are there in the FRH4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the VAM7 have in total?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many O-rings go on a DTM5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many different tools are used to build the DTM5?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many M4 screws does the antenna mount VAM7 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does the FRH4 use?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": has("FRH4", "VAM7", "DTM5")}),
    ("products_using", "Which products is the arbor press used on?",
     {"pattern": has("FRH4", "VAM7"), "none": ["DTM5"]}),
    ("products_using", "What products need the sealant gun?", {"pattern": has("VAM7", "DTM5"), "none": ["FRH4"]}),
    ("products_using", "Which assemblies call for the leak test rig?",
     {"pattern": has("FRH4", "DTM5"), "none": ["VAM7"]}),
    ("products_using", "Which products is part p1716 used on?", {"pattern": has("FRH4", "VAM7"), "none": ["DTM5"]}),
    ("products_using", "Which builds use the marine sealant?", {"pattern": has("VAM7", "DTM5"), "none": ["FRH4"]}),
    # loose_step
    ("loose_step", "On the FRH4, which step is the one where the drain bit gets pushed into the bottom of the tube?",
     {"all": ["Press drain fitting"]}),
    ("loose_step", "VAM7: which step is it where the arm gets hung on the bolt?", {"all": ["Mount upper arm"]}),
    ("loose_step", "In the DTM5 instructions, which step fills the shell up with epoxy?", {"all": ["Pot housing"]}),
    ("loose_step", "What step number is the soldering of the cable on the depth transducer housing?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "what tool do i use for the bit where the rubber sleeve slides down into the tube on frh4",
     {"all": ["liner tool"]}),
    ("loose_step", "Which VAM7 operation checks that the arm locks in every ratchet position?",
     {"all": ["Final inspection"]}),
    # part_ref
    ("part_ref", "What is p1713 for?", {"all": ["cross pin"]}),
    ("part_ref", "How many of p1721 go in a VAM7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p1744?", {"all": ["Pot housing"]}),
    ("part_ref", "What's part p1727?", {"all": ["ferrule adapter"]}),
    ("part_ref", "p1743 - what is it and how many do I need?", {"all": ["O-ring"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to pot the DTM5 housing?", {"refuse": True}),
    ("refuse", "What's the total cycle time for a DTM5?", {"refuse": True}),
    ("refuse", "What torque should the cap ring screws on the FRH4 be done up to?", {"refuse": True}),
    ("refuse", "What colour is the VAM7 base plate?", {"refuse": True}),
    ("refuse", "Who supplies the piezo element for the DTM5?", {"refuse": True}),
    ("refuse", "How long does the potting compound on the DTM5 need to cure?", {"refuse": True}),
    ("refuse", "Walk me through the assembly of the bilge pump switch BPS2.", {"refuse": True}),
    ("refuse", "What pressure is the DTM5 housing tested at?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
