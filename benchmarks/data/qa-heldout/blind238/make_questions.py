"""Write questions.jsonl of the blind238 held-out set (run from this folder).

Facts follow the committed documents as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

LMP7_TOOLS = ["assembly fixture", "torque driver", "manifold jig", "seal press", "ESD tweezers", "calibration balance"]
RDP4_TOOLS = ["assembly fixture", "rack guide", "circlip pliers", "pin punch", "seal press", "torque driver",
              "calibration balance"]
SPC2_TOOLS = ["assembly fixture", "pump press", "filter tweezers", "ESD tweezers", "torque driver", "leak tester"]
LMP7_PARTS = ["p1880", "p1881", "p1882", "p1883", "p1884", "p1885", "p1886", "p1887"]
RDP4_PARTS = ["p1890", "p1891", "p1892", "p1893", "p1894", "p1895", "p1896", "p1897", "p1882"]
SPC2_PARTS = ["p1888", "p1889", "p1898", "p1886", "p1899", "p1882"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building an LMP7?", {"all": ["Mount lower chassis"]}),
    ("first_last", "Which operation closes out the RDP4 repeater pipette?", {"all": ["Dispense check"]}),
    ("first_last", "On the pipette controller SPC2, what do we end with?", {"all": ["Suction hold test"]}),
    ("first_last", "How does the RDP4 build start?", {"all": ["Mount barrel body"]}),
    ("first_last", "last op on the electronic multichannel pipette?", {"all": ["Gravimetric calibration"]}),
    ("first_last", "What goes first on SPC2, and what's the final step on LMP7?",
     {"all": ["Mount grip housing", "Gravimetric calibration"]}),
    # product_tools
    ("product_tools", "Which tools do I need to put together an LMP7?", {"all": LMP7_TOOLS}),
    ("product_tools", "List all the tooling the repeater pipette RDP4 calls for.", {"all": RDP4_TOOLS}),
    ("product_tools", "What equipment has to be at the station to assemble SPC2?", {"all": SPC2_TOOLS}),
    ("product_tools", "Does the SPC2 need the leak tester at all?", {"yes": True}),
    ("product_tools", "Which tools are common to both LMP7 and SPC2?",
     {"all": ["assembly fixture", "torque driver", "ESD tweezers"],
      "none": ["manifold jig", "seal press", "calibration balance", "pump press", "filter tweezers", "leak tester"]}),
    # product_parts
    ("product_parts", "What parts go into LMP7?", {"ids": LMP7_PARTS}),
    ("product_parts", "Give me the complete parts list for the RDP4, part numbers please.", {"ids": RDP4_PARTS}),
    ("product_parts", "Which part numbers are used on the pipette controller?", {"ids": SPC2_PARTS}),
    ("product_parts", "Which parts does the SPC2 have in common with the LMP7?", {"ids": ["p1882", "p1886"]}),
    # before_after
    ("before_after", "On LMP7, what has to be finished directly before the upper housing gets closed?",
     {"all": ["Press piston seals", "Connect control board"],
      "none": ["Mount lower chassis", "Fit stepper motor", "Install piston manifold", "Gravimetric calibration"]}),
    ("before_after", "Once the stepper motor is fitted on the LMP7, what's the next step that depends on it?",
     {"all": ["Install piston manifold"], "none": ["Connect control board", "Gravimetric calibration"]}),
    ("before_after", "RDP4: what are the immediate predecessors of installing the thumb lever?",
     {"all": ["Insert ratchet rack", "Fit step dial"],
      "none": ["Mount barrel body", "Press adapter O-ring", "Screw on tip adapter", "Dispense check"]}),
    ("before_after", "Before the piston seals can be pressed in on LMP7, which operations must be done, "
     "going all the way back to the start?",
     {"all": ["Mount lower chassis", "Fit stepper motor", "Install piston manifold"],
      "none": ["Connect control board", "Close upper housing", "Gravimetric calibration"]}),
    ("before_after", "Does connecting the control board on LMP7 have to wait for the piston manifold to be installed?",
     {"yes": False}),
    ("before_after", "SPC2 - what comes right after the membrane filter is fitted?",
     {"all": ["Insert battery"], "none": ["Suction hold test", "Press vacuum pump"]}),
    ("before_after", "On the RDP4, which steps follow fitting the step dial, all the way to the end of the line?",
     {"all": ["Install thumb lever", "Press adapter O-ring", "Screw on tip adapter", "Dispense check"],
      "none": ["Insert ratchet rack", "Mount barrel body"]}),
    # times
    ("times", "How long does step 4 of the LMP7 take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What's the total assembly time for one SPC2?", {"pattern": r"\b295\b"}),
    ("times", "How long does it take to push the filter into the SPC2 nosepiece?", {"pattern": r"\b25\b"}),
    ("times", "time for mounting the stepper motor on LMP7?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "On the controller, how long is the suction hold test?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "If I build one LMP7 and one SPC2, how much assembly time is that together?",
     {"pattern": r"\b895\b"}),
    ("times", "What's the total work content of the multichannel pipette?", {"pattern": r"\b600\b|\b10 ?min"}),
    # counts
    ("counts", "How many steps does the RDP4 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations are in the SPC2 routing", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M2 screws go into one LMP7 in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the repeater pipette require?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts make up an LMP7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Between LMP7 and RDP4, how many steps is that altogether?", {"pattern": r"\b14\b|\bfourteen\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["LMP7", "RDP4", "SPC2"]}),
    ("products_using", "What products need the calibration balance?", {"all": ["LMP7", "RDP4"], "none": ["SPC2"]}),
    ("products_using", "Which of our products take the Li-ion battery?", {"all": ["LMP7", "SPC2"], "none": ["RDP4"]}),
    ("products_using", "Where is the seal press used?", {"all": ["LMP7", "RDP4"], "none": ["SPC2"]}),
    ("products_using", "Which assemblies use the M2 screws p1882?", {"all": ["LMP7", "RDP4", "SPC2"]}),
    ("products_using", "Which products call for ESD tweezers?", {"all": ["LMP7", "SPC2"], "none": ["RDP4"]}),
    # loose_step
    ("loose_step", "On LMP7, which step is the one where the seals get pushed into the manifold?",
     {"all": ["Press piston seals"]}),
    ("loose_step", "What tool is used when the O-ring goes into the groove on the RDP4 tip adapter?",
     {"all": ["seal press"]}),
    ("loose_step", "Which parts go in when the battery gets clipped into the SPC2 grip?", {"ids": ["p1886"]}),
    ("loose_step", "What tool do we use for hooking the control board up to the motor on the LMP7?",
     {"all": ["ESD tweezers"]}),
    ("loose_step", "RDP4 - which tool drives the lever pin through?", {"all": ["pin punch"]}),
    ("loose_step", "When the grip shell gets screwed shut on the SPC2, which parts are used?",
     {"ids": ["p1899", "p1882"]}),
    # part_ref
    ("part_ref", "What is p1883 for?", {"all": ["piston manifold"]}),
    ("part_ref", "How many of part p1882 go into one RDP4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p1898?", {"all": ["membrane filter"]}),
    ("part_ref", "Which step uses p1893, and on which product?", {"all": ["Fit step dial", "RDP4"]}),
    ("part_ref", "How many p1884 does an LMP7 need?", {"pattern": r"\b8\b|\beight\b"}),
    # refuse
    ("refuse", "What torque setting should the driver be at for the LMP7 housing screws?", {"refuse": True}),
    ("refuse", "Who supplies the stepper motor for the LMP7?", {"refuse": True}),
    ("refuse", "What does a finished RDP4 cost us to build?", {"refuse": True}),
    ("refuse", "How long does the dispense check on the RDP4 take?", {"refuse": True}),
    ("refuse", "What volume tolerance does the LMP7 have to meet at calibration?", {"refuse": True}),
    ("refuse", "How many SPC2 units can we build in one shift?", {"refuse": True}),
    ("refuse", "Which adhesive is used on the SPC2 nosepiece?", {"refuse": True}),
    ("refuse", "Which operator is certified to run the leak tester?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q))
